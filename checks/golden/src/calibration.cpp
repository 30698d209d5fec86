// Drift tolerances calibrated against last-bit noise, fragile marks, and the detection table of
// edits of substance (calibration.hpp).
#include "f15/golden/calibration.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "f15/golden/baselines.hpp"
#include "f15/golden/run_kinds.hpp"
#include "f15/golden/special_point_truth.hpp"
#include "f15/model/fast_model.hpp"
#include "f15/model/generated_slots.hpp"

namespace f15::golden {

using nlohmann::json;

ModelEdit literal_noise(unsigned seed) {
    return [seed](model::ModelVariant& v) {
        std::mt19937 draw(seed);
        for (auto& literal : v.literals) {
            const int k = int(draw() % 5) - 2;
            literal = static_cast<long double>(static_cast<double>(literal) * (1.0 + k * 0x1p-52));
        }
    };
}

ModelEdit family_edit(const std::string& family, double relative) {
    return [family, relative](model::ModelVariant& v) {
        for (std::size_t i = 0; i < model::generated::kSlotCount; ++i)
            if (family == model::generated::kSlotInfo[i].family) v.literals[i] *= 1.0L + static_cast<long double>(relative);
    };
}

std::vector<std::string> coefficient_families() {
    std::vector<std::string> f;
    for (const auto& s : model::generated::kSlotInfo)
        if (f.empty() || f.back() != s.family) f.push_back(s.family);
    return f;
}

namespace {

// The pinned fields of each section's points (or events) that carry a tolerance, and where a
// point sits.
struct SectionFields {
    const char* section;
    const char* points;  // "special_points" or "events"
    const char* within;  // "branch", "curve" or nullptr
    const char* where;   // "parameter", "parameters" or "t"
    std::vector<std::string> keys;
    std::vector<std::string> counts;  // the run's counts
};
const std::vector<SectionFields>& sections() {
    static const std::vector<SectionFields> s = {
        {"equilibria", "special_points", "branch", "parameter", {"parameter", "state", "eigenvalues", "frequency", "lyapunov1"}, {"branches"}},
        {"cycles", "special_points", nullptr, "parameter", {"parameter", "period", "min", "max"}, {"orbits"}},
        {"curves", "special_points", "curve", "parameters", {"parameter", "state", "frequency"}, {"curves"}},
        {"simulations", "events", nullptr, "t", {"t", "state"}, {}},
    };
    return s;
}

std::string fmt(const char* f, double x) {
    char buf[48];
    std::snprintf(buf, sizeof buf, f, x);
    return buf;
}

void mark(json& entry, const std::string& reason) {
    if (!entry.contains("fragile")) entry["fragile"] = reason;
}

// The tolerance key of a curve's "parameters" is "parameters"; the field list names it so.
std::string field_of(const SectionFields& s, const std::string& key) {
    return std::string(s.section) == "curves" && key == "parameter" ? "parameters" : key;
}

}  // namespace

json calibrate(json base, const std::vector<std::pair<std::string, json>>& noise) {
    json floors = json::object();
    for (const auto& s : sections()) {
        for (const auto& k0 : s.keys) {
            const std::string k = field_of(s, k0);
            floors[s.section][k] = floor_tolerance(s.section, k);
        }
        if (std::string(s.section) == "cycles") floors["cycles"]["hopf"] = floor_tolerance("cycles", "hopf");
        if (!base.contains(s.section)) continue;
        for (auto& [run, entry] : base[s.section].items()) {
            if (entry.contains("error")) continue;
            json& pts = entry[s.points];
            std::vector<std::map<std::string, double>> spread(pts.size());
            double hopf_spread = 0.0;
            for (const auto& [label, other] : noise) {
                if (!other.contains(s.section) || !other[s.section].contains(run)) continue;
                const json& o = other[s.section][run];
                if (o.contains("error")) {
                    entry["fragile"]["run"] = "the run failed under " + label + ": " + o["error"].get<std::string>();
                    continue;
                }
                for (const auto& c : s.counts)
                    if (o[c] != entry[c] && !(entry.contains("fragile") && entry["fragile"].contains(c)))
                        entry["fragile"][c] = entry[c].dump() + " as is, " + o[c].dump() + " under " + label;
                if (entry.contains("hopf")) hopf_spread = std::max(hopf_spread, std::abs(o["hopf"].get<double>() - entry["hopf"].get<double>()));
                const json& op = o[s.points];
                const std::vector<int> pair = pair_points(pts, op, s.within, s.where);
                std::vector<bool> paired(op.size(), false);
                for (std::size_t i = 0; i < pts.size(); ++i) {
                    if (pair[i] < 0) {
                        mark(pts[i], "no " + pts[i]["type"].get<std::string>() + " point near it under " + label);
                        continue;
                    }
                    paired[pair[i]] = true;
                    const json& q = op[pair[i]];
                    if (std::string(s.section) == "cycles")
                        for (const char* k : {"unstable_before", "unstable_after"})
                            if (q[k] != pts[i][k]) mark(pts[i], std::string(k) + " " + q[k].dump() + " under " + label);
                    std::map<std::string, double> moves;
                    bool same_point = true;
                    for (const auto& k0 : s.keys) {
                        const std::string k = field_of(s, k0);
                        const double m = pinned_field_move(pts[i], q, k, relative_tolerance(k));
                        if (std::isnan(m)) {
                            mark(pts[i], k + " defined in one and not the other under " + label);
                            continue;
                        }
                        if (m > kSamePointLimit * floor_tolerance(s.section, k) && same_point) {
                            mark(pts[i], "its " + k + " moved by " + fmt("%.3g", m) + " (" +
                                             fmt("%.3g", m / floor_tolerance(s.section, k)) + " x the floor) under " + label +
                                             ": another point taken for it");
                            same_point = false;
                        }
                        moves[k] = m;
                    }
                    if (same_point)
                        for (const auto& [k, m] : moves) spread[i][k] = std::max(spread[i][k], m);
                }
                for (std::size_t j = 0; j < op.size(); ++j)
                    if (!paired[j] && !(entry.contains("fragile") && entry["fragile"].contains(s.points)))
                        entry["fragile"][s.points] = "a " + op[j]["type"].get<std::string>() + " point appeared at " +
                                                     (std::string(s.where) == "parameters" ? fmt("%.10g", op[j][s.where][0].get<double>())
                                                                                           : fmt("%.10g", op[j][s.where].get<double>())) +
                                                     " under " + label;
            }
            // Past a fragile point the continuation goes on from a place the noise moves: every later
            // point of its branch (curve; the whole family or event list) is fragile too, and points
            // may appear there.
            std::map<std::string, std::string> past;  // group: the first fragile point's description
            for (std::size_t i = 0; i < pts.size(); ++i) {
                const std::string group = s.within ? pts[i][s.within].dump() : "";
                const auto it = past.find(group);
                if (it != past.end()) mark(pts[i], "after " + it->second + " (fragile) on its " + (s.within ? s.within : "family"));
                if (pts[i].contains("fragile") && it == past.end()) {
                    past[group] = "the " + pts[i]["type"].get<std::string>() + " at " +
                                  (std::string(s.where) == "parameters" ? fmt("%.10g", pts[i][s.where][0].get<double>())
                                                                        : fmt("%.10g", pts[i][s.where].get<double>()));
                    if (!(entry.contains("fragile") && entry["fragile"].contains(s.points)))
                        entry["fragile"][s.points] = "points may appear past " + past[group] + " (fragile)";
                }
                // The branches switched at a fragile branch point may appear or vanish with it, so
                // the run's branch count is as fragile (seen: low_alpha_elevator's count changed
                // when the polynomials' order of operations did, which no noise run at bless met).
                if (pts[i].contains("fragile") && pts[i]["type"] == "BP" && entry.contains("branches") &&
                    !(entry.contains("fragile") && entry["fragile"].contains("branches")))
                    entry["fragile"]["branches"] = "the branches switched at the BP at " + fmt("%.10g", pts[i][s.where].get<double>()) +
                                                   " (fragile) may appear or vanish with it";
            }
            for (std::size_t i = 0; i < pts.size(); ++i) {
                json tol = json::object(), sp = json::object();
                for (const auto& k0 : s.keys) {
                    const std::string k = field_of(s, k0);
                    if (!pts[i].contains(k)) continue;
                    const double m = spread[i].count(k) ? spread[i][k] : 0.0;
                    sp[k] = m;
                    tol[k] = std::max(floor_tolerance(s.section, k), kSafetyFactor * m);
                }
                pts[i]["noise_spread"] = sp;
                pts[i]["tolerances"] = tol;
            }
            if (entry.contains("hopf")) {
                entry["noise_spread"] = {{"hopf", hopf_spread}};
                entry["tolerances"] = {{"hopf", std::max(floor_tolerance("cycles", "hopf"), kSafetyFactor * hopf_spread)}};
            }
        }
    }
    json labels = json::array();
    for (const auto& n : noise) labels.push_back(n.first);
    base["calibration"] = {
        {"noise", labels},
        {"safety_factor", kSafetyFactor},
        {"fragile_factor", kFragileFactor},
        {"truth_factor", kTruthFactor},
        {"floors", floors},
        {"rule",
         "tolerance = max(floor, safety_factor x the largest move seen under the noise); absolute for parameters and times, else "
         "relative to 1 + |old|. A point whose type or existence changed under the noise is fragile: its vanishing, a change of "
         "its type or a number turning undefined is listed apart, not a move; when present it is compared within fragile_factor "
         "x its tolerances"}};
    return base;
}

json blessed_baselines(const std::function<void(const json&)>& check,
                       const std::function<std::vector<std::pair<std::string, json>>()>& more_noise,
                       std::vector<std::pair<std::string, double>>* seconds) {
    using clock = std::chrono::steady_clock;
    auto t0 = clock::now();
    auto lap = [&](const std::string& what) {
        const auto t1 = clock::now();
        if (seconds) seconds->push_back({what, std::chrono::duration<double>(t1 - t0).count()});
        t0 = t1;
    };
    set_model_edit({}, "");
    json base = compute_baselines();
    lap("the model as is");
    if (check) check(base);
    add_special_point_truth(base);  // from the cached runs of the model as is
    lap("the 50-digit truth");
    std::vector<std::pair<std::string, json>> noise;
    for (const unsigned seed : kBlessNoiseSeeds) {
        const std::string label = "literal noise seed " + std::to_string(seed);
        set_model_edit(literal_noise(seed), label);
        noise.push_back({label, compute_baselines()});
        lap(label);
    }
    set_model_edit({}, "");
    if (more_noise) {
        auto more = more_noise();
        lap("waiting for the other noise runs");
        noise.insert(noise.begin(), more.begin(), more.end());
    }
    json out = calibrate(std::move(base), noise);
    lap("calibration");
    return out;
}

namespace {

// The pinned quantities of one point pair that moved by more than their tolerance (the
// independent measure of sensitivity: the two computed runs compared here, not by
// compare_baselines), by kind as compare_baselines names kinds.
void sensitive_quantities(const SectionFields& s, const json& pinned_point, const json& a, const json& b,
                          std::map<std::string, int>& kinds) {
    for (const auto& k0 : s.keys) {
        const std::string k = field_of(s, k0);
        if (!a.contains(k)) continue;
        const double tol = pinned_point.contains("tolerances") && pinned_point["tolerances"].contains(k)
                               ? pinned_point["tolerances"][k].get<double>()
                               : floor_tolerance(s.section, k);
        const bool rel = relative_tolerance(k);
        if (pinned_point.contains("fragile")) return;  // listed apart, never a move
        const bool fragile = false;
        std::string kind = k == "eigenvalues" ? "eigenvalue" : k == "min" || k == "max" ? "state" : k == "parameters" ? "parameter" : k == "t" ? "time" : k;
        auto one = [&](const json& x, const json& y) {
            if (x.is_null() && y.is_null()) return;
            if (x.is_null() != y.is_null()) {
                if (!fragile) ++kinds[kind];  // a fragile point's number turning undefined: fragile, not a move
                return;
            }
            const double u = x.get<double>(), w = y.get<double>();
            if (std::abs(u - w) > tol * (rel ? 1.0 + std::abs(u) : 1.0) * (fragile ? kFragileFactor : 1.0)) ++kinds[kind];
        };
        const json& x = a[k];
        const json& y = b.contains(k) ? b[k] : json(nullptr);
        if (x.is_array()) {
            for (std::size_t i = 0; i < x.size(); ++i) {
                if (x[i].is_array())
                    for (std::size_t q = 0; q < x[i].size(); ++q) one(x[i][q], y[i][q]);
                else
                    one(x[i], y[i]);
            }
        } else {
            one(x, y);
        }
    }
}

std::map<std::string, int> sensitivity(const json& pinned, const json& unedited, const json& edited) {
    std::map<std::string, int> kinds;
    for (const auto& s : sections()) {
        if (!edited.contains(s.section) || !unedited.contains(s.section)) continue;
        for (const auto& [run, a] : unedited[s.section].items()) {
            if (!edited[s.section].contains(run) || !pinned[s.section].contains(run)) continue;
            const json& b = edited[s.section][run];
            const json& pr = pinned[s.section][run];
            auto run_fragile = [&](const std::string& what) { return pr.contains("fragile") && pr["fragile"].contains(what); };
            if (a.contains("error") || b.contains("error")) {
                if (a.value("error", "") != b.value("error", "") && !run_fragile("run")) ++kinds["structure"];
                continue;
            }
            for (const auto& c : s.counts)
                if (a[c] != b[c] && !run_fragile(c)) ++kinds["structure"];
            if (a.contains("hopf") && std::abs(a["hopf"].get<double>() - b["hopf"].get<double>()) >
                                          pinned[s.section][run].value("tolerances", json::object()).value("hopf", floor_tolerance("cycles", "hopf")))
                ++kinds["parameter"];
            const json& pp = pinned[s.section][run][s.points];
            const json& ap = a[s.points];
            const json& bp = b[s.points];
            // The unedited run's points against the pinned ones (for their tolerances), and
            // against the edited run's.
            const std::vector<int> to_pinned = pair_points(ap, pp, s.within, s.where);
            const std::vector<int> to_edited = pair_points(ap, bp, s.within, s.where);
            std::set<int> paired;
            for (std::size_t i = 0; i < ap.size(); ++i) {
                const json& pinned_point = to_pinned[i] >= 0 ? pp[to_pinned[i]] : json::object();
                const bool fragile = pinned_point.contains("fragile");
                const bool events = std::string(s.section) == "simulations";  // their change is the list's, below
                if (to_edited[i] < 0) {
                    if (!fragile && !events) ++kinds["structure"];
                    continue;
                }
                paired.insert(to_edited[i]);
                if (fragile && another_point(s.section, ap[i], bp[to_edited[i]])) continue;  // a fragile item
                if (std::string(s.section) == "cycles" && !fragile)
                    for (const char* k : {"unstable_before", "unstable_after"})
                        if (ap[i][k] != bp[to_edited[i]][k]) ++kinds["structure"];
                sensitive_quantities(s, pinned_point, ap[i], bp[to_edited[i]], kinds);
            }
            if (std::string(s.section) == "simulations") {
                std::vector<std::string> ta, tb;
                for (const auto& e : ap) ta.push_back(e["type"]);
                for (const auto& e : bp) tb.push_back(e["type"]);
                if (ta != tb && !run_fragile("events")) ++kinds["structure"];
            } else if (!run_fragile(s.points)) {
                kinds["structure"] += int(bp.size() - paired.size());
            }
        }
    }
    return kinds;
}

}  // namespace

json detection_table(const json& pinned, const json& unedited, double relative, const std::vector<std::string>& families,
                     const json& claims) {
    json rows = json::array();
    std::set<std::string> all_kinds;
    // The pinned file restricted to the sections computed here (the others are not compared).
    json restricted = pinned;
    for (const auto& s : sections())
        if (!unedited.contains(s.section)) restricted.erase(s.section);
    for (const auto& family : families) {
        set_model_edit(family_edit(family, relative), "family " + family + " x (1 + " + fmt("%g", relative) + ")");
        // The sections the unedited baselines have, computed on the machine's cores.
        std::vector<std::string> run_kinds_computed;
        for (const auto* k : run_kinds())
            if (unedited.contains(k->section())) run_kinds_computed.push_back(k->name());
        const json edited = compute_baselines(run_kinds_computed);
        const auto sens = sensitivity(pinned, unedited, edited);
        const auto cmp = compare_with_baselines(restricted, edited, claims);
        std::map<std::string, int> reported;
        for (const auto& d : cmp.moves) ++reported[d.kind];
        json kinds = json::object();
        std::set<std::string> keys;
        for (const auto& [k, n] : sens) keys.insert(k);
        for (const auto& [k, n] : reported) keys.insert(k);
        int moves = 0;
        for (const auto& k : keys) {
            const int a = sens.count(k) ? sens.at(k) : 0;
            const int b = reported.count(k) ? reported.at(k) : 0;
            kinds[k] = {{"sensitive", a}, {"detected", std::min(a, b)}, {"reported", b}};
            moves += b;
            all_kinds.insert(k);
        }
        rows.push_back({{"family", family}, {"kinds", kinds}, {"moves", moves}, {"fragile", cmp.fragile.size()}});
    }
    set_model_edit({}, "");
    return {{"relative_edit", relative}, {"families", rows}, {"kinds", all_kinds}};
}

}  // namespace f15::golden
