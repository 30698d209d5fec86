#pragma once
// Time histories of the full 8-state model (Boost.Odeint's Dormand-Prince 5(4) with dense
// output), with control inputs as step schedules and events located on the dense output.
//
// Run file (kind "simulation", schema f15check-run/1):
// {
//   "schema": "f15check-run/1", "name": "...", "description": "...", "claims": ["S2"],
//   "kind": "simulation", "variant": "mcdonnell_1990",
//   "start": {"state": [8], "params": [8], "equilibrium": true},  corrected by Newton if true
//   "perturbation": [8],                                           optional, added to the state
//   "controls": [{"at": 0.0, "set": {"rudder": -30}}],            steps, held until the next
//   "duration": 60, "output_step": 0.1,
//   "tolerance": {"absolute": 1e-9, "relative": 1e-9},             optional
//   "recovery": {"alpha_below_deg": 30, "yaw_rate_below": 0.5, "hold_s": 2}   optional
//   "alpha_extrapolation_deg": 5     optional (default 0, at most 90): the run may go up to alpha
//                                    90 + this, the fits extrapolated beyond their data
// }
// Events (events.json): "control" (a schedule step), "recovery" (the start of the first stretch
// of at least hold_s with alpha below alpha_below_deg and |r| below yaw_rate_below),
// "spin_direction_change" (a spin - alpha above 45 deg, |r| above 0.5 rad/s - the other way from
// the last one), "limit_cycle" (a sustained oscillation: three successive alpha cycles, each
// from a maximum to the next, with peak-to-trough amplitudes of at least 0.5 deg that agree to
// 2 %; a decaying or growing oscillation never fires it), "extrapolation_start" and
// "extrapolation_end" (alpha goes above 90 deg, where the fits have no data, and comes back;
// only with alpha_extrapolation_deg > 0), "domain_exit" (the run stops: alpha leaves
// [-20, 90 + alpha_extrapolation_deg] deg, |theta| reaches 89.999 deg or V leaves [1, 10,000]
// ft/s), "end" (its note gives the steps and time spent above alpha 90 deg, if any).
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "f15/model/types.hpp"
#include "f15/model/variant.hpp"

namespace f15::aircraft {

struct ControlStep {
    double at = 0.0;
    std::vector<std::pair<int, double>> set;  // parameter index, value
};

// Recovered: out of the spin for good. The spin's yaw rate is 1.6-3.5 rad/s at alpha 60-90 deg;
// after recovery the model settles into wing rock or a descending turn with alpha below 30 deg and
// |r| up to about 0.4 rad/s (measured on the thesis's scenarios), hence these defaults.
struct RecoveryDefinition {
    double alpha_below_deg = 30.0;
    double yaw_rate_below = 0.5;
    double hold_s = 2.0;
};

struct SimulationSpec {
    std::string source, name, description;
    std::vector<std::string> claims;
    model::ModelVariant variant;
    model::StateVector start_state = model::StateVector::Zero();
    model::ParamVector start_params = model::ParamVector::Zero();
    bool start_at_equilibrium = false;
    model::StateVector perturbation = model::StateVector::Zero();
    std::vector<ControlStep> controls;
    double duration = 0.0, output_step = 0.1;
    double abs_tolerance = 1e-9, rel_tolerance = 1e-9;
    RecoveryDefinition recovery;
    std::vector<std::string> outside_physical_range;  // fields beyond their physical range (opted in)
    double alpha_extrapolation_deg = 0.0;  // how far above alpha 90 deg the run may go
};

struct SimulationEvent {
    std::string type;
    double t = 0.0;
    model::StateVector state;
    std::string note;
};

struct SimulationResult {
    SimulationSpec spec;
    std::vector<double> t;                 // the uniform output grid
    std::vector<model::StateVector> x;     // the state on it
    std::vector<SimulationEvent> events;
    long steps = 0;                        // accepted integrator steps
    bool completed = true;                 // false when the run left the domain
    long extrapolated_steps = 0;           // accepted steps ending above alpha 90 deg (fits extrapolated)
    double extrapolated_time = 0.0;        // time spent above alpha 90 deg (s)
    double alpha_max = 0.0;                // the largest alpha on the output grid (deg)
};

SimulationSpec parse_simulation(const nlohmann::json& doc, const std::string& source);
SimulationSpec read_simulation_file(const std::filesystem::path& path);
SimulationResult simulate(const SimulationSpec& spec);

// The first event of a type, or nullptr.
const SimulationEvent* first_event(const SimulationResult& r, const std::string& type);

// history.csv (t and the 8 states on the output grid) and events.json into dir, a staging
// folder (io::OutputFolder): its commit makes them appear all or none, and syncs them.
void write_simulation_outputs(const SimulationResult& r, const std::filesystem::path& dir);

}  // namespace f15::aircraft
