#pragma once
// The periodic orbit a simulation settled on, as a start for a family of cycles: its last full
// alpha cycle (maximum to maximum) after the "limit_cycle" event, resampled at equally spaced
// times over one period, with the parameters held at the end of the run.
#include <stdexcept>
#include <vector>

#include "f15/aircraft/simulation.hpp"
#include "f15/engine/problem.hpp"

namespace f15::aircraft {

struct SettledOrbit {
    std::vector<engine::Vector> samples;  // the state at t0 + k T / K, k = 0 .. K-1
    double t0 = 0.0, period = 0.0;
    model::ParamVector params;            // after every control step of the run
};

// The parameters after every control step of the run.
model::ParamVector params_at_end(const SimulationSpec& spec);

// std::runtime_error naming the simulation when it has no limit_cycle event, or fewer than two
// alpha maxima after it on its output grid, or fewer than 8 grid points a period.
SettledOrbit settled_orbit(const SimulationResult& r, int samples);

}  // namespace f15::aircraft
