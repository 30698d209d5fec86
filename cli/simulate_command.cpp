// `f15check simulate RUNFILE --out DIR`: a time history (run files of kind "simulation") into
// DIR/history.csv and DIR/events.json (formats in f15/aircraft/simulation.hpp). The file is read
// once ("-" and pipes work) and DIR is checked before any computing.
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "f15/aircraft/run_file.hpp"
#include "f15/aircraft/simulation.hpp"
#include "f15/io/output_folder.hpp"
#include "outside_range.hpp"
#include "progress.hpp"

namespace f15::cli {

int run_simulate(const std::string& run_file, const std::string& out_dir, bool quiet, std::ostream& err) {
    try {
        std::ostream& say = progress_stream(quiet, err);
        const auto spec = aircraft::parse_simulation(aircraft::read_run_document(run_file), aircraft::run_file_source(run_file));
        io::OutputFolder folder(out_dir, "simulation");
        say << "f15check simulate: " << spec.name << " (" << spec.duration << " s, variant " << spec.variant.name << ")\n";
        const Heartbeat beat("f15check simulate", !quiet);
        const auto result = aircraft::simulate(spec);
        aircraft::write_simulation_outputs(result, folder.staging());
        flag_outside_physical_range(folder, spec.outside_physical_range, "f15check simulate", err);
        folder.commit();
        say << "f15check simulate: " << result.steps << " steps, " << result.events.size() << " events -> " << folder.target().string()
            << "\n";
        for (const auto& e : result.events) {
            if (e.type != "control" && e.type != "end") say << "  " << e.type << " at t = " << e.t << " s " << e.note << "\n";
        }
        if (!result.completed) err << "f15check simulate: warning: the run left the model's domain and stopped\n";
    } catch (const std::bad_alloc&) {
        throw;  // exit 3 (main.cpp)
    } catch (const std::exception& e) {
        err << "f15check simulate: " << e.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace f15::cli
