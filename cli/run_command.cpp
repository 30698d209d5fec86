// `f15check run RUNFILE --out DIR`: executes a run file and writes its outputs into DIR: an
// equilibrium run (checks/f15/runs/*.json; formats in f15/aircraft/run_output.hpp), a
// two-parameter run (kind "two_parameter": a fold or Hopf curve; curve_output.hpp) or a
// periodic-orbit run (kind "periodic": the cycles from a Hopf point; cycle_output.hpp).
#include <iostream>

#include "commands.hpp"
#include "f15/aircraft/curve_output.hpp"
#include "f15/aircraft/curve_run.hpp"
#include "f15/aircraft/cycle_output.hpp"
#include "f15/aircraft/equilibrium_run.hpp"
#include "f15/aircraft/run_output.hpp"
#include "f15/aircraft/two_parameter_problem.hpp"

namespace f15::cli {
namespace {

int run_periodic(const std::string& run_file, const std::string& out_dir, std::ostream& err) {
    const auto spec = aircraft::read_cycle_run_file(run_file);
    const auto pname = model::kParamNames[spec.equilibrium.parameter];
    err << "f15check run: " << spec.name << " (cycles from the Hopf point of " << spec.equilibrium.name << " near "
        << pname << " = " << spec.start.near << ", NTST " << spec.settings.ntst << ", NCOL " << spec.settings.ncol << ")\n";
    const auto r = aircraft::run_cycles(spec);
    aircraft::write_cycle_outputs(r, out_dir);
    err << "f15check run: " << r.family.orbits.size() << " orbits from the Hopf point at " << pname << " = "
        << r.hopf.lambda << ", " << r.family.special.size() << " special points in " << r.wall_seconds << " s -> "
        << out_dir << "\n";
    if (r.family.failed) err << "f15check run: warning: the family stopped: " << r.family.stop_reason << "\n";
    return 0;
}

int run_two_parameter(const std::string& run_file, const std::string& out_dir, std::ostream& err) {
    const auto spec = aircraft::read_curve_run_file(run_file);
    err << "f15check run: " << spec.name << " (" << engine::to_string(spec.start_type) << " curve from " << spec.start_run
        << ", second parameter " << aircraft::curve_parameter_name(spec.second_parameter) << " in [" << spec.second_min
        << ", " << spec.second_max << "])\n";
    const auto result = aircraft::run_curve(spec);
    aircraft::write_curve_outputs(result, out_dir);
    int specials = 0;
    for (const auto& c : result.curves) specials += static_cast<int>(c.curve.special.size());
    err << "f15check run: " << result.curves.size() << " curves, " << result.total_points() << " points, " << specials
        << " special points in " << result.wall_seconds << " s (start run " << result.start_run_seconds << " s) -> "
        << out_dir << "\n";
    for (const auto& c : result.curves)
        if (c.curve.failed) err << "f15check run: warning: curve '" << c.origin << "' stopped: " << c.curve.stop_reason << "\n";
    return 0;
}

}  // namespace

int run_run(const std::string& run_file, const std::string& out_dir, std::ostream& err) {
    try {
        const std::string kind = aircraft::run_file_kind(run_file);
        if (kind == "periodic") return run_periodic(run_file, out_dir, err);
        if (kind == "two_parameter") return run_two_parameter(run_file, out_dir, err);
        const auto spec = aircraft::read_run_file(run_file);
        err << "f15check run: " << spec.name << " (" << model::kParamNames[spec.parameter] << " in ["
            << spec.range_min << ", " << spec.range_max << "], variant " << spec.variant.name << ")\n";
        const auto result = aircraft::run_equilibrium(spec);
        aircraft::write_run_outputs(result, out_dir);
        int specials = 0;
        for (const auto& b : result.branches) specials += static_cast<int>(b.branch.special.size());
        err << "f15check run: " << result.branches.size() << " branches, " << result.total_points() << " points, "
            << specials << " special points in " << result.wall_seconds << " s -> " << out_dir << "\n";
        for (const auto& b : result.branches) {
            if (b.branch.failed) err << "f15check run: warning: branch '" << b.origin << "' stopped: " << b.branch.stop_reason << "\n";
            for (const auto& w : b.branch.warnings) err << "f15check run: warning: branch '" << b.origin << "': " << w << "\n";
        }
    } catch (const std::exception& e) {
        err << "f15check run: " << e.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace f15::cli
