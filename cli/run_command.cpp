// `f15check run RUNFILE --out DIR`: executes a run file and writes its outputs into DIR: an
// equilibrium run (checks/f15/runs/*.json; formats in f15/aircraft/run_output.hpp), a
// two-parameter run (kind "two_parameter": a fold or Hopf curve; curve_output.hpp) or a
// periodic-orbit run (kind "periodic": the cycles from a Hopf point; cycle_output.hpp).
// The file is read once ("-" and pipes work) and DIR is checked before any computing. With
// --format auto, AUTO-07p's b.NAME, s.NAME and d.NAME are written beside them.
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "f15/aircraft/curve_output.hpp"
#include "f15/aircraft/curve_run.hpp"
#include "f15/aircraft/cycle_output.hpp"
#include "f15/aircraft/equilibrium_run.hpp"
#include "f15/aircraft/run_output.hpp"
#include "f15/aircraft/two_parameter_problem.hpp"
#include "f15/io/output_folder.hpp"
#include "f15/aircraft/auto_format.hpp"
#include "outside_range.hpp"
#include "progress.hpp"

namespace f15::cli {
namespace {

int run_periodic(const aircraft::CycleRunSpec& spec, io::OutputFolder& folder, bool quiet, bool auto_files, std::ostream& err) {
    std::ostream& say = progress_stream(quiet, err);
    const auto pname = model::kParamNames[spec.equilibrium.parameter];
    const std::string from = spec.parent ? "the " + spec.start.type_name + " point of " + spec.start.run
                                         : "the Hopf point of " + spec.equilibrium.name;
    say << "f15check run: " << spec.name << " (cycles from " << from << " near " << pname << " = " << spec.start.near
        << ", NTST " << spec.settings.ntst << ", NCOL " << spec.settings.ncol << ")\n";
    const Heartbeat beat("f15check run", !quiet);
    const auto r = aircraft::run_cycles(spec);
    aircraft::write_cycle_outputs(r, folder.staging());
    if (auto_files) aircraft::write_auto_files(aircraft::auto_files(r), spec.name, folder.staging());
    flag_outside_physical_range(folder, spec.outside_physical_range, "f15check run", err);
    folder.commit();
    say << "f15check run: " << r.family.orbits.size() << " orbits from " << (spec.parent ? "the " + spec.start.type_name : "the Hopf")
        << " point at " << pname << " = " << (spec.parent ? r.start_point.orbit.lambda : r.hopf.lambda) << ", " << r.family.special.size() << " special points in " << r.wall_seconds << " s -> "
        << folder.target().string() << "\n";
    if (r.family.failed) err << "f15check run: warning: the family stopped: " << r.family.stop_reason << "\n";
    return 0;
}

int run_two_parameter(const aircraft::CurveRunSpec& spec, io::OutputFolder& folder, bool quiet, bool auto_files, std::ostream& err) {
    std::ostream& say = progress_stream(quiet, err);
    say << "f15check run: " << spec.name << " (" << engine::to_string(spec.start_type) << " curve from " << spec.start_run
        << ", second parameter " << aircraft::curve_parameter_name(spec.second_parameter) << " in [" << spec.second_min
        << ", " << spec.second_max << "])\n";
    const Heartbeat beat("f15check run", !quiet);
    const auto result = aircraft::run_curve(spec);
    aircraft::write_curve_outputs(result, folder.staging());
    if (auto_files) aircraft::write_auto_files(aircraft::auto_files(result), spec.name, folder.staging());
    flag_outside_physical_range(folder, result.spec.outside_physical_range, "f15check run", err);
    folder.commit();
    int specials = 0;
    for (const auto& c : result.curves) specials += static_cast<int>(c.curve.special.size());
    say << "f15check run: " << result.curves.size() << " curves, " << result.total_points() << " points, " << specials
        << " special points in " << result.wall_seconds << " s (start run " << result.start_run_seconds << " s) -> "
        << folder.target().string() << "\n";
    for (const auto& c : result.curves)
        if (c.curve.failed) err << "f15check run: warning: curve '" << c.origin << "' stopped: " << c.curve.stop_reason << "\n";
    return 0;
}

int run_equilibrium(const aircraft::RunSpec& spec, io::OutputFolder& folder, bool quiet, bool auto_files, std::ostream& err) {
    std::ostream& say = progress_stream(quiet, err);
    say << "f15check run: " << spec.name << " (" << model::kParamNames[spec.parameter] << " in [" << spec.range_min << ", "
        << spec.range_max << "], variant " << spec.variant.name << ")\n";
    const Heartbeat beat("f15check run", !quiet);
    const auto result = aircraft::run_equilibrium(spec);
    aircraft::write_run_outputs(result, folder.staging());
    if (auto_files) aircraft::write_auto_files(aircraft::auto_files(result), spec.name, folder.staging());
    flag_outside_physical_range(folder, spec.outside_physical_range, "f15check run", err);
    folder.commit();
    int specials = 0;
    for (const auto& b : result.branches) specials += static_cast<int>(b.branch.special.size());
    say << "f15check run: " << result.branches.size() << " branches, " << result.total_points() << " points, " << specials
        << " special points in " << result.wall_seconds << " s -> " << folder.target().string() << "\n";
    for (const auto& b : result.branches) {
        if (b.branch.failed) err << "f15check run: warning: branch '" << b.origin << "' stopped: " << b.branch.stop_reason << "\n";
        for (const auto& w : b.branch.warnings) err << "f15check run: warning: branch '" << b.origin << "': " << w << "\n";
    }
    return 0;
}

}  // namespace

int run_run(const std::string& run_file, const std::string& out_dir, bool quiet, bool auto_files, std::ostream& err) {
    try {
        const auto doc = aircraft::read_run_document(run_file);
        const std::string source = aircraft::run_file_source(run_file);
        const std::string kind = aircraft::run_document_kind(doc);
        if (kind == "simulation")
            throw aircraft::RunFileError(source + ": kind: \"simulation\" files are integrated by `f15check simulate " + run_file +
                                         " --out DIR`, not `run`");
        // Every check of the file and of the folder comes before the computing.
        if (kind == "periodic") {
            const auto dir = run_file == "-" ? std::filesystem::path(".") : std::filesystem::path(run_file).parent_path();
            const auto spec = aircraft::parse_cycle_run(doc, source, dir);
            io::OutputFolder folder(out_dir, kind);
            return run_periodic(spec, folder, quiet, auto_files, err);
        }
        if (kind == "two_parameter") {
            const auto spec = aircraft::parse_curve_run(doc, source);
            io::OutputFolder folder(out_dir, kind);
            return run_two_parameter(spec, folder, quiet, auto_files, err);
        }
        const auto spec = aircraft::parse_run(doc, source);
        io::OutputFolder folder(out_dir, "equilibrium");
        return run_equilibrium(spec, folder, quiet, auto_files, err);
    } catch (const std::bad_alloc&) {
        throw;  // exit 3 (main.cpp)
    } catch (const std::exception& e) {
        err << "f15check run: " << e.what() << "\n";
        return 2;
    }
}

}  // namespace f15::cli
