#pragma once
// The public output of `f15check run` on an equilibrium run file (users' scripts read these):
//   branch.json          {"schema": "f15check-branch/1", "run", "parameter", "variant",
//                         "branches": [{"id", "origin", "stop_reason", "failed",
//                           "points": [{"parameter", "state": [8], "params": [8],
//                                       "eigenvalues": [[re, im] x 8], "unstable", "stable"}]}]}
//   special_points.json  [{"type": LP|BP|HB|NS-fit|EP, "branch", "parameter": {"name", "value"},
//                          "state": [8], "params": [8], "eigenvalues": [[re, im] x 8],
//                          "unstable_before", "unstable_after", "note",
//                          HB: "frequency", "lyapunov1" (null where not defined: see the note);
//                          BP: "switch_direction" [9]}]
//   branch.csv           branch,point,<parameter>,alpha,beta,p,q,r,theta,phi,V_over_1000,unstable,stable
#include <filesystem>
#include <nlohmann/json.hpp>

#include "f15/aircraft/equilibrium_run.hpp"

namespace f15::aircraft {

nlohmann::json branch_json(const RunResult& r);
nlohmann::json special_points_json(const RunResult& r);
std::string branch_csv(const RunResult& r);

// Writes the three files into dir (created if needed), a staging folder (io::OutputFolder):
// its commit makes them appear all or none, and syncs them.
void write_run_outputs(const RunResult& r, const std::filesystem::path& dir);

}  // namespace f15::aircraft
