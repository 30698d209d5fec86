#pragma once
// The validation report: one self-contained folder (index.html, figures/*.svg, runs/*, simulations/*)
// that a reviewer reads instead of rerunning AUTO: the golden scorecard, every bifurcation
// diagram of the thesis's runs, every recovery time history, and the run metadata.
#include <filesystem>
#include <iosfwd>

namespace f15::reports {

struct ReportSummary {
    int claims = 0, reproduced = 0, within_tolerance = 0, discrepant = 0, pending = 0;
    double seconds = 0.0;
};

// Writes the report into `out` (replaced whole at the end: a failure leaves the old one as it
// was). `out` must be new, empty or an f15check output folder (f15/io/output_folder.hpp), else
// io::OutputFolderError before any computing. Progress lines go to `progress`.
ReportSummary write_report(const std::filesystem::path& out, std::ostream& progress);

}  // namespace f15::reports
