#pragma once
// A run that goes beyond the physical ranges (allowed by its file's opt-out) says so: in the
// output folder's marker and in one warning line on stderr.
#include <ostream>
#include <string>
#include <vector>

#include "f15/io/output_folder.hpp"

namespace f15::cli {

inline void flag_outside_physical_range(io::OutputFolder& folder, const std::vector<std::string>& fields, const char* prefix,
                                        std::ostream& err) {
    if (fields.empty()) return;
    folder.mark("outside_physical_range", fields);
    err << prefix << ": warning: outside the physical range (allowed by the run file): " << fields.front()
        << (fields.size() > 1 ? " and " + std::to_string(fields.size() - 1) + " more" : "") << "\n";
}

}  // namespace f15::cli
