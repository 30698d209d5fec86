// `f15check report --out DIR`: the validation report (f15/reports/report.hpp).
#include <iostream>

#include "commands.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "f15/reports/report.hpp"

namespace f15::cli {

int run_report(const std::string& out_dir, const std::string& repository, std::ostream& err) {
    try {
        if (!repository.empty()) golden::set_repository_root(repository);
        const auto s = reports::write_report(out_dir, err);
        err << "f15check report: " << s.claims << " claims: " << s.reproduced << " reproduced, " << s.within_tolerance
            << " within tolerance, " << s.discrepant << " discrepant, " << s.pending << " pending; " << s.seconds << " s -> "
            << out_dir << "/index.html\n";
    } catch (const std::exception& e) {
        err << "f15check report: " << e.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace f15::cli
