// `f15check run RUNFILE --out DIR`: executes a run file (checks/f15/runs/*.json) and writes its
// outputs into DIR (see f15/aircraft/run_output.hpp for the formats).
#include <iostream>

#include "commands.hpp"
#include "f15/aircraft/equilibrium_run.hpp"
#include "f15/aircraft/run_output.hpp"

namespace f15::cli {

int run_run(const std::string& run_file, const std::string& out_dir, std::ostream& err) {
    try {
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
        }
    } catch (const std::exception& e) {
        err << "f15check run: " << e.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace f15::cli
