#include "f15/golden/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "f15/golden/run_kinds.hpp"
#include "f15/golden/scorecard.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "f15/io/atomic_file.hpp"
#include "f15/model/fast_model.hpp"

namespace f15::golden {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json vec(const Eigen::VectorXd& v) {
    json a = json::array();
    for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
    return a;
}

}  // namespace

// What each kind of run pins (one function a kind: run_kinds.cpp lists them).
json equilibrium_baseline(const aircraft::RunResult& r) {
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
    return {{"branches", r.branches.size()}, {"special_points", pts}};
}

json curve_baseline(const aircraft::CurveRunResult& r) {
    json pts = json::array();
    for (std::size_t c = 0; c < r.curves.size(); ++c)
        for (const auto& sp : r.curves[c].curve.special) {
            json p = {{"curve", c}, {"type", engine::to_string(sp.type)}, {"parameters", {sp.point.a, sp.point.b}},
                      {"state", vec(sp.point.u)}};
            if (r.spec.start_type == engine::PointType::HB) p["frequency"] = sp.point.frequency;
            pts.push_back(p);
        }
    return {{"curves", r.curves.size()}, {"special_points", pts}};
}

json simulation_baseline(const aircraft::SimulationResult& r) {
    json evs = json::array();
    for (const auto& e : r.events) evs.push_back({{"type", e.type}, {"t", e.t}, {"state", vec(e.state)}});
    return {{"events", evs}};
}

json cycle_baseline(const aircraft::CycleRunResult& r) {
    json pts = json::array();
    for (const auto& sp : r.family.special) {
        pts.push_back({{"type", engine::to_string(sp.type)}, {"parameter", sp.orbit.lambda}, {"period", sp.orbit.period},
                       {"min", vec(sp.orbit.profile.nodes.rowwise().minCoeff())},
                       {"max", vec(sp.orbit.profile.nodes.rowwise().maxCoeff())},
                       {"unstable_before", sp.unstable_before}, {"unstable_after", sp.unstable_after}});
    }
    return {{"hopf", r.hopf.lambda}, {"orbits", r.family.orbits.size()}, {"special_points", pts}};
}

namespace {

// One section of the baselines: each thesis run's pinned entry, or its error (a run that fails
// under a model edit, its start no longer converging, is recorded as such).
json section(const RunKind& kind) {
    json s = json::object();
    for (const auto& name : thesis_names(kind)) {
        try {
            s[name] = kind.baseline(name);
        } catch (const std::exception& e) {
            s[name] = {{"error", e.what()}};
        }
    }
    return s;
}

}  // namespace

json compute_baselines(const std::vector<std::string>& kinds) {
    compute_thesis_runs(default_jobs(), kinds);
    json b = {{"schema", "f15check-baselines/1"},
              {"written_by", "f15check bless (from a computed run; never edited by hand)"},
              {"model_edit", model_edit_label().empty() ? "none" : model_edit_label()},
              {"trigonometry", model::trigonometry_kernel()}};
    for (const auto* kind : run_kinds())
        if (kinds.empty() || std::find(kinds.begin(), kinds.end(), kind->name()) != kinds.end()) b[kind->section()] = section(*kind);
    return b;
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
           "': results differ in the last bits" +
           (baselines.contains("calibration") ? std::string(", within the tolerances bless calibrated against last-bit noise (docs/drift.md)")
                                              : std::string(", and these baselines have no calibrated tolerances (bless again)"));
}

}  // namespace f15::golden
