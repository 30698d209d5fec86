// `f15check run RUNFILE --out DIR` and `f15check simulate RUNFILE --out DIR`: execute a run file
// of any kind (f15/golden/run_kinds.hpp) and write its outputs into DIR: an equilibrium run
// (formats in f15/aircraft/run_output.hpp), a two-parameter run (curve_output.hpp), a
// periodic-orbit run (cycle_output.hpp), or, with simulate, a time history (simulation.hpp).
// The file is read once ("-" and pipes work), and the file and DIR are checked before any
// computing. With --format auto, AUTO-07p's b.NAME, s.NAME and d.NAME are written beside them.
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "f15/aircraft/run_file.hpp"
#include "f15/golden/run_kinds.hpp"
#include "f15/io/output_folder.hpp"
#include "outside_range.hpp"
#include "progress.hpp"

namespace f15::cli {
namespace {

// The subcommand `command` executes the file, or names the subcommand that does.
int execute(const std::string& command, const std::string& run_file, const std::string& out_dir, bool quiet, bool auto_files,
            std::ostream& err) {
    const std::string me = "f15check " + command;
    try {
        const auto doc = aircraft::read_run_document(run_file);
        const std::string source = aircraft::run_file_source(run_file);
        const golden::RunKind& kind = golden::run_kind_of(doc, source);
        if (kind.subcommand() != command)
            throw aircraft::RunFileError(source + ": kind: \"" + kind.name() + "\" files are " +
                                         (kind.subcommand() == "simulate" ? "integrated" : "computed") + " by `f15check " +
                                         kind.subcommand() + " " + run_file + " --out DIR`, not `" + command + "`");
        // Every check of the file and of the folder comes before the computing.
        const auto dir = run_file == "-" ? std::filesystem::path(".") : std::filesystem::path(run_file).parent_path();
        const auto run = kind.prepare(doc, source, dir);
        io::OutputFolder folder(out_dir, kind.name());
        std::ostream& say = progress_stream(quiet, err);
        say << me << ": " << run->describe() << "\n";
        {
            const Heartbeat beat(me.c_str(), !quiet);
            run->compute();
        }
        run->write(folder.staging(), auto_files);
        flag_outside_physical_range(folder, run->outside_physical_range(), me.c_str(), err);
        folder.commit();
        say << me << ": " << run->summary() << " -> " << folder.target().string() << "\n";
        for (const auto& line : run->details()) say << "  " << line << "\n";
        for (const auto& w : run->warnings()) err << me << ": warning: " << w << "\n";
    } catch (const std::bad_alloc&) {
        throw;  // exit 3 (main.cpp)
    } catch (const std::exception& e) {
        err << me << ": " << e.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace

int run_run(const std::string& run_file, const std::string& out_dir, bool quiet, bool auto_files, std::ostream& err) {
    return execute("run", run_file, out_dir, quiet, auto_files, err);
}

int run_simulate(const std::string& run_file, const std::string& out_dir, bool quiet, std::ostream& err) {
    return execute("simulate", run_file, out_dir, quiet, false, err);
}

}  // namespace f15::cli
