#pragma once
// What the kinds' files share (private to checks/golden/src).
#include <filesystem>
#include <sstream>
#include <string>

#include "f15/golden/run_kinds.hpp"

namespace f15::golden {

// The registered kinds (one file each in this folder).
const RunKind& equilibrium_kind();
const RunKind& periodic_kind();
const RunKind& two_parameter_kind();
const RunKind& simulation_kind();

// The thesis's file of a run: REPOSITORY/FOLDER/NAME.json.
std::filesystem::path thesis_file(const RunKind& kind, const std::string& name);

// A number as the progress lines print it (an ostream's default format).
inline std::string number(double x) {
    std::ostringstream o;
    o << x;
    return o.str();
}

}  // namespace f15::golden
