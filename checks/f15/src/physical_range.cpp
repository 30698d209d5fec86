#include "f15/aircraft/physical_range.hpp"

#include <sstream>

#include "f15/aircraft/two_parameter_problem.hpp"

namespace f15::aircraft {

std::string physical_range_violation(int index, double value) {
    const auto& r = kPhysicalRanges.at(static_cast<std::size_t>(index));
    if (value >= r.lo && value <= r.hi) return {};
    std::ostringstream os;
    os << value << " is outside the physical range [" << r.lo << ", " << r.hi << "] " << r.unit << " of "
       << curve_parameter_name(index);
    return os.str();
}

}  // namespace f15::aircraft
