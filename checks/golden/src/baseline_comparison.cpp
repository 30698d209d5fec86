// compare_baselines: every quantity compute_baselines pins, old against new, and the summary of
// the moves per special point or event (drift's one line each).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <cstdio>

#include "f15/golden/baselines.hpp"

namespace f15::golden {

using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Special points are located to 1e-10 in the parameter (ContinuationSettings::locate_tolerance);
// 1e-7 leaves a thousandfold margin for rounding differences between machines and libms.
constexpr double kParameterTolerance = 1e-7;
// States and eigenvalues at a located point inherit the location error through the branch's
// slope (du/dlambda up to ~1e2 here): 1e-6, relative to 1 + |x|.
constexpr double kStateTolerance = 1e-6;
// The first Lyapunov coefficient comes from central differences (~1e-8 relative): 1e-5 relative.
constexpr double kLyapunovTolerance = 1e-5;
// Event times: the convergence study (tests [simulation]) moves them by < 2e-6 s between
// integrator tolerances 1e-6 and 1e-11; 1e-4 s.
constexpr double kEventTolerance = 1e-4;
// The state at an event moves with the event's time: within its 1e-4 s, by |dx/dt| x 1e-4 s, and
// the rates in a recovery reach ~10 deg/s (rad/s^2): 1e-3 relative to 1 + |x|.
constexpr double kEventStateTolerance = 1e-3;
// Cycle bifurcations are located to 1e-7 in the parameter (CycleSettings::locate_tolerance); 1e-5
// leaves a hundredfold margin. At a fold of cycles the orbit moves like the square root of the
// parameter error (~3e-4 for 1e-7): periods and extents to 1e-3 relative.
constexpr double kCycleParameterTolerance = 1e-5;
constexpr double kCycleShapeTolerance = 1e-3;
// Codimension-2 points on the two-parameter curves are located to 1e-9 in |da| + |db|, on test
// functions some of which are central differences (l1 at a GH: third derivatives, ~1e-8 relative)
// and in the F-15's case near curve-fit breakpoints: 1e-6 in the parameters, 1e-5 relative in
// the state and the Hopf frequency.
constexpr double kCurveParameterTolerance = 1e-6;
constexpr double kCurveStateTolerance = 1e-5;

// The tolerance of one pinned quantity: the point's calibrated one (bless: the numerics' floor or
// a safety factor times the spread seen under last-bit noise, whichever is larger), else the floor.
double tolerance_of(const json& entry, const std::string& section, const std::string& key) {
    if (entry.contains("tolerances") && entry["tolerances"].contains(key)) return entry["tolerances"][key].get<double>();
    return floor_tolerance(section, key);
}

std::string fragile_reason(const json& entry) { return entry.contains("fragile") ? entry["fragile"].get<std::string>() : ""; }

// The run's fragile counts and points that may appear ("branches", "special_points", ...).
std::string run_fragile(const json& run, const std::string& what) {
    if (!run.contains("fragile") || !run["fragile"].contains(what)) return "";
    return run["fragile"][what].get<std::string>();
}

// A number, or NaN for null (a quantity not defined at the point, such as l1 at a kink).
double number_or_nan(const json& j) { return j.is_null() ? kNaN : j.get<double>(); }

// Which claims read which runs.
std::map<std::string, std::vector<std::string>> claims_by_run(const json& claims) {
    std::map<std::string, std::vector<std::string>> m;
    for (const auto& c : claims.at("claims"))
        for (const auto& r : c.value("runs", json::array())) m[r.get<std::string>()].push_back(c.at("id"));
    return m;
}

class Comparison {
public:
    explicit Comparison(const json& claims) : touches_(claims_by_run(claims)) {}

    std::vector<DriftItem> items;

    std::vector<std::string> claims_of(const std::string& run) const {
        const auto it = touches_.find(run);
        return it == touches_.end() ? std::vector<std::string>{} : it->second;
    }
    // The fragile point being compared ("" for none): its reason, set by compare_points.
    std::string fragile;
    bool truth_disabled = false;

    // A structural change (a run, section, point or count that appeared, vanished or changed);
    // fragile with a reason: listed apart, not a move.
    void changed(const std::string& run, const std::string& point, const std::string& note, double old_value = 0,
                 double new_value = 0, const std::string& fragile_because = "") {
        DriftItem d;
        d.what = point;
        d.old_value = old_value;
        d.new_value = new_value;
        d.claims = claims_of(run);
        d.note = note;
        d.section = section_;
        d.run = run;
        d.point = point;
        d.kind = "structure";
        d.fragile = !fragile_because.empty();
        d.fragile_reason = fragile_because;
        items.push_back(std::move(d));
    }
    // One pinned number; relative: the tolerance scales with 1 + |old|. A fragile point's numbers
    // are allowed kFragileFactor times their tolerance; beyond (or undefined in one only) they are
    // a fragile item, listed apart, not a move.
    // what: the name drift prints for it, point + ": " + component unless given.
    void number(const std::string& run, const std::string& point, double location, const std::string& component,
                const std::string& kind, double a, double b, double tol, bool relative, const std::string& what = "") {
        if (std::isnan(a) && std::isnan(b)) return;  // not defined in either (null in the JSON)
        const double move = std::abs(a - b) / (1.0 + std::abs(a));
        if (kind == "state") point_moves_[point].first = std::max(point_moves_[point].first, move);
        if (kind == "eigenvalue") point_moves_[point].second = std::max(point_moves_[point].second, move);
        const double scale = (relative ? 1.0 + std::abs(a) : 1.0) * (fragile.empty() ? 1.0 : kFragileFactor);
        if (std::abs(a - b) <= tol * scale) return;
        DriftItem d;
        d.what = what.empty() ? point + ": " + component : what;
        d.old_value = a;
        d.new_value = b;
        d.tolerance = tol * scale;
        d.claims = claims_of(run);
        d.section = section_;
        d.run = run;
        d.point = point;
        d.component = component;
        d.kind = kind;
        d.location = location;
        if (section_ == "simulations") d.location_name = "t";
        d.relative_move = move;
        if (!fragile.empty()) {  // the looser rule: listed apart, never a move
            d.fragile = true;
            d.fragile_reason = fragile;
        }
        items.push_back(std::move(d));
    }
    void count(const std::string& run, const std::string& point, const std::string& what, const json& o, const json& n,
               const std::string& fragile_because = "") {
        if (o != n)
            changed(run, point + ": " + what, "the number of " + what + " changed", o.get<double>(), n.get<double>(), fragile_because);
    }
    // A section's runs: each old run present in the new, each new run present in the old, errors
    // equal. Calls each(run, old, new) for the runs both computed.
    template <class Each>
    void section(const json& old_b, const json& new_b, const std::string& key, const std::string& kind, Each each) {
        section_ = key;
        if (!old_b.contains(key) || !new_b.contains(key)) {
            if (old_b.contains(key) != new_b.contains(key))
                changed("", key, old_b.contains(key) ? "the section '" + key + "' is missing from the new results"
                                                     : "the section '" + key + "' is missing from the baselines (bless to pin it)");
            return;
        }
        const json& os = old_b[key];
        const json& ns = new_b[key];
        for (const auto& entry : ns.items())
            if (!os.contains(entry.key())) changed(entry.key(), entry.key(), kind + " not in the baselines (bless to pin it)");
        for (const auto& [run, o] : os.items()) {
            if (!ns.contains(run)) {
                changed(run, run, kind + " removed");
                continue;
            }
            const json& n = ns[run];
            if (n.contains("error") || o.contains("error")) {
                if (n.value("error", "") != o.value("error", ""))
                    changed(run, run, n.contains("error") ? "the " + kind + " failed: " + n["error"].get<std::string>()
                                                          : "the " + kind + " no longer fails",
                            0, 0, run_fragile(o, "run"));
                continue;
            }
            each(run, o, n);
        }
    }
    const std::string& section_name() const { return section_; }

    // Each item's point's largest state and eigenvalue moves (all its components seen).
    void attach_point_moves() {
        for (auto& d : items) {
            const auto it = point_moves_.find(d.point);
            if (it == point_moves_.end()) continue;
            d.point_state_move = it->second.first;
            d.point_eigenvalue_move = it->second.second;
        }
    }

private:
    std::map<std::string, std::pair<double, double>> point_moves_;  // point: (state, eigenvalues)
    std::map<std::string, std::vector<std::string>> touches_;
    std::string section_;  // the section being compared
};

std::string location_text(const json& p, const char* where) {
    char buf[64];
    if (std::string(where) == "parameters")
        std::snprintf(buf, sizeof buf, "(%.10g, %.10g)", p[where][0].get<double>(), p[where][1].get<double>());
    else
        std::snprintf(buf, sizeof buf, "%.10g", p[where].get<double>());
    return (std::string(where) == "t" ? "t = " : std::string(where) + " ") + buf;
}

// Pairs the pinned and the new special points by type (and branch or curve, `within`) and nearest
// location (pair_points), so that a point appearing or vanishing leaves the others paired. An old
// point left unpaired has vanished (or changed its type), a new one appeared: structural changes,
// fragile ones where bless marked the point (or, for one that appeared, its run) fragile.
// compare(point, i, j) compares the rest of each pair.
template <class Compare>
void compare_points(Comparison& c, const std::string& run, const json& o, const json& op, const json& np, const char* within,
                    const char* where, const Compare& compare) {
    const std::vector<int> pair = pair_points(op, np, within, where);
    std::vector<bool> paired(np.size(), false);
    std::map<std::string, int> seen;
    for (std::size_t i = 0; i < op.size(); ++i) {
        const std::string type = op[i]["type"];
        std::string point = run + ": " + type + " " + std::to_string(++seen[type]);
        if (within) point += std::string(" (") + within + " " + std::to_string(op[i][within].get<int>() + 1) + ")";
        c.fragile = fragile_reason(op[i]);
        if (pair[i] < 0) {
            c.changed(run, point, "vanished (no new " + type + " point near " + location_text(op[i], where) + ")", 0, 0, c.fragile);
        } else if (!c.fragile.empty() && another_point(c.section_name(), op[i], np[pair[i]])) {
            paired[pair[i]] = true;
            c.changed(run, point, "another " + type + " point taken for it (now at " + location_text(np[pair[i]], where) + ")", 0, 0,
                      c.fragile);
        } else {
            paired[pair[i]] = true;
            compare(point, i, std::size_t(pair[i]));
        }
        c.fragile.clear();
    }
    const std::string may_appear = run_fragile(o, "special_points");
    for (std::size_t j = 0; j < np.size(); ++j) {
        if (paired[j]) continue;
        std::string point = run + ": new " + np[j]["type"].get<std::string>() + " at " + location_text(np[j], where);
        if (within) point += std::string(" (") + within + " " + std::to_string(np[j][within].get<int>() + 1) + ")";
        c.changed(run, point, "appeared (not in the baselines)", 0, 0, may_appear);
    }
}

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

}  // namespace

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
    Comparison c(claims);
    // The truth is the blessed model's: under a model edit (new_b's model_edit) it is not compared.
    c.truth_disabled = new_b.value("model_edit", std::string("none")) != "none";
    c.section(old_b, new_b, "equilibria", "run", [&](auto& run, auto& o, auto& n) { compare_equilibria(c, run, o, n); });
    c.section(old_b, new_b, "cycles", "cycle run", [&](auto& run, auto& o, auto& n) { compare_cycles(c, run, o, n); });
    c.section(old_b, new_b, "curves", "curve run", [&](auto& run, auto& o, auto& n) { compare_curves(c, run, o, n); });
    c.section(old_b, new_b, "simulations", "simulation", [&](auto& run, auto& o, auto& n) { compare_simulation(c, run, o, n); });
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
