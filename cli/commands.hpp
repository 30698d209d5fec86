#pragma once
#include <iosfwd>
#include <string>

namespace f15::cli {

// `f15check eval`: exit 0 and JSON on `out`, or exit 2 and one error line on `err` (nothing on out).
int run_eval(std::istream& in, std::ostream& out, std::ostream& err);
std::string eval_help_footer();

// `f15check run RUNFILE --out DIR`: exit 0 with the outputs written, or 2 with one error line
// (a malformed run file, a folder that is not the tool's, a start that does not converge);
// nothing half-written is left (f15/io/output_folder.hpp). RUNFILE "-" is standard input.
// `quiet`: no progress or summary lines (warnings and errors still). `auto_files`: also AUTO-07p's
// b.NAME, s.NAME and d.NAME (f15/aircraft/auto_format.hpp).
int run_run(const std::string& run_file, const std::string& out_dir, bool quiet, bool auto_files, std::ostream& err);

// `f15check simulate RUNFILE --out DIR`: exit 0 with history.csv and events.json written, or 2.
int run_simulate(const std::string& run_file, const std::string& out_dir, bool quiet, std::ostream& err);

// `f15check report --out DIR`: the validation report; exit 0, or 2 with the reason.
int run_report(const std::string& out_dir, const std::string& repository, bool quiet, std::ostream& err);

// `f15check bless`: rewrite golden/baselines.json from a fresh run, printing what moved (one line
// per special point or event; verbose: every quantity too).
int run_bless(const std::string& repository, bool verbose, std::ostream& out, std::ostream& err);
// `f15check drift`: exit 0 when nothing moved, 1 when something did (listed: one line per special
// point or event; verbose: every quantity too), 2 on error.
int run_drift(const std::string& repository, const std::string& variant, const std::string& candidate, bool sensitivity,
              bool verbose, std::ostream& out, std::ostream& err);
// std::invalid_argument naming the option when drift's --variant or --candidate is unknown or
// malformed, or both are given (checked before any computing).
void check_drift_options(const std::string& variant, const std::string& candidate);

// Every command lets std::bad_alloc through to main, which exits 3 with one line.

}  // namespace f15::cli
