// `f15check report --out DIR`: the validation report (f15/reports/report.hpp).
#include <iostream>
#include <new>

#include "commands.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "f15/io/output_folder.hpp"
#include "f15/reports/report.hpp"
#include "progress.hpp"

namespace f15::cli {

int run_report(const std::string& out_dir, const std::string& repository, bool quiet, std::ostream& err) {
    try {
        std::ostream& say = progress_stream(quiet, err);
        if (!repository.empty()) golden::set_repository_root(repository);
        const auto s = reports::write_report(out_dir, say);
        say << "f15check report: " << s.claims << " claims: " << s.reproduced << " reproduced, " << s.within_tolerance
            << " within tolerance, " << s.discrepant << " discrepant, " << s.pending << " pending; " << s.seconds << " s -> "
            << (io::normalized_folder(out_dir) / "index.html").string() << "\n";
    } catch (const std::bad_alloc&) {
        throw;  // exit 3 (main.cpp)
    } catch (const std::exception& e) {
        err << "f15check report: " << e.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace f15::cli
