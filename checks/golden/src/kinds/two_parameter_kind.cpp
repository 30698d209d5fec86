// Kind "two_parameter": a fold or Hopf curve in two parameters, started at a special point of an
// equilibrium run (f15/aircraft/curve_run.hpp; outputs in curve_output.hpp).
#include "kinds.hpp"

#include <nlohmann/json.hpp>

#include "f15/aircraft/auto_format.hpp"
#include "f15/aircraft/curve_output.hpp"
#include "f15/aircraft/curve_run.hpp"
#include "f15/aircraft/two_parameter_problem.hpp"
#include "f15/golden/baselines.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "../comparison.hpp"
#include "thesis_cache.hpp"

namespace f15::golden {
namespace {

// The results of the model edit in force on this thread.
ThesisCache<aircraft::CurveRunResult>& cache() { return thesis_cache<aircraft::CurveRunResult>("two_parameter"); }

// The kind's outputs of one run into dir (a staging folder), with AUTO-07p's files if asked.
void write_outputs(const aircraft::CurveRunResult& r, const std::string& name, const std::filesystem::path& dir, bool auto_files) {
    aircraft::write_curve_outputs(r, dir);
    if (auto_files) aircraft::write_auto_files(aircraft::auto_files(r), name, dir);
}

class CurveRun final : public PreparedRun {
public:
    explicit CurveRun(aircraft::CurveRunSpec spec) : spec_(std::move(spec)) {}
    std::string describe() const override {
        return spec_.name + " (" + engine::to_string(spec_.start_type) + " curve from " + spec_.start_run + ", second parameter " +
               aircraft::curve_parameter_name(spec_.second_parameter) + " in [" + number(spec_.second_min) + ", " +
               number(spec_.second_max) + "])";
    }
    void compute() override { result_ = aircraft::run_curve(spec_); }
    void write(const std::filesystem::path& dir, bool auto_files) const override { write_outputs(result_, spec_.name, dir, auto_files); }
    std::string summary() const override {
        int specials = 0;
        for (const auto& c : result_.curves) specials += static_cast<int>(c.curve.special.size());
        return std::to_string(result_.curves.size()) + " curves, " + std::to_string(result_.total_points()) + " points, " +
               std::to_string(specials) + " special points in " + number(result_.wall_seconds) + " s (start run " +
               number(result_.start_run_seconds) + " s)";
    }
    std::vector<std::string> warnings() const override {
        std::vector<std::string> w;
        for (const auto& c : result_.curves)
            if (c.curve.failed) w.push_back("curve '" + c.origin + "' stopped: " + c.curve.stop_reason);
        return w;
    }
    // The result's: the start run's fields beyond their range are added to the curve's own.
    const std::vector<std::string>& outside_physical_range() const override { return result_.spec.outside_physical_range; }

private:
    aircraft::CurveRunSpec spec_;
    aircraft::CurveRunResult result_;
};

class TwoParameterKind final : public RunKind {
public:
    TwoParameterKind() : RunKind({"two_parameter", "run", "checks/f15/runs", "curves", "curves", "curve run"}) {}
    std::unique_ptr<PreparedRun> prepare(const nlohmann::json& doc, const std::string& source,
                                         const std::filesystem::path&) const override {
        return std::make_unique<CurveRun>(aircraft::parse_curve_run(doc, source));
    }
    std::vector<RunRef> starts_from(const std::string& name) const override {
        return {{"equilibrium", aircraft::read_curve_run_file(thesis_file(*this, name)).start_run}};
    }
    void compute(const std::string& name) const override { thesis_curve(name); }
    void write(const std::string& name, const std::filesystem::path& dir) const override { write_outputs(thesis_curve(name), name, dir, true); }
    nlohmann::json baseline(const std::string& name) const override { return curve_baseline(thesis_curve(name)); }
    void compare(comparison::Comparison& c, const std::string& run, const nlohmann::json& o, const nlohmann::json& n) const override {
        comparison::compare_curves(c, run, o, n);
    }
};

}  // namespace

const RunKind& two_parameter_kind() {
    static const TwoParameterKind k;
    return k;
}

const aircraft::CurveRunResult& thesis_curve(const std::string& name) {
    return cache().get(name, [&]() -> std::shared_ptr<const aircraft::CurveRunResult> {
        const auto spec = aircraft::read_curve_run_file(thesis_file(two_parameter_kind(), name));
        const auto& start = thesis_run(spec.start_run);
        // The edit reaches the curve through its start run alone: taken as written, so is the curve.
        const bool unchanged = editing() && is_as_written("equilibrium", spec.start_run, start);
        auto patch = [&](aircraft::CurveRunResult& r) {
            r.start_run = start.spec;
            const auto thrust = r.variant.thrust;  // run_curve's one change to the start run's variant
            r.variant = start.spec.variant;
            r.variant.thrust = thrust;
        };
        if (auto same = as_written_result<aircraft::CurveRunResult>("two_parameter", name, unchanged, patch)) return same;
        return std::make_shared<const aircraft::CurveRunResult>(aircraft::run_curve(spec, start));
    });
}

}  // namespace f15::golden
