#pragma once
// What drift's comparison of pinned baselines is made of (private to checks/golden/src): the
// tolerance floors, the Comparison that collects moved quantities and structural changes, and
// the pairing of special points. Each run kind's comparison of its pinned entry
// (RunKind::compare, kinds/*.cpp) is written with these.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "f15/golden/baselines.hpp"

namespace f15::golden::comparison {

using nlohmann::json;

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
inline double tolerance_of(const json& entry, const std::string& section, const std::string& key) {
    if (entry.contains("tolerances") && entry["tolerances"].contains(key)) return entry["tolerances"][key].get<double>();
    return floor_tolerance(section, key);
}

inline std::string fragile_reason(const json& entry) { return entry.contains("fragile") ? entry["fragile"].get<std::string>() : ""; }

// The run's fragile counts and points that may appear ("branches", "special_points", ...).
inline std::string run_fragile(const json& run, const std::string& what) {
    if (!run.contains("fragile") || !run["fragile"].contains(what)) return "";
    return run["fragile"][what].get<std::string>();
}

// A number, or NaN for null (a quantity not defined at the point, such as l1 at a kink).
inline double number_or_nan(const json& j) { return j.is_null() ? kNaN : j.get<double>(); }

// Which claims read which runs.
inline std::map<std::string, std::vector<std::string>> claims_by_run(const json& claims) {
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

inline std::string location_text(const json& p, const char* where) {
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
inline void compare_points(Comparison& c, const std::string& run, const json& o, const json& op, const json& np, const char* within,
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

// The four kinds' comparisons (baseline_comparison.cpp), which their RunKind::compare call.
void compare_equilibria(Comparison& c, const std::string& run, const json& o, const json& n);
void compare_cycles(Comparison& c, const std::string& run, const json& o, const json& n);
void compare_curves(Comparison& c, const std::string& run, const json& o, const json& n);
void compare_simulation(Comparison& c, const std::string& sim, const json& o, const json& n);

}  // namespace f15::golden::comparison
