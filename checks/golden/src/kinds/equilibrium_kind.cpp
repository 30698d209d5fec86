// Kind "equilibrium": a branch of equilibria continued in one parameter, with the branches met
// at its branch points (f15/aircraft/equilibrium_run.hpp; outputs in run_output.hpp).
#include "kinds.hpp"

#include <nlohmann/json.hpp>

#include "f15/aircraft/auto_format.hpp"
#include "f15/aircraft/equilibrium_run.hpp"
#include "f15/aircraft/run_output.hpp"
#include "f15/golden/baselines.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "../comparison.hpp"
#include "thesis_cache.hpp"

namespace f15::golden {
namespace {

// The results of the model edit in force on this thread.
ThesisCache<aircraft::RunResult>& cache() { return thesis_cache<aircraft::RunResult>("equilibrium"); }

// The kind's outputs of one run into dir (a staging folder), with AUTO-07p's files if asked.
void write_outputs(const aircraft::RunResult& r, const std::string& name, const std::filesystem::path& dir, bool auto_files) {
    aircraft::write_run_outputs(r, dir);
    if (auto_files) aircraft::write_auto_files(aircraft::auto_files(r), name, dir);
}

class EquilibriumRun final : public PreparedRun {
public:
    explicit EquilibriumRun(aircraft::RunSpec spec) : spec_(std::move(spec)) {}
    std::string describe() const override {
        return spec_.name + " (" + std::string(model::kParamNames[spec_.parameter]) + " in [" + number(spec_.range_min) + ", " +
               number(spec_.range_max) + "], variant " + spec_.variant.name + ")";
    }
    void compute() override { result_ = aircraft::run_equilibrium(spec_); }
    void write(const std::filesystem::path& dir, bool auto_files) const override { write_outputs(result_, spec_.name, dir, auto_files); }
    std::string summary() const override {
        int specials = 0;
        for (const auto& b : result_.branches) specials += static_cast<int>(b.branch.special.size());
        return std::to_string(result_.branches.size()) + " branches, " + std::to_string(result_.total_points()) + " points, " +
               std::to_string(specials) + " special points in " + number(result_.wall_seconds) + " s";
    }
    std::vector<std::string> warnings() const override {
        std::vector<std::string> w;
        for (const auto& b : result_.branches) {
            if (b.branch.failed) w.push_back("branch '" + b.origin + "' stopped: " + b.branch.stop_reason);
            for (const auto& x : b.branch.warnings) w.push_back("branch '" + b.origin + "': " + x);
        }
        return w;
    }
    const std::vector<std::string>& outside_physical_range() const override { return spec_.outside_physical_range; }

private:
    aircraft::RunSpec spec_;
    aircraft::RunResult result_;
};

class EquilibriumKind final : public RunKind {
public:
    EquilibriumKind() : RunKind({"equilibrium", "run", "checks/f15/runs", "equilibria", "runs", "run"}) {}
    std::unique_ptr<PreparedRun> prepare(const nlohmann::json& doc, const std::string& source,
                                         const std::filesystem::path&) const override {
        return std::make_unique<EquilibriumRun>(aircraft::parse_run(doc, source));
    }
    std::vector<RunRef> starts_from(const std::string&) const override { return {}; }
    void compute(const std::string& name) const override { thesis_run(name); }
    void write(const std::string& name, const std::filesystem::path& dir) const override { write_outputs(thesis_run(name), name, dir, true); }
    nlohmann::json baseline(const std::string& name) const override { return equilibrium_baseline(thesis_run(name)); }
    void compare(comparison::Comparison& c, const std::string& run, const nlohmann::json& o, const nlohmann::json& n) const override {
        comparison::compare_equilibria(c, run, o, n);
    }
};

}  // namespace

const RunKind& equilibrium_kind() {
    static const EquilibriumKind k;
    return k;
}

const aircraft::RunResult& thesis_run(const std::string& name) {
    return cache().get(name, [&]() -> std::shared_ptr<const aircraft::RunResult> {
        auto spec = aircraft::read_run_file(thesis_file(equilibrium_kind(), name));
        const model::ModelVariant written = spec.variant;
        if (model_edit()) model_edit()(spec.variant);
        // The edit reaches the run through its variant alone.
        if (auto same = as_written_result<aircraft::RunResult>("equilibrium", name, model::same_variant(written, spec.variant),
                                                               [&](aircraft::RunResult& r) { r.spec = spec; }))
            return same;
        return std::make_shared<const aircraft::RunResult>(aircraft::run_equilibrium(spec));
    });
}

}  // namespace f15::golden
