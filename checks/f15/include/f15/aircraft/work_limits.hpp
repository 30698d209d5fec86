#pragma once
// Bounds on the work a run file may ask for, estimated from its settings and checked by the
// loaders before any computing, refused with the usual "FILE: FIELD: ..." line (exit 2): a run
// whose points or output rows would not fit in memory is refused at once rather than aborting
// after minutes. The bytes per point are the growth of the peak memory (/usr/bin/time, outputs
// written included) between two runs of the same file at two max_points, rounded up: spin_elevator
// at 10,000 and 40,000 points 5.0 KB a point; the upper spin Hopf curve at 2,000 and 8,000
// points 5.6 KB; left_spin_cycles (NTST 40, NCOL 4) at 50 and 200 orbits 66 bytes a node.
#include <string>

namespace f15::aircraft {

inline constexpr double kMaxRunBytes = 2e9;                 // a run's points and its outputs
inline constexpr double kBytesPerEquilibriumPoint = 6000;    // a branch point: state, tangent, eigenvalues, JSON and CSV
inline constexpr double kBytesPerCurvePoint = 7000;          // a two-parameter curve point, likewise
inline constexpr double kBytesPerOrbitNode = 128;            // a collocation node of a stored orbit (8 doubles, twice)
inline constexpr double kMaxSimulationRows = 1e6;            // history.csv rows (about 200 bytes each)

// Empty when `items` of `bytes_each` fit in kMaxRunBytes, else "N WHAT would need about X GB of
// memory; the limit is 2 GB".
std::string memory_violation(double items, double bytes_each, const std::string& what);

}  // namespace f15::aircraft
