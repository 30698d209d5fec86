#pragma once
// The public output of `f15check run` on a periodic-orbit run file (users' scripts read these):
//   orbits.json          {"schema": "f15check-orbits/1", "run", "parameter", "variant", "ntst", "ncol",
//                         "hopf": {"parameter", "state": [8], "frequency", "lyapunov1"},
//                         "stop_reason", "failed",
//                         "orbits": [{"parameter", "period", "min": [8], "max": [8],
//                                     "multipliers": [[re, im] x 8], "stable", "unstable",
//                                     "trivial_multiplier_error", "error_estimate"}]}
//   special_points.json  [{"type": LPC|PD|TR|BPC|EP, "orbit" (index it follows), "parameter": {"name", "value"},
//                          "state": [8] (the orbit at t = 0), "params": [8], "period", "min", "max",
//                          "multipliers", "stable", "unstable_before", "unstable_after", "note",
//                          "profile": {"t": [...] (s), "states": [[8] ...]}}]
//   orbits.csv           orbit,<parameter>,period,stable,unstable,min_alpha,max_alpha,...,min_V_over_1000,max_V_over_1000
#include <filesystem>
#include <nlohmann/json.hpp>

#include "f15/aircraft/cycle_run.hpp"

namespace f15::aircraft {

nlohmann::json orbits_json(const CycleRunResult& r);
nlohmann::json cycle_special_points_json(const CycleRunResult& r);
std::string orbits_csv(const CycleRunResult& r);

// Min and max of each state over one orbit (at the collocation nodes).
std::pair<engine::Vector, engine::Vector> orbit_extent(const engine::Orbit& o);

// Writes the three files into dir (created if needed), a staging folder (io::OutputFolder):
// its commit makes them appear all or none, and syncs them.
void write_cycle_outputs(const CycleRunResult& r, const std::filesystem::path& dir);

}  // namespace f15::aircraft
