#pragma once
// Executes an equilibrium run file: start (trim or corrected guess), continue in both
// directions if asked, follow the branches met at branch points.
#include <string>
#include <vector>

#include "f15/aircraft/run_file.hpp"
#include "f15/engine/continuation.hpp"

namespace f15::aircraft {

struct ComputedBranch {
    engine::Branch branch;
    std::string origin;  // "start, decreasing", "BP 0 of branch 1, +" ...
};

struct RunResult {
    RunSpec spec;
    model::StateVector start_state;
    model::ParamVector start_params;
    std::vector<ComputedBranch> branches;
    double wall_seconds = 0.0;
    int total_points() const;
};

RunResult run_equilibrium(const RunSpec& spec);

}  // namespace f15::aircraft
