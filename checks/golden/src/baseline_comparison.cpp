// compare_baselines: every quantity compute_baselines pins, old against new, and the summary of
// the moves per special point or event (drift's one line each).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <cstdio>

#include "f15/golden/baselines.hpp"
#include "f15/golden/run_kinds.hpp"
#include "comparison.hpp"

namespace f15::golden {

using nlohmann::json;

namespace comparison {

void compare_equilibria(Comparison& c, const std::string& run, const json& o, const json& n) {
    const std::string sec = c.section_name();
    c.count(run, run, "branches", o.at("branches"), n.at("branches"), run_fragile(o, "branches"));
    const auto& op = o.at("special_points");
    const auto& np = n.at("special_points");
    compare_points(c, run, o, op, np, "branch", "parameter", [&](const std::string& point, std::size_t i, std::size_t j) {
        const json& p = op[i];
        const json& q = np[j];
        const std::string type = p["type"];
        const double at = p["parameter"];
        c.number(run, point, at, "parameter", "parameter", at, q["parameter"], tolerance_of(p, sec, "parameter"), false);
        for (int k = 0; k < 8; ++k)
            c.number(run, point, at, "state[" + std::to_string(k) + "]", "state", p["state"][k], q["state"][k],
                     tolerance_of(p, sec, "state"), true);
        for (std::size_t k = 0; k < p["eigenvalues"].size(); ++k)
            for (int part = 0; part < 2; ++part)
                c.number(run, point, at, "eigenvalue " + std::to_string(k + 1) + (part ? " imag" : " real"), "eigenvalue",
                         p["eigenvalues"][k][part], q["eigenvalues"][k][part], tolerance_of(p, sec, "eigenvalues"), true);
        if (type == "HB") {
            c.number(run, point, at, "frequency", "frequency", p["frequency"], q["frequency"], tolerance_of(p, sec, "frequency"), true);
            c.number(run, point, at, "lyapunov1", "lyapunov1", number_or_nan(p["lyapunov1"]), number_or_nan(q["lyapunov1"]),
                     tolerance_of(p, sec, "lyapunov1"), true);
        }
        // The machine-independent truth (bless: Newton on the point's defining system in 50 digits
        // with the reference form): the new double result must lie within kTruthFactor x (its
        // pinned error against the truth + the noise spread seen at bless). Compared only for the
        // model as blessed (a model edit moves the truth itself).
        if (p.contains("truth") && !c.truth_disabled) {
            const json& t = p["truth"];
            auto allowed = [&](const char* key) {
                const double spread = p.contains("noise_spread") ? p["noise_spread"].value(key, 0.0) : 0.0;
                return kTruthFactor * (t["error"][key].get<double>() + spread);
            };
            c.number(run, point, at, "parameter against the 50-digit truth", "truth", t["parameter"], q["parameter"], allowed("parameter"),
                     false);
            double worst = 0.0;
            int worst_k = 0;
            for (int k = 0; k < 8; ++k) {
                const double e = std::abs(q["state"][k].get<double>() - t["state"][k].get<double>()) / (1.0 + std::abs(t["state"][k].get<double>()));
                if (e > worst) worst = e, worst_k = k;
            }
            c.number(run, point, at, "state[" + std::to_string(worst_k) + "] against the 50-digit truth", "truth", 0.0, worst,
                     allowed("state"), false);
            if (type == "HB")
                c.number(run, point, at, "frequency against the 50-digit truth", "truth", t["frequency"], q["frequency"],
                         allowed("frequency"), true);
        }
    });
}

void compare_cycles(Comparison& c, const std::string& run, const json& o, const json& n) {
    const std::string sec = c.section_name();
    c.number(run, run + ": Hopf point", o.at("hopf"), "parameter", "parameter", o.at("hopf"), n.at("hopf"), tolerance_of(o, sec, "hopf"),
             false, run + ": Hopf point");
    c.count(run, run, "orbits", o.at("orbits"), n.at("orbits"), run_fragile(o, "orbits"));
    const auto& op = o.at("special_points");
    const auto& np = n.at("special_points");
    compare_points(c, run, o, op, np, nullptr, "parameter", [&](const std::string& point, std::size_t i, std::size_t j) {
        const json& p = op[i];
        const json& q = np[j];
        for (const char* k : {"unstable_before", "unstable_after"})
            if (p[k] != q[k])
                c.changed(run, point, std::string(k) + " (unstable Floquet multipliers) changed", p[k].get<double>(), q[k].get<double>(),
                          c.fragile);
        const double at = p["parameter"];
        c.number(run, point, at, "parameter", "parameter", at, q["parameter"], tolerance_of(p, sec, "parameter"), false);
        c.number(run, point, at, "period", "period", p["period"], q["period"], tolerance_of(p, sec, "period"), true);
        for (int k = 0; k < 8; ++k) {
            c.number(run, point, at, "min state[" + std::to_string(k) + "]", "state", p["min"][k], q["min"][k], tolerance_of(p, sec, "min"), true);
            c.number(run, point, at, "max state[" + std::to_string(k) + "]", "state", p["max"][k], q["max"][k], tolerance_of(p, sec, "max"), true);
        }
    });
}

void compare_curves(Comparison& c, const std::string& run, const json& o, const json& n) {
    const std::string sec = c.section_name();
    c.count(run, run, "curves", o.at("curves"), n.at("curves"), run_fragile(o, "curves"));
    const auto& op = o.at("special_points");
    const auto& np = n.at("special_points");
    compare_points(c, run, o, op, np, "curve", "parameters", [&](const std::string& point, std::size_t i, std::size_t j) {
        const json& p = op[i];
        const json& q = np[j];
        const double at = p["parameters"][0];
        for (int k = 0; k < 2; ++k)
            c.number(run, point, at, "parameter " + std::to_string(k + 1), "parameter", p["parameters"][k], q["parameters"][k],
                     tolerance_of(p, sec, "parameters"), false);
        for (int k = 0; k < 8; ++k)
            c.number(run, point, at, "state[" + std::to_string(k) + "]", "state", p["state"][k], q["state"][k], tolerance_of(p, sec, "state"),
                     true);
        if (p.contains("frequency") || q.contains("frequency"))
            c.number(run, point, at, "frequency", "frequency", p.value("frequency", kNaN), q.value("frequency", kNaN),
                     tolerance_of(p, sec, "frequency"), true);
    });
}

void compare_simulation(Comparison& c, const std::string& sim, const json& o, const json& n) {
    const std::string sec = c.section_name();
    const auto& oe = o.at("events");
    const auto& ne = n.at("events");
    std::vector<std::string> ot, nt;
    for (const auto& e : oe) ot.push_back(e["type"]);
    for (const auto& e : ne) nt.push_back(e["type"]);
    if (ot != nt) {
        std::string a, b;
        for (const auto& t : ot) a += t + " ";
        for (const auto& t : nt) b += t + " ";
        c.changed(sim, sim + ": events", "events were [" + a + "], now [" + b + "]", double(ot.size()), double(nt.size()),
                  run_fragile(o, "events"));
    }
    // Events paired by type and nearest time (an event appearing leaves the others paired); the
    // change of the list is reported above, once.
    const std::vector<int> pair = pair_points(oe, ne, nullptr, "t");
    std::map<std::string, int> seen;
    for (std::size_t i = 0; i < oe.size(); ++i) {
        const std::string type = oe[i]["type"];
        const std::string point = sim + ": " + type + " " + std::to_string(++seen[type]);
        if (pair[i] < 0) continue;
        const json& e = oe[i];
        const json& f = ne[pair[i]];
        c.fragile = fragile_reason(e);
        if (!c.fragile.empty() && another_point("simulations", e, f)) {
            c.changed(sim, point, "another " + type + " event taken for it (now at " + location_text(f, "t") + ")", 0, 0, c.fragile);
            c.fragile.clear();
            continue;
        }
        const double t = e["t"];
        c.number(sim, point, t, "time", "time", t, f["t"], tolerance_of(e, sec, "t"), false, sim + ": " + type + " time");
        for (int k = 0; k < 8; ++k)
            c.number(sim, point, t, "state[" + std::to_string(k) + "]", "state", e["state"][k], f["state"][k], tolerance_of(e, sec, "state"),
                     true);
        c.fragile.clear();
    }
}

}  // namespace comparison

using namespace comparison;

double floor_tolerance(const std::string& section, const std::string& key) {
    if (section == "equilibria") {
        if (key == "parameter") return kParameterTolerance;
        if (key == "lyapunov1") return kLyapunovTolerance;
        if (key == "state" || key == "eigenvalues" || key == "frequency") return kStateTolerance;
    } else if (section == "cycles") {
        if (key == "hopf") return kParameterTolerance;
        if (key == "parameter") return kCycleParameterTolerance;
        if (key == "period" || key == "min" || key == "max") return kCycleShapeTolerance;
    } else if (section == "curves") {
        if (key == "parameters") return kCurveParameterTolerance;
        if (key == "state" || key == "frequency") return kCurveStateTolerance;
    } else if (section == "simulations") {
        if (key == "t") return kEventTolerance;
        if (key == "state") return kEventStateTolerance;
    }
    throw std::logic_error("floor_tolerance: no pinned quantity '" + key + "' in section '" + section + "'");
}

double pinned_field_move(const json& a, const json& b, const std::string& key, bool relative) {
    if (!a.contains(key) && !b.contains(key)) return 0.0;
    if (!a.contains(key) || !b.contains(key)) return kNaN;
    double worst = 0.0;
    bool undefined_change = false;
    auto one = [&](const json& x, const json& y) {
        if (x.is_null() || y.is_null()) {
            if (x.is_null() != y.is_null()) undefined_change = true;
            return;
        }
        const double u = x.get<double>(), w = y.get<double>();
        worst = std::max(worst, std::abs(u - w) / (relative ? 1.0 + std::abs(u) : 1.0));
    };
    const json& x = a[key];
    const json& y = b[key];
    if (x.is_array()) {
        for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
            if (x[i].is_array())
                for (std::size_t k = 0; k < std::min(x[i].size(), y[i].size()); ++k) one(x[i][k], y[i][k]);
            else
                one(x[i], y[i]);
        }
    } else {
        one(x, y);
    }
    return undefined_change ? kNaN : worst;
}

bool another_point(const std::string& section, const json& p, const json& q) {
    static const std::map<std::string, std::vector<std::string>> keys = {
        {"equilibria", {"parameter", "state", "eigenvalues", "frequency", "lyapunov1"}},
        {"cycles", {"parameter", "period", "min", "max"}},
        {"curves", {"parameters", "state", "frequency"}},
        {"simulations", {"t", "state"}}};
    for (const auto& k : keys.at(section)) {
        const double m = pinned_field_move(p, q, k, relative_tolerance(k));
        if (m > kSamePointLimit * floor_tolerance(section, k)) return true;  // NaN: not by this rule
    }
    return false;
}

bool relative_tolerance(const std::string& key) { return !(key == "parameter" || key == "parameters" || key == "t" || key == "hopf"); }

std::vector<int> pair_points(const json& op, const json& np, const char* within, const char* where) {
    const std::string w = where;
    auto group = [&](const json& p) { return p["type"].get<std::string>() + (within ? "/" + p[within].dump() : ""); };
    auto distance = [&](const json& a, const json& b) {
        if (w == "parameters") return std::abs(a[w][0].get<double>() - b[w][0].get<double>()) + std::abs(a[w][1].get<double>() - b[w][1].get<double>());
        return std::abs(a[w].get<double>() - b[w].get<double>());
    };
    auto nearest = [&](const json& from, std::size_t i, const json& to) {
        int best = -1;
        double d = INFINITY;
        for (std::size_t j = 0; j < to.size(); ++j) {
            if (group(to[j]) != group(from[i])) continue;
            const double e = distance(from[i], to[j]);
            if (best < 0 || e < d) best = int(j), d = e;
        }
        return best;
    };
    std::vector<int> pair(op.size(), -1);
    std::vector<int> back(np.size(), -1);
    std::vector<int> nearest_old(np.size());
    for (std::size_t j = 0; j < np.size(); ++j) nearest_old[j] = nearest(np, j, op);
    for (std::size_t i = 0; i < op.size(); ++i) {
        const int j = nearest(op, i, np);
        if (j >= 0 && back[j] < 0 && nearest_old[j] == int(i)) pair[i] = j, back[j] = int(i);
    }
    // A group left with as many old as new points (equal locations, or every point shifted past
    // its neighbour's): paired in order.
    std::map<std::string, std::pair<std::vector<int>, std::vector<int>>> left;
    for (std::size_t i = 0; i < op.size(); ++i)
        if (pair[i] < 0) left[group(op[i])].first.push_back(int(i));
    for (std::size_t j = 0; j < np.size(); ++j)
        if (back[j] < 0) left[group(np[j])].second.push_back(int(j));
    for (const auto& [g, l] : left)
        if (l.first.size() == l.second.size())
            for (std::size_t k = 0; k < l.first.size(); ++k) pair[l.first[k]] = l.second[k];
    return pair;
}

DriftComparison compare_with_baselines(const json& old_b, const json& new_b, const json& claims) {
    comparison::Comparison c(claims);
    // The truth is the blessed model's: under a model edit (new_b's model_edit) it is not compared.
    c.truth_disabled = new_b.value("model_edit", std::string("none")) != "none";
    // Each kind's section, compared by the kind (golden/run_kinds.hpp).
    for (const auto* kind : run_kinds())
        c.section(old_b, new_b, kind->section(), kind->drift_label(),
                  [&](auto& run, auto& o, auto& n) { kind->compare(c, run, o, n); });
    c.attach_point_moves();
    DriftComparison r;
    for (auto& d : c.items) (d.fragile ? r.fragile : r.moves).push_back(std::move(d));
    return r;
}

std::vector<DriftItem> compare_baselines(const json& old_b, const json& new_b, const json& claims) {
    return compare_with_baselines(old_b, new_b, claims).moves;
}

std::vector<DriftPoint> drift_points(const std::vector<DriftItem>& items) {
    std::vector<DriftPoint> points;
    std::map<std::string, std::size_t> index;
    for (const auto& d : items) {
        const std::string key = d.point.empty() ? d.what : d.point;
        auto [it, fresh] = index.try_emplace(key, points.size());
        if (fresh) {
            DriftPoint p;
            p.section = d.section;
            p.run = d.run;
            p.point = key;
            p.claims = d.claims;
            p.fragile = d.fragile;
            p.fragile_reason = d.fragile_reason;
            points.push_back(std::move(p));
        }
        DriftPoint& p = points[it->second];
        ++p.components;
        if (d.kind != "structure" && p.location_name.empty()) {
            p.location = d.location;
            p.location_name = d.location_name;
        }
        if (d.kind == "structure") {
            p.notes.push_back(d.note);
            continue;
        }
        double ratio = std::abs(d.new_value - d.old_value) / d.tolerance;
        if (std::isnan(ratio)) ratio = INFINITY;  // a value that became undefined (or defined)
        if (ratio > p.times_tolerance) {
            p.times_tolerance = ratio;
            p.worst_component = d.component;
        }
        p.state_move = std::max(p.state_move, d.point_state_move);
        p.eigenvalue_move = std::max(p.eigenvalue_move, d.point_eigenvalue_move);
    }
    // The points that touch claims first, then structural changes, then the largest moves.
    auto size = [](const DriftPoint& p) { return p.notes.empty() ? p.times_tolerance : INFINITY; };
    std::stable_sort(points.begin(), points.end(), [&](const DriftPoint& a, const DriftPoint& b) {
        if (a.claims.empty() != b.claims.empty()) return !a.claims.empty();
        return size(a) > size(b);
    });
    return points;
}

}  // namespace f15::golden
