#pragma once
// Numbers in the tool's JSON output: 17 significant digits, so every double round-trips.
#include <cstdio>
#include <string>

namespace f15::cli {

inline std::string json_number(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

}  // namespace f15::cli
