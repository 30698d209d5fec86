#pragma once
// The physical range of each parameter (PAR(1..8)), which run files and `eval` are held to
// unless they opt out with "allow_outside_physical_range": true (the outputs then say so).
//
// Where the numbers come from: model/spec/MODEL-SPEC.md (section 2) and coefficients.json
// ("inputs.parameters") give the parameters' meaning and units but no travel stops or thrust
// limits, and the fits hold for any value; so each range is the envelope of the thesis's own
// sweeps and control steps (checks/f15/runs/*.json, checks/f15/simulations/*.json), which the
// test "the thesis's runs lie inside the physical ranges" keeps inside them:
//   elevator     [-30, 15] deg   the elevator sweeps (range [-30, 15]; the -29 deg full-down step)
//   rudder       [-30, 30] deg   spin_rudder's range and the +/-30 deg rudder steps
//   aileron      [-20, 20] deg   the +/-20 deg aileron steps (with and against the spin)
//   thrust_left, thrust_right [-5, 30] klbf  the per-engine sweeps (spin_thrust_*: [-5, 30],
//                the thesis's search for the turning point above 15,000 lbf)
//   pitch_vector, yaw_vector [-20, 20] deg  the vector sweeps and the +/-20 deg vector steps
//   total_thrust [0, 60] klbf    low_alpha_thrust and spin_thrust ([0, 60])
//   thrust_difference (a two-parameter curve's second parameter, left minus right)
//                [-35, 35] klbf  what the per-engine ranges allow
#include <array>
#include <string>

#include "f15/model/types.hpp"

namespace f15::aircraft {

struct PhysicalRange {
    double lo, hi;
    const char* unit;
};

// Indexed like model::kParamNames, then thrust_difference (two_parameter_problem.hpp).
inline constexpr std::array<PhysicalRange, model::kParams + 1> kPhysicalRanges = {{
    {-30, 15, "deg"}, {-30, 30, "deg"}, {-20, 20, "deg"}, {-5, 30, "klbf"}, {-5, 30, "klbf"},
    {-20, 20, "deg"}, {-20, 20, "deg"}, {0, 60, "klbf"}, {-35, 35, "klbf"}}};

// The opt-out field of run files and eval inputs.
inline constexpr const char* kAllowOutsidePhysicalRange = "allow_outside_physical_range";

// Empty when `value` of parameter `index` lies in its physical range, else "X is outside the
// physical range [lo, hi] UNIT of NAME".
std::string physical_range_violation(int index, double value);

}  // namespace f15::aircraft
