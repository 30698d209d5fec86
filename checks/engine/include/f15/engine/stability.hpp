#pragma once
// Eigenvalues of df/du and what the continuation reads off them.
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "f15/engine/problem.hpp"

namespace f15::engine {

using Eigenvalues = std::vector<std::complex<double>>;

struct Stability {
    Eigenvalues eigenvalues;  // sorted by decreasing real part
    int unstable = 0;         // eigenvalues with Re > 0
    int unstable_complex = 0; // of those, members of complex pairs (Im != 0 in the real Schur form)
    int complex_count = 0;    // eigenvalues with Im != 0
};

Stability stability_of(const Matrix& fu);

// The complex pair (Im > 0 member) closest to the imaginary axis; index into eigenvalues or -1.
int critical_complex_pair(const Eigenvalues& ev);

}  // namespace f15::engine
