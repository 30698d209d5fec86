// Kind "periodic": a family of periodic orbits started at a Hopf point of an equilibrium run, at
// a PD or BPC of another periodic run, or from a simulation's limit cycle
// (f15/aircraft/cycle_run.hpp; outputs in cycle_output.hpp).
#include "kinds.hpp"

#include <nlohmann/json.hpp>

#include "f15/aircraft/auto_format.hpp"
#include "f15/aircraft/cycle_output.hpp"
#include "f15/aircraft/cycle_run.hpp"
#include "f15/golden/baselines.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "../comparison.hpp"
#include "thesis_cache.hpp"

namespace f15::golden {
namespace {

// The results of the model edit in force on this thread.
ThesisCache<aircraft::CycleRunResult>& cache() { return thesis_cache<aircraft::CycleRunResult>("periodic"); }

// The kind's outputs of one run into dir (a staging folder), with AUTO-07p's files if asked.
void write_outputs(const aircraft::CycleRunResult& r, const std::string& name, const std::filesystem::path& dir, bool auto_files) {
    aircraft::write_cycle_outputs(r, dir);
    if (auto_files) aircraft::write_auto_files(aircraft::auto_files(r), name, dir);
}

class PeriodicRun final : public PreparedRun {
public:
    explicit PeriodicRun(aircraft::CycleRunSpec spec) : spec_(std::move(spec)) {}
    std::string describe() const override {
        const std::string from = spec_.parent       ? "the " + spec_.start.type_name + " point of " + spec_.start.run
                                 : spec_.simulation ? "the limit cycle of the simulation " + spec_.start.run
                                                    : "the Hopf point of " + spec_.equilibrium.name;
        return spec_.name + " (cycles from " + from + " near " + std::string(model::kParamNames[spec_.equilibrium.parameter]) + " = " +
               number(spec_.start.near) + ", NTST " + std::to_string(spec_.settings.ntst) + ", NCOL " +
               std::to_string(spec_.settings.ncol) + ")";
    }
    void compute() override { result_ = aircraft::run_cycles(spec_); }
    void write(const std::filesystem::path& dir, bool auto_files) const override { write_outputs(result_, spec_.name, dir, auto_files); }
    std::string summary() const override {
        const bool hopf = !spec_.parent && !spec_.simulation;
        const std::string from = hopf ? "the Hopf point" : spec_.simulation ? "the limit cycle" : "the " + spec_.start.type_name + " point";
        return std::to_string(result_.family.orbits.size()) + " orbits from " + from + " at " +
               std::string(model::kParamNames[spec_.equilibrium.parameter]) + " = " +
               number(hopf ? result_.hopf.lambda : result_.start_point.orbit.lambda) + ", " +
               std::to_string(result_.family.special.size()) + " special points in " + number(result_.wall_seconds) + " s";
    }
    std::vector<std::string> warnings() const override {
        if (!result_.family.failed) return {};
        return {"the family stopped: " + result_.family.stop_reason};
    }
    const std::vector<std::string>& outside_physical_range() const override { return spec_.outside_physical_range; }

private:
    aircraft::CycleRunSpec spec_;
    aircraft::CycleRunResult result_;
};

class PeriodicKind final : public RunKind {
public:
    PeriodicKind() : RunKind({"periodic", "run", "checks/f15/runs", "cycles", "cycles", "cycle run"}) {}
    std::unique_ptr<PreparedRun> prepare(const nlohmann::json& doc, const std::string& source,
                                         const std::filesystem::path& dir) const override {
        return std::make_unique<PeriodicRun>(aircraft::parse_cycle_run(doc, source, dir));
    }
    std::vector<RunRef> starts_from(const std::string& name) const override {
        const auto spec = aircraft::read_cycle_run_file(thesis_file(*this, name));
        std::vector<RunRef> refs;
        if (!spec.equilibrium_run().empty()) refs.push_back({"equilibrium", spec.equilibrium_run()});
        if (spec.parent) refs.push_back({"periodic", spec.start.run});
        return refs;
    }
    void compute(const std::string& name) const override { thesis_cycles(name); }
    void write(const std::string& name, const std::filesystem::path& dir) const override { write_outputs(thesis_cycles(name), name, dir, true); }
    nlohmann::json baseline(const std::string& name) const override { return cycle_baseline(thesis_cycles(name)); }
    void compare(comparison::Comparison& c, const std::string& run, const nlohmann::json& o, const nlohmann::json& n) const override {
        comparison::compare_cycles(c, run, o, n);
    }
};

}  // namespace

const RunKind& periodic_kind() {
    static const PeriodicKind k;
    return k;
}

namespace {
// The model edit applied where a chain of starts begins at a simulation (a chain that begins at
// an equilibrium run takes the edit with that run's cached result).
aircraft::CycleRunSpec edited(aircraft::CycleRunSpec spec) {
    if (!model_edit() || !spec.equilibrium_run().empty()) return spec;
    model_edit()(spec.equilibrium.variant);
    if (spec.simulation) {
        auto simulation = *spec.simulation;
        model_edit()(simulation.variant);
        spec.simulation = std::make_shared<const aircraft::SimulationSpec>(std::move(simulation));
    }
    if (spec.parent) spec.parent = std::make_shared<const aircraft::CycleRunSpec>(edited(*spec.parent));
    return spec;
}
}  // namespace

const aircraft::CycleRunResult& thesis_cycles(const std::string& name) {
    return cache().get(name, [&]() -> std::shared_ptr<const aircraft::CycleRunResult> {
        const auto spec = edited(aircraft::read_cycle_run_file(thesis_file(periodic_kind(), name)));
        const std::string run = spec.equilibrium_run();
        // A family started at another's PD or BPC reuses that family, computed once.
        const aircraft::CycleRunResult* parent = spec.parent ? &thesis_cycles(spec.start.run) : nullptr;
        // A family from a thesis run (the edit reaching it through that run and its parent family
        // alone) is taken as written where both are (no region: the sensitivity computes no cycles).
        if (!run.empty() && editing()) {
            const auto& start = thesis_run(run);
            const bool unchanged = is_as_written("equilibrium", run, start) && (!parent || is_as_written("periodic", spec.start.run, *parent));
            if (auto same = as_written_result<aircraft::CycleRunResult>("periodic", name, unchanged)) return same;
        }
        return std::make_shared<const aircraft::CycleRunResult>(
            aircraft::run_cycles(spec, run.empty() ? aircraft::RunResult{} : thesis_run(run), parent));
    });
}

}  // namespace f15::golden
