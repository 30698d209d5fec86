#include "f15/golden/baselines.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "f15/golden/scorecard.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "f15/io/atomic_file.hpp"
#include "f15/model/fast_model.hpp"
#include "f15/model/generated_slots.hpp"

namespace f15::golden {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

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

json vec(const Eigen::VectorXd& v) {
    json a = json::array();
    for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
    return a;
}

// A number, or NaN for null (a quantity not defined at the point, such as l1 at a kink).
double number_or_nan(const json& j) { return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>(); }

// Which claims read which runs.
std::map<std::string, std::vector<std::string>> claims_by_run(const json& claims) {
    std::map<std::string, std::vector<std::string>> m;
    for (const auto& c : claims.at("claims"))
        for (const auto& r : c.value("runs", json::array())) m[r.get<std::string>()].push_back(c.at("id"));
    return m;
}

}  // namespace

json compute_baselines() {
    json eq = json::object(), sims = json::object();
    for (const auto& name : thesis_run_names()) {
        // A run that fails under a model edit (its start no longer converges) is recorded as such.
        const aircraft::RunResult* rp = nullptr;
        try {
            rp = &thesis_run(name);
        } catch (const std::exception& e) {
            eq[name] = {{"error", e.what()}};
            continue;
        }
        const auto& r = *rp;
        json pts = json::array();
        for (std::size_t b = 0; b < r.branches.size(); ++b)
            for (const auto& sp : r.branches[b].branch.special) {
                json ev = json::array();
                for (const auto& l : sp.eigenvalues) ev.push_back({l.real(), l.imag()});
                json p = {{"branch", b}, {"type", engine::to_string(sp.type)}, {"parameter", sp.lambda},
                          {"state", vec(sp.u)}, {"eigenvalues", ev}};
                if (sp.type == engine::PointType::HB) {
                    p["frequency"] = sp.frequency;
                    p["lyapunov1"] = std::isfinite(sp.lyapunov1) ? json(sp.lyapunov1) : json(nullptr);
                }
                pts.push_back(p);
            }
        eq[name] = {{"branches", r.branches.size()}, {"special_points", pts}};
    }
    json curves = json::object();
    for (const auto& name : thesis_curve_names()) {
        const aircraft::CurveRunResult* rp = nullptr;
        try {
            rp = &thesis_curve(name);
        } catch (const std::exception& e) {
            curves[name] = {{"error", e.what()}};
            continue;
        }
        json pts = json::array();
        for (std::size_t c = 0; c < rp->curves.size(); ++c)
            for (const auto& sp : rp->curves[c].curve.special) {
                json p = {{"curve", c}, {"type", engine::to_string(sp.type)}, {"parameters", {sp.point.a, sp.point.b}},
                          {"state", vec(sp.point.u)}};
                if (rp->spec.start_type == engine::PointType::HB) p["frequency"] = sp.point.frequency;
                pts.push_back(p);
            }
        curves[name] = {{"curves", rp->curves.size()}, {"special_points", pts}};
    }
    for (const auto& name : thesis_simulation_names()) {
        const aircraft::SimulationResult* rp = nullptr;
        try {
            rp = &thesis_simulation(name);
        } catch (const std::exception& e) {
            sims[name] = {{"error", e.what()}};
            continue;
        }
        const auto& r = *rp;
        json evs = json::array();
        for (const auto& e : r.events) evs.push_back({{"type", e.type}, {"t", e.t}, {"state", vec(e.state)}});
        sims[name] = {{"events", evs}};
    }
    json cycles = json::object();
    for (const auto& name : thesis_cycle_names()) {
        const aircraft::CycleRunResult* rp = nullptr;
        try {
            rp = &thesis_cycles(name);
        } catch (const std::exception& e) {
            cycles[name] = {{"error", e.what()}};
            continue;
        }
        json pts = json::array();
        for (const auto& sp : rp->family.special) {
            pts.push_back({{"type", engine::to_string(sp.type)}, {"parameter", sp.orbit.lambda}, {"period", sp.orbit.period},
                           {"min", vec(sp.orbit.profile.nodes.rowwise().minCoeff())},
                           {"max", vec(sp.orbit.profile.nodes.rowwise().maxCoeff())},
                           {"unstable_before", sp.unstable_before}, {"unstable_after", sp.unstable_after}});
        }
        cycles[name] = {{"hopf", rp->hopf.lambda}, {"orbits", rp->family.orbits.size()}, {"special_points", pts}};
    }
    return {{"schema", "f15check-baselines/1"},
            {"written_by", "f15check bless (from a computed run; never edited by hand)"},
            {"model_edit", model_edit_label().empty() ? "none" : model_edit_label()},
            {"trigonometry", model::trigonometry_kernel()},
            {"equilibria", eq},
            {"simulations", sims},
            {"curves", curves},
            {"cycles", cycles}};
}

json load_baselines() {
    const json b = read_golden_file("baselines.json", "f15check-baselines/1", " (write it with `f15check bless`)");
    const std::string path = repository_root() + "/golden/baselines.json";
    for (const char* k : {"equilibria", "simulations"})
        if (!b.contains(k) || !b[k].is_object()) throw std::runtime_error(path + ": " + k + ": missing or not an object");
    return b;
}

void write_baselines(const json& b) {
    const fs::path path = fs::path(repository_root()) / "golden/baselines.json";
    // What is written must read back: a document the schema rejects is never written.
    const std::string v = golden_schema_violation(b, "f15check-baselines/1");
    if (!v.empty()) throw std::runtime_error(path.string() + " (not written): the new baselines violate their schema: " + v);
    io::write_file_atomically(path, b.dump(1) + "\n");
}

std::string trigonometry_mismatch(const json& baselines) {
    const std::string here = model::trigonometry_kernel();
    const std::string then = baselines.value("trigonometry", std::string("unrecorded"));
    if (then == here) return "";
    return "the baselines were blessed with the sine and cosine kernel '" + then + "', this machine runs '" + here +
           "': results differ in the last bits, and some pinned quantities are sensitive to those (README, findings)";
}

std::vector<DriftItem> compare_baselines(const json& old_b, const json& new_b, const json& claims) {
    std::vector<DriftItem> out;
    const auto touches = claims_by_run(claims);
    auto claims_of = [&](const std::string& run) {
        const auto it = touches.find(run);
        return it == touches.end() ? std::vector<std::string>{} : it->second;
    };
    auto compare = [&](const std::string& what, const std::string& run, double a, double b, double tol, bool relative) {
        if (std::isnan(a) && std::isnan(b)) return;  // not defined in either (null in the JSON)
        const double scale = relative ? 1.0 + std::abs(a) : 1.0;
        if (!(std::abs(a - b) <= tol * scale)) out.push_back({what, a, b, tol * scale, claims_of(run), ""});
    };
    for (const auto& [run, o] : old_b.at("equilibria").items()) {
        if (!new_b.at("equilibria").contains(run)) {
            out.push_back({run, 0, 0, 0, claims_of(run), "run removed"});
            continue;
        }
        const auto& n = new_b["equilibria"][run];
        if (n.contains("error") || o.contains("error")) {
            if (n.value("error", "") != o.value("error", ""))
                out.push_back({run, 0, 0, 0, claims_of(run), n.contains("error") ? "the run failed: " + n["error"].get<std::string>() : "the run no longer fails"});
            continue;
        }
        const auto& op = o.at("special_points");
        const auto& np = n.at("special_points");
        if (op.size() != np.size())
            out.push_back({run + ": special points", double(op.size()), double(np.size()), 0, claims_of(run), "the number of special points changed"});
        std::map<std::string, int> seen;
        for (std::size_t i = 0; i < std::min(op.size(), np.size()); ++i) {
            const std::string type = op[i]["type"];
            const std::string label = run + ": " + type + " " + std::to_string(++seen[type]) + " (branch " +
                                      std::to_string(op[i]["branch"].get<int>() + 1) + ")";
            if (np[i]["type"] != type || np[i]["branch"] != op[i]["branch"]) {
                out.push_back({label, 0, 0, 0, claims_of(run), "now " + np[i]["type"].get<std::string>() + " on branch " +
                                                                   std::to_string(np[i]["branch"].get<int>() + 1)});
                continue;
            }
            compare(label + ": parameter", run, op[i]["parameter"], np[i]["parameter"], kParameterTolerance, false);
            for (int k = 0; k < 8; ++k)
                compare(label + ": state[" + std::to_string(k) + "]", run, op[i]["state"][k], np[i]["state"][k], kStateTolerance, true);
            for (std::size_t k = 0; k < op[i]["eigenvalues"].size(); ++k)
                for (int c = 0; c < 2; ++c)
                    compare(label + ": eigenvalue " + std::to_string(k + 1) + (c ? " imag" : " real"), run, op[i]["eigenvalues"][k][c],
                            np[i]["eigenvalues"][k][c], kStateTolerance, true);
            if (type == "HB") {
                compare(label + ": frequency", run, op[i]["frequency"], np[i]["frequency"], kStateTolerance, true);
                compare(label + ": lyapunov1", run, number_or_nan(op[i]["lyapunov1"]), number_or_nan(np[i]["lyapunov1"]),
                        kLyapunovTolerance, true);
            }
        }
    }
    const json no_cycles = json::object();
    const json& new_cycles = new_b.contains("cycles") ? new_b["cycles"] : no_cycles;
    for (const auto& [run, o] : (old_b.contains("cycles") ? old_b["cycles"] : no_cycles).items()) {
        if (!new_cycles.contains(run)) {
            out.push_back({run, 0, 0, 0, claims_of(run), "cycle run removed"});
            continue;
        }
        const auto& n = new_cycles[run];
        if (n.contains("error") || o.contains("error")) {
            if (n.value("error", "") != o.value("error", ""))
                out.push_back({run, 0, 0, 0, claims_of(run), n.contains("error") ? "the cycle run failed: " + n["error"].get<std::string>() : "the cycle run no longer fails"});
            continue;
        }
        compare(run + ": Hopf point", run, o.at("hopf"), n.at("hopf"), kParameterTolerance, false);
        const auto& op = o.at("special_points");
        const auto& np = n.at("special_points");
        if (op.size() != np.size())
            out.push_back({run + ": cycle special points", double(op.size()), double(np.size()), 0, claims_of(run), "the number of special points of the cycle family changed"});
        std::map<std::string, int> seen;
        for (std::size_t i = 0; i < std::min(op.size(), np.size()); ++i) {
            const std::string type = op[i]["type"];
            const std::string label = run + ": " + type + " " + std::to_string(++seen[type]);
            if (np[i]["type"] != type) {
                out.push_back({label, 0, 0, 0, claims_of(run), "now " + np[i]["type"].get<std::string>()});
                continue;
            }
            compare(label + ": parameter", run, op[i]["parameter"], np[i]["parameter"], kCycleParameterTolerance, false);
            compare(label + ": period", run, op[i]["period"], np[i]["period"], kCycleShapeTolerance, true);
            for (int k = 0; k < 8; ++k) {
                compare(label + ": min state[" + std::to_string(k) + "]", run, op[i]["min"][k], np[i]["min"][k], kCycleShapeTolerance, true);
                compare(label + ": max state[" + std::to_string(k) + "]", run, op[i]["max"][k], np[i]["max"][k], kCycleShapeTolerance, true);
            }
        }
    }
    // The two-parameter curves' codimension-2 points and ends (baselines blessed before curves
    // existed have none: then every curve is new, and says so).
    const json no_curves = json::object();
    const json& old_curves = old_b.contains("curves") ? old_b["curves"] : no_curves;
    const json& new_curves = new_b.contains("curves") ? new_b["curves"] : no_curves;
    for (const auto& [run, n] : new_curves.items())
        if (!old_curves.contains(run)) out.push_back({run, 0, 0, 0, claims_of(run), "curve run not in the baselines (bless to pin it)"});
    for (const auto& [run, o] : old_curves.items()) {
        if (!new_curves.contains(run)) {
            out.push_back({run, 0, 0, 0, claims_of(run), "curve run removed"});
            continue;
        }
        const auto& n = new_curves[run];
        if (n.contains("error") || o.contains("error")) {
            if (n.value("error", "") != o.value("error", ""))
                out.push_back({run, 0, 0, 0, claims_of(run), n.contains("error") ? "the curve failed: " + n["error"].get<std::string>() : "the curve no longer fails"});
            continue;
        }
        const auto& op = o.at("special_points");
        const auto& np = n.at("special_points");
        if (op.size() != np.size())
            out.push_back({run + ": special points", double(op.size()), double(np.size()), 0, claims_of(run), "the number of special points changed"});
        std::map<std::string, int> seen;
        for (std::size_t i = 0; i < std::min(op.size(), np.size()); ++i) {
            const std::string type = op[i]["type"];
            const std::string label = run + ": " + type + " " + std::to_string(++seen[type]) + " (curve " +
                                      std::to_string(op[i]["curve"].get<int>() + 1) + ")";
            if (np[i]["type"] != type || np[i]["curve"] != op[i]["curve"]) {
                out.push_back({label, 0, 0, 0, claims_of(run), "now " + np[i]["type"].get<std::string>() + " on curve " +
                                                                   std::to_string(np[i]["curve"].get<int>() + 1)});
                continue;
            }
            for (int k = 0; k < 2; ++k)
                compare(label + ": parameter " + std::to_string(k + 1), run, op[i]["parameters"][k], np[i]["parameters"][k],
                        kCurveParameterTolerance, false);
            for (int k = 0; k < 8; ++k)
                compare(label + ": state[" + std::to_string(k) + "]", run, op[i]["state"][k], np[i]["state"][k], kCurveStateTolerance, true);
            if (op[i].contains("frequency"))
                compare(label + ": frequency", run, op[i]["frequency"], np[i]["frequency"], kCurveStateTolerance, true);
        }
    }
    for (const auto& [sim, o] : old_b.at("simulations").items()) {
        if (!new_b.at("simulations").contains(sim)) {
            out.push_back({sim, 0, 0, 0, claims_of(sim), "simulation removed"});
            continue;
        }
        const auto& nsim = new_b["simulations"][sim];
        if (nsim.contains("error") || o.contains("error")) {
            if (nsim.value("error", "") != o.value("error", ""))
                out.push_back({sim, 0, 0, 0, claims_of(sim), nsim.contains("error") ? "the simulation failed: " + nsim["error"].get<std::string>() : "the simulation no longer fails"});
            continue;
        }
        const auto& oe = o.at("events");
        const auto& ne = nsim.at("events");
        std::vector<std::string> ot, nt;
        for (const auto& e : oe) ot.push_back(e["type"]);
        for (const auto& e : ne) nt.push_back(e["type"]);
        if (ot != nt) {
            std::string a, b;
            for (const auto& t : ot) a += t + " ";
            for (const auto& t : nt) b += t + " ";
            out.push_back({sim + ": events", double(ot.size()), double(nt.size()), 0, claims_of(sim), "events were [" + a + "], now [" + b + "]"});
        }
        for (std::size_t i = 0; i < std::min(oe.size(), ne.size()); ++i)
            if (oe[i]["type"] == ne[i]["type"])
                compare(sim + ": " + oe[i]["type"].get<std::string>() + " time", sim, oe[i]["t"], ne[i]["t"], kEventTolerance, false);
    }
    return out;
}

std::vector<SensitivityRow> transcription_sensitivity() {
    const json claims = load_claims();
    set_model_edit({}, "");
    const auto base = evaluate_claims(claims, false, /*skip_cycle_families=*/true);
    // The candidates, one row per (ambiguity, source); a candidate may replace several literals.
    std::vector<std::pair<std::string, std::string>> keys;
    std::map<std::pair<std::string, std::string>, std::string> texts;
    for (const auto& c : model::generated::kLiteralCandidates) {
        const auto key = std::make_pair(std::string(c.ambiguity), std::string(c.source));
        if (!texts.count(key)) keys.push_back(key);
        texts[key] += (texts[key].empty() ? "" : ", ") + std::string(c.text);
    }
    keys.push_back({"A-22", "D"});
    texts[{"A-22", "D"}] = "-0.0872665";
    std::vector<SensitivityRow> rows;
    for (const auto& key : keys) {
        set_model_edit([key](model::ModelVariant& v) { v.use_candidate(key.first, key.second); }, key.first + ":" + key.second);
        const auto moved = evaluate_claims(claims, /*tolerate_failures=*/true, /*skip_cycle_families=*/true);
        SensitivityRow row{key.first, key.second, texts[key], 0, 0.0, "", {}};
        for (std::size_t i = 0; i < base.size(); ++i)
            for (std::size_t j = 0; j < base[i].checks.size(); ++j) {
                const auto& a = base[i].checks[j];
                const auto& b = moved[i].checks[j];
                const double d = std::abs(a.measured - b.measured);
                const bool nan_change = std::isnan(a.measured) != std::isnan(b.measured);
                if (nan_change || d > 1e-6 * (1.0 + std::abs(a.measured))) {
                    ++row.checks_moved;
                    const double r = nan_change ? INFINITY : (a.tolerance > 0 ? d / a.tolerance : INFINITY);
                    if (r > row.largest_move_over_tolerance) {
                        row.largest_move_over_tolerance = r;
                        row.largest_move_check = a.measure;
                    }
                }
                if (a.status != b.status) row.status_changes.push_back(a.measure + ": " + a.status + " -> " + b.status);
            }
        rows.push_back(std::move(row));
    }
    set_model_edit({}, "");
    return rows;
}

}  // namespace f15::golden
