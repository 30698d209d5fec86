#pragma once
#include <iosfwd>
#include <string>

namespace f15::cli {

// `f15check eval`: exit 0 and JSON on `out`, or exit 2 and one error line on `err` (nothing on out).
int run_eval(std::istream& in, std::ostream& out, std::ostream& err);
std::string eval_help_footer();

}  // namespace f15::cli
