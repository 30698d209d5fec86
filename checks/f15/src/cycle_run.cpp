#include "f15/aircraft/cycle_run.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "f15/aircraft/equilibrium_problem.hpp"
#include "f15/aircraft/settled_orbit.hpp"

namespace f15::aircraft {

CycleRunResult run_cycles(const CycleRunSpec& spec) {
    return run_cycles(spec, spec.equilibrium_run().empty() ? RunResult{} : run_equilibrium(spec.equilibrium));
}

namespace {

// The equilibrium problem the family lives in: the equilibrium run's as computed (its variant
// may carry a model edit the file does not), or, for a chain that begins at a simulation's limit
// cycle, the simulation's model at the parameters it ends with.
struct FamilyProblem {
    FamilyProblem(const CycleRunSpec& spec, const RunResult& equilibria)
        : from_simulation(spec.equilibrium_run().empty()),
          run(from_simulation ? spec.equilibrium : equilibria.spec),
          model(run.variant),
          problem(model, from_simulation ? spec.equilibrium.start_params : equilibria.start_params, run.parameter) {}
    bool from_simulation;
    const RunSpec& run;
    model::FastModel model;
    EquilibriumProblem problem;
};

// The family through the orbit the simulation settled on.
CycleRunResult run_from_limit_cycle(const CycleRunSpec& spec) {
    CycleRunResult r;
    r.spec = spec;
    const SettledOrbit orbit = settled_orbit(simulate(*spec.simulation), 4 * spec.settings.ntst * spec.settings.ncol);
    r.params = orbit.params;
    r.variant_name = spec.equilibrium.variant.name;
    const FamilyProblem f(spec, RunResult{});
    engine::CycleSettings settings = spec.settings;
    settings.direction = spec.direction;
    r.family = engine::continue_cycles_from_orbit(f.problem, orbit.samples, orbit.period, orbit.params[spec.equilibrium.parameter], settings);
    if (!r.family.orbits.empty()) r.start_point = {engine::CyclePointType::EP, r.family.orbits.front(), 0, 0, 0, {}};
    return r;
}

// The family started from the parent family's special point of the start's type nearest "near".
CycleRunResult run_from_cycle_point(const CycleRunSpec& spec, const RunResult& equilibria, const CycleRunResult& parent) {
    const engine::CycleSpecialPoint* best = nullptr;
    std::ostringstream found;
    for (const auto& sp : parent.family.special) {
        if (engine::to_string(sp.type) != spec.start.type_name) continue;
        found << (found.tellp() > 0 ? ", " : "") << sp.orbit.lambda;
        if (!best || std::abs(sp.orbit.lambda - spec.start.near) < std::abs(best->orbit.lambda - spec.start.near)) best = &sp;
    }
    if (!best)
        throw RunFileError(spec.source + ": start.type: the run '" + spec.start.run + "' has no " + spec.start.type_name + " point");
    if (std::abs(best->orbit.lambda - spec.start.near) > 0.5)
        throw RunFileError(spec.source + ": start.near: no " + spec.start.type_name + " point of '" + spec.start.run + "' within 0.5 of " +
                           std::to_string(spec.start.near) + " (found: " + found.str() + ")");
    CycleRunResult r;
    r.spec = spec;
    r.hopf = parent.hopf;
    r.params = parent.params;
    r.variant_name = parent.variant_name;
    r.start_point = *best;
    const FamilyProblem f(spec, equilibria);
    r.family = best->type == engine::CyclePointType::PD
                   ? engine::continue_cycles_from_period_doubling(f.problem, best->orbit, spec.settings)
                   : engine::continue_cycles_from_branch_point(f.problem, parent.family, *best, spec.settings, spec.start.side);
    return r;
}

}  // namespace

CycleRunResult run_cycles(const CycleRunSpec& spec, const RunResult& equilibria, const CycleRunResult* parent) {
    const auto t0 = std::chrono::steady_clock::now();
    if (spec.parent) {
        std::optional<CycleRunResult> computed;
        if (!parent) parent = &computed.emplace(run_cycles(*spec.parent, equilibria));
        CycleRunResult r = run_from_cycle_point(spec, equilibria, *parent);
        r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
    }
    if (spec.simulation) {
        CycleRunResult r = run_from_limit_cycle(spec);
        r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
    }
    CycleRunResult r;
    r.spec = spec;
    const engine::SpecialPoint* best = nullptr;
    std::ostringstream found;
    for (const auto& b : equilibria.branches)
        for (const auto& sp : b.branch.special) {
            if (sp.type != engine::PointType::HB) continue;
            found << (found.tellp() > 0 ? ", " : "") << sp.lambda;
            if (!best || std::abs(sp.lambda - spec.start.near) < std::abs(best->lambda - spec.start.near)) best = &sp;
        }
    if (!best) {
        throw RunFileError(spec.source + ": start.type: the run '" + spec.start.run + "' has no HB point");
    }
    // A Hopf point more than a step away from "near" is probably not the one meant.
    if (std::abs(best->lambda - spec.start.near) > 0.5) {
        throw RunFileError(spec.source + ": start.near: no HB point of '" + spec.start.run + "' within 0.5 of " +
                           std::to_string(spec.start.near) + " (found: " + found.str() + ")");
    }
    r.hopf = *best;
    r.params = equilibria.start_params;
    r.params[equilibria.spec.parameter] = best->lambda;
    r.variant_name = equilibria.spec.variant.name;
    // The equilibrium run's own variant: it may carry a model edit the file does not.
    const model::FastModel model(equilibria.spec.variant);
    const EquilibriumProblem problem(model, equilibria.start_params, equilibria.spec.parameter);
    engine::HopfStart start;
    start.u = best->u;
    start.lambda = best->lambda;
    start.omega = best->frequency;
    start.lyapunov1 = best->lyapunov1;
    r.family = engine::continue_cycles_from_hopf(problem, start, spec.settings);
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace f15::aircraft
