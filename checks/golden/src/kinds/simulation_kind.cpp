// Kind "simulation": a time history from a state, with control steps, and its events
// (f15/aircraft/simulation.hpp), executed by `f15check simulate`.
#include "kinds.hpp"

#include <nlohmann/json.hpp>

#include "f15/aircraft/simulation.hpp"
#include "f15/golden/baselines.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "../comparison.hpp"
#include "thesis_cache.hpp"

namespace f15::golden {
namespace {

// The results of the model edit in force on this thread.
ThesisCache<aircraft::SimulationResult>& cache() { return thesis_cache<aircraft::SimulationResult>("simulation"); }

class SimulationRun final : public PreparedRun {
public:
    explicit SimulationRun(aircraft::SimulationSpec spec) : spec_(std::move(spec)) {}
    std::string describe() const override {
        return spec_.name + " (" + number(spec_.duration) + " s, variant " + spec_.variant.name + ")";
    }
    void compute() override { result_ = aircraft::simulate(spec_); }
    void write(const std::filesystem::path& dir, bool) const override { aircraft::write_simulation_outputs(result_, dir); }
    std::string summary() const override {
        return std::to_string(result_.steps) + " steps, " + std::to_string(result_.events.size()) + " events";
    }
    // The events a reader looks for, one a line after the summary.
    std::vector<std::string> details() const override {
        std::vector<std::string> lines;
        for (const auto& e : result_.events)
            if (e.type != "control" && e.type != "end") lines.push_back(e.type + " at t = " + number(e.t) + " s " + e.note);
        return lines;
    }
    std::vector<std::string> warnings() const override {
        if (result_.completed) return {};
        return {"the run left the model's domain and stopped"};
    }
    const std::vector<std::string>& outside_physical_range() const override { return spec_.outside_physical_range; }

private:
    aircraft::SimulationSpec spec_;
    aircraft::SimulationResult result_;
};

class SimulationKind final : public RunKind {
public:
    SimulationKind() : RunKind({"simulation", "simulate", "checks/f15/simulations", "simulations", "simulations", "simulation"}) {}
    std::unique_ptr<PreparedRun> prepare(const nlohmann::json& doc, const std::string& source,
                                         const std::filesystem::path&) const override {
        return std::make_unique<SimulationRun>(aircraft::parse_simulation(doc, source));
    }
    std::vector<RunRef> starts_from(const std::string&) const override { return {}; }
    void compute(const std::string& name) const override { thesis_simulation(name); }
    void write(const std::string& name, const std::filesystem::path& dir) const override {
        aircraft::write_simulation_outputs(thesis_simulation(name), dir);
    }
    nlohmann::json baseline(const std::string& name) const override { return simulation_baseline(thesis_simulation(name)); }
    void compare(comparison::Comparison& c, const std::string& run, const nlohmann::json& o, const nlohmann::json& n) const override {
        comparison::compare_simulation(c, run, o, n);
    }
};

}  // namespace

const RunKind& simulation_kind() {
    static const SimulationKind k;
    return k;
}

const aircraft::SimulationResult& thesis_simulation(const std::string& name) {
    return cache().get(name, [&]() -> std::shared_ptr<const aircraft::SimulationResult> {
        auto spec = aircraft::read_simulation_file(thesis_file(simulation_kind(), name));
        const model::ModelVariant written = spec.variant;
        if (model_edit()) model_edit()(spec.variant);
        // The edit reaches the simulation through its variant alone.
        if (auto same = as_written_result<aircraft::SimulationResult>("simulation", name, model::same_variant(written, spec.variant),
                                                                      [&](aircraft::SimulationResult& r) { r.spec = spec; }))
            return same;
        return std::make_shared<const aircraft::SimulationResult>(aircraft::simulate(spec));
    });
}

}  // namespace f15::golden
