#pragma once
// Equilibrium runs in AUTO-07p's file layout, so that AUTO's own tools (autox, plaut, the
// Python CLUI's `sl`/`bd` loaders) can read them:
//   b.NAME  the bifurcation diagram: one row per point, BR PT TY LAB PAR L2-NORM U(1..8);
//           PT is negative for a stable point (AUTO's convention), TY the point type code
//           (1 BP, 2 LP, 3 HB, 9 EP, 0 regular; NS-fit points, which AUTO has no code for,
//           are written as user points UZ, -4) and LAB the label of a special point.
//   s.NAME  the solutions at the labelled points (state and the 8 parameters).
//   d.NAME  diagnostics: each branch's origin and why it stopped.
#include <filesystem>
#include <string>
#include <vector>

#include "f15/aircraft/equilibrium_run.hpp"

namespace f15::reports {

struct AutoFiles {
    std::string b, s, d;
};

AutoFiles auto_files(const aircraft::RunResult& r);
// Into dir, a staging folder (io::OutputFolder), whose commit syncs them.
void write_auto_files(const aircraft::RunResult& r, const std::filesystem::path& dir);

// One labelled row of a b.NAME file read back: branch, type code, label and parameter.
struct AutoLabel {
    int branch, type, label;
    double parameter;
};
std::vector<AutoLabel> read_auto_labels(const std::string& b_file_text);

}  // namespace f15::reports
