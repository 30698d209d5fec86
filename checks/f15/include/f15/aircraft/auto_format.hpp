#pragma once
// Runs in AUTO-07p's file layout, so that AUTO's own tools (autox, plaut, the Python CLUI's
// `bd`/`sl` loaders, parseB.py/parseS.py) read them. docs/output-formats.md documents the
// layout; checks/tests/cli_auto_files.cpp checks the files against it.
//   b.NAME  one section per branch (equilibrium branch, cycle family, two-parameter curve):
//           header lines starting "   0" (the constants block AUTO writes: RL0 RL1 A0 A1,
//           EPSL.., DS.., NDIM IPS IRS ILP, NTST NCOL IAD ISP, ISW IPLT NBC NINT, NMX NPR
//           MXBF IID IADS, ITMX ITNW NWTN JAC NUZR, the user and active ICP), the column names,
//           then one row per point: BR PT TY LAB and the columns, (I4,I6,I4,I5,nES19.10E3).
//           PT counts the rows of the branch from 1, negative for a stable point (AUTO's
//           convention); TY is AUTO's type code, LAB a label unique in the file. The first row
//           of a branch is EP (9), the last EP, or MX (-9) where the branch stopped on a failure.
//           Equilibria (IPS 1): PAR(p) L2-NORM U(1..8); cycles (IPS 2): PAR(p) L2-NORM
//           MAX U(1..8) PAR(11) (the period, AUTO's convention); curves (IPS 1, ISW 2):
//           PAR(a) L2-NORM U(1..8) PAR(b), PAR(9) standing for thrust_difference.
//           Codes: BP 1, LP 2, HB 3, UZ -4 (NS-fit, HH: no AUTO code), LPC 5, BPC 6, PD 7,
//           TR 8, EP 9, MX -9, BT -1, CP -2, ZH -3, GH -32.
//   s.NAME  one block per label: the identifying line (6I6,I8,I6,I8,7I5: IBR NTOT ITP LAB NFPR
//           ISW NTPL NAR NROWPR NTST NCOL NPAR NPARI NDIMU IPS IPRIV), NTPL rows of t and
//           U(1..8), then PAR(1..NPAR), seven numbers a line (4X,7ES19.10E3).
//   d.NAME  diagnostics: each branch's origin, why it stopped, and its labels.
#include <filesystem>
#include <string>
#include <vector>

#include "f15/aircraft/curve_run.hpp"
#include "f15/aircraft/cycle_run.hpp"
#include "f15/aircraft/equilibrium_run.hpp"

namespace f15::aircraft {

struct AutoFiles {
    std::string b, s, d;
};

AutoFiles auto_files(const aircraft::RunResult& r);
AutoFiles auto_files(const aircraft::CycleRunResult& r);
AutoFiles auto_files(const aircraft::CurveRunResult& r);
// b.NAME, s.NAME and d.NAME into dir, a staging folder (io::OutputFolder), whose commit syncs them.
void write_auto_files(const AutoFiles& f, const std::string& name, const std::filesystem::path& dir);

// One labelled row of a b.NAME file read back: branch, point, type code, label and first column.
struct AutoLabel {
    int branch, point, type, label;
    double parameter;
};
std::vector<AutoLabel> read_auto_labels(const std::string& b_file_text);

// AUTO's ES19.10E3: 19 characters, 11 significant digits, a three-digit exponent.
std::string auto_number(double x);

}  // namespace f15::aircraft
