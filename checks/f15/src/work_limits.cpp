#include "f15/aircraft/work_limits.hpp"

#include <sstream>

namespace f15::aircraft {

std::string memory_violation(double items, double bytes_each, const std::string& what) {
    const double bytes = items * bytes_each;
    if (bytes <= kMaxRunBytes) return {};
    std::ostringstream os;
    os.precision(3);
    os << items << " " << what << " would need about " << bytes / 1e9 << " GB of memory; the limit is " << kMaxRunBytes / 1e9
       << " GB";
    return os.str();
}

}  // namespace f15::aircraft
