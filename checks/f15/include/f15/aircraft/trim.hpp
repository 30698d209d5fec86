#pragma once
// The trim solver: an equilibrium for a flight condition (speed and bank held) with the controls
// held except the free ones, which are solved for (by default the elevator).
#include "f15/aircraft/run_file.hpp"
#include "f15/model/fast_model.hpp"

namespace f15::aircraft {

struct Trim {
    model::StateVector state;
    model::ParamVector params;
};

// Gauss-Newton on F(U, PAR) = 0 in alpha, beta, p, q, r, theta and the free controls, with V and
// phi fixed. Throws engine::ConvergenceError when no trim is found (say which residual remains).
Trim solve_trim(const model::FastModel& model, const TrimSpec& spec, const model::ParamVector& params);

}  // namespace f15::aircraft
