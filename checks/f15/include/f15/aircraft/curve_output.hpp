#pragma once
// The public output of `f15check run` on a two-parameter run file:
//   curve.json           {"schema": "f15check-curve/1", "run", "kind": "LP"|"HB",
//                         "parameters": [first, second], "variant",
//                         "start": {"run", "type", "parameter": {"name", "value"}},
//                         "curves": [{"id", "origin", "stop_reason", "failed",
//                           "points": [{"parameters": [a, b], "state": [8], "params": [8],
//                                       "eigenvalues": [[re, im] x 8], "unstable",
//                                       HB: "frequency", "kappa", "lyapunov1"; LP: "cusp_test"}]}]}
//   special_points.json  [{"type": CP|BT|ZH|GH|HH|EP, "curve", "parameters": {first: a, second: b},
//                          "state": [8], "params": [8], "eigenvalues", "note",
//                          HB curves: "frequency", "lyapunov1"}]
//   curve.csv            curve,point,<first>,<second>,alpha,beta,p,q,r,theta,phi,V_over_1000,unstable,frequency,lyapunov1
#include <filesystem>
#include <nlohmann/json.hpp>

#include "f15/aircraft/curve_run.hpp"

namespace f15::aircraft {

nlohmann::json curve_json(const CurveRunResult& r);
nlohmann::json curve_special_points_json(const CurveRunResult& r);
std::string curve_csv(const CurveRunResult& r);

// Writes the three files into dir (created if needed), a staging folder (io::OutputFolder):
// its commit makes them appear all or none, and syncs them.
void write_curve_outputs(const CurveRunResult& r, const std::filesystem::path& dir);

}  // namespace f15::aircraft
