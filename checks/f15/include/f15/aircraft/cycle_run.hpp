#pragma once
// A periodic-orbit run: the cycles born at one Hopf point of an equilibrium run, continued in
// that run's parameter. The run file (schema f15check-run/1, kind "periodic"):
// {
//   "schema": "f15check-run/1", "kind": "periodic",
//   "name": "wing_rock_cycles", "description": "...", "claims": ["E1"],
//   "start": {"run": "low_alpha_elevator", "type": "HB", "near": -19.33},
//        the Hopf point of the equilibrium run NAME (checks/f15/runs/NAME.json, beside this
//        file) whose parameter is nearest "near"; the cycles are continued in that run's
//        parameter, with its variant and held parameters; or
//   "start": {"run": "wing_rock_cycles", "type": "BPC", "near": -27.11, "side": 1},
//        the branch point of cycles (BPC: the other family, on the given side, default +1) or
//        the period doubling (PD: the family of twice the period) of the periodic run NAME
//        nearest "near", continued in the same parameter (that run's range by default)
//   "start": {"type": "limit_cycle", "simulation": "../simulations/spin_rudder_antispin.json",
//             "parameter": "rudder", "direction": "decreasing"},
//        the orbit the simulation (PATH relative to this file's folder) settled on after its
//        limit_cycle event (settled_orbit.hpp), continued in the parameter named, from its
//        value at the end of the simulation, in the direction given; the held parameters and
//        the variant are the simulation's
//   "range": [-30, 15],                  optional: parameter bounds (default: the run's; for a
//                                        limit_cycle start the parameter's physical range)
//   "settings": {"ntst": 40, "ncol": 4, "ds", "ds_min", "ds_max", "max_points", "period_max",
//                "adapt_every"}          optional
// }
#include <filesystem>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "f15/aircraft/equilibrium_run.hpp"
#include "f15/aircraft/run_file.hpp"
#include "f15/aircraft/simulation.hpp"
#include "f15/engine/periodic_continuation.hpp"

namespace f15::aircraft {

struct CycleRunSpec {
    std::string source;
    std::string name, description;
    std::vector<std::string> claims;
    SpecialPointRef start;      // start.type_name is HB, PD, BPC or limit_cycle (start.run: the simulation's name)
    // The run the first Hopf point comes from (its variant and parameter); for a limit_cycle start
    // the problem the simulation's orbit lives in (variant, parameter, its final parameters),
    // with no run to compute.
    RunSpec equilibrium;
    std::shared_ptr<const SimulationSpec> simulation;  // a limit_cycle start's simulation
    int direction = +1;                                // a limit_cycle start's: sign of d parameter / ds
    // PD and BPC starts: the periodic run whose special point the family starts from (its own
    // start may be another periodic run's point, down to a Hopf point of `equilibrium`).
    std::shared_ptr<const CycleRunSpec> parent;
    // The name of the equilibrium run the chain of starts begins at ("" when it begins at a
    // simulation's limit cycle).
    std::string equilibrium_run() const { return parent ? parent->equilibrium_run() : simulation ? "" : start.run; }
    double range_min = 0.0, range_max = 0.0;
    engine::CycleSettings settings;
    std::vector<std::string> outside_physical_range;  // fields beyond their physical range (opted in)
};

// chain: the files (canonical paths) of the periodic runs that start from this one, for a PD or
// BPC start's loop check.
CycleRunSpec parse_cycle_run(const nlohmann::json& doc, const std::string& source, const std::filesystem::path& dir,
                             const std::vector<std::filesystem::path>& chain = {});
CycleRunSpec read_cycle_run_file(const std::filesystem::path& path);

struct CycleRunResult {
    CycleRunSpec spec;
    engine::SpecialPoint hopf;  // the Hopf point started from (PD and BPC starts: the parent's)
    // PD and BPC starts: the parent family's special point started from (type EP for a Hopf start).
    engine::CycleSpecialPoint start_point{engine::CyclePointType::EP, {}, 0, 0, 0, {}};
    model::ParamVector params;  // the held parameters (the swept one at the Hopf point)
    std::string variant_name;   // of the model the equilibria were computed with
    engine::CycleFamily family;
    double wall_seconds = 0.0;
};

// Runs the equilibrium run, picks its Hopf point nearest spec.start.near and continues the
// cycles (PD and BPC starts: runs the parent family first and starts from its point of that
// type nearest spec.start.near; limit_cycle starts: integrates the simulation and starts from
// its settled orbit). Throws RunFileError when there is no such point near that value,
// std::runtime_error when the simulation settles on no limit cycle, and
// engine::ConvergenceError when the first orbit does not converge.
CycleRunResult run_cycles(const CycleRunSpec& spec);
// The same from an equilibrium run already computed (the report and the golden checks share it;
// unused when the chain begins at a simulation), and for a PD or BPC start from the parent
// family already computed (nullptr: computed here).
CycleRunResult run_cycles(const CycleRunSpec& spec, const RunResult& equilibria, const CycleRunResult* parent = nullptr);

}  // namespace f15::aircraft
