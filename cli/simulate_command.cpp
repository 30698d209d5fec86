// `f15check simulate RUNFILE --out DIR`: a time history (run files of kind "simulation") into
// DIR/history.csv and DIR/events.json (formats in f15/aircraft/simulation.hpp).
#include <iostream>

#include "commands.hpp"
#include "f15/aircraft/simulation.hpp"

namespace f15::cli {

int run_simulate(const std::string& run_file, const std::string& out_dir, std::ostream& err) {
    try {
        const auto spec = aircraft::read_simulation_file(run_file);
        err << "f15check simulate: " << spec.name << " (" << spec.duration << " s, variant " << spec.variant.name << ")\n";
        const auto result = aircraft::simulate(spec);
        aircraft::write_simulation_outputs(result, out_dir);
        err << "f15check simulate: " << result.steps << " steps, " << result.events.size() << " events -> " << out_dir << "\n";
        for (const auto& e : result.events) {
            if (e.type != "control" && e.type != "end") err << "  " << e.type << " at t = " << e.t << " s " << e.note << "\n";
        }
        if (!result.completed) err << "f15check simulate: warning: the run left the model's domain and stopped\n";
    } catch (const std::exception& e) {
        err << "f15check simulate: " << e.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace f15::cli
