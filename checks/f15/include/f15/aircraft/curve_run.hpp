#pragma once
// A two-parameter run: a fold (LP) or Hopf (HB) curve continued from a located special point of
// an equilibrium run file of the same folder.
//
// {
//   "schema": "f15check-run/1", "name": "...", "description": "...", "claims": ["T2"],
//   "kind": "two_parameter",
//   "start": {"run": "spin_elevator", "type": "HB", "near": -15.8},
//        the special point of that type of the equilibrium run NAME (checks/f15/runs/NAME.json,
//        beside this file) whose parameter is nearest "near"; the curve's first parameter is
//        that run's parameter, its variant and held parameters are the run's
//   "second_parameter": "total_thrust",    a PAR name or "thrust_difference" (left minus right,
//                                          klbf, total held in PAR(8))
//   "range": [-30, 15],                    the first parameter's bounds
//   "second_range": [0, 30],               the second's (must contain the start value)
//   "direction": "both" | "increasing" | "decreasing",   of the second parameter at the start
//   "settings": {"ds", "ds_min", "ds_max", "max_points"}  optional
// }
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "f15/aircraft/equilibrium_run.hpp"
#include "f15/aircraft/run_file.hpp"
#include "f15/engine/two_parameter.hpp"

namespace f15::aircraft {

struct CurveRunSpec {
    std::string source, name, description;
    std::vector<std::string> claims;
    std::string start_run;                 // the equilibrium run's name
    engine::PointType start_type = engine::PointType::HB;
    double start_near = 0.0;
    int second_parameter = model::kTotalThrustKlbf;  // a PAR index or kThrustDifference
    double range_min = 0, range_max = 0, second_min = 0, second_max = 0;
    Direction direction = Direction::both;
    engine::CurveSettings settings;
    std::vector<std::string> outside_physical_range;  // fields beyond their physical range (opted in)
};

CurveRunSpec parse_curve_run(const nlohmann::json& doc, const std::string& source);
CurveRunSpec read_curve_run_file(const std::filesystem::path& path);

struct ComputedCurve {
    engine::Curve curve;
    std::string origin;  // "start, increasing total_thrust" ...
};

struct CurveRunResult {
    CurveRunSpec spec;
    RunSpec start_run;                 // the equilibrium run it started from (variant as used)
    engine::SpecialPoint start_point;  // the special point it started from
    int first_parameter = 0;           // the start run's parameter
    model::ParamVector held;           // every PAR at the start point
    model::ModelVariant variant;       // as the curve used it (thrust read as total if either parameter asks)
    std::vector<ComputedCurve> curves;
    double wall_seconds = 0.0;         // the curves alone (not the start run)
    double start_run_seconds = 0.0;
    int total_points() const;
};

// start_run_dir: where the start run's file lies (default: the curve file's own folder).
CurveRunResult run_curve(const CurveRunSpec& spec, const std::filesystem::path& start_run_dir = {});
// The same from an already computed start run (the golden checks cache their runs).
CurveRunResult run_curve(const CurveRunSpec& spec, const RunResult& start_run);

}  // namespace f15::aircraft
