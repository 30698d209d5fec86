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
    // The Hopf test function (hopf_test below) of these eigenvalues.
    double hopf_test = 0.0;
    // The rounding level of the eigenvalues' real parts, 1e3 eps |fu|_F (a simple eigenvalue is
    // computed to about eps |fu| times its condition number): a real part within it is on
    // neither side of the axis. At a branch point on a kink (the F-15's symmetric branch points
    // lie on beta = 0) the zero eigenvalue computes as +-1e-15 and its sign says nothing.
    double noise = 0.0;
    // Eigenvalues with Re above the noise: the count a change of stability is judged by.
    int unstable_beyond_noise() const;
};

Stability stability_of(const Matrix& fu);

// The complex pair (Im > 0 member) closest to the imaginary axis; index into eigenvalues or -1.
int critical_complex_pair(const Eigenvalues& ev);

// The Hopf test function, needing no pairing of eigenvalues across a step: it has the sign of the
// bialternate product's determinant det(2A (.) I) = prod_{i<j} (l_i + l_j), and its modulus is the
// smallest |l_i + l_j|. It is continuous in A whatever order the eigenvalues come in, changes sign
// exactly where a complex pair crosses the imaginary axis (the factor l + conj l = 2 Re l) or two
// real eigenvalues sum to zero (a neutral saddle), and near such a point it is the crossing sum.
// (Kuznetsov, Elements of Applied Bifurcation Theory, 3rd ed., sec. 10.2.2.)
double hopf_test(const Eigenvalues& ev);

// The pair (i, j) whose sum l_i + l_j is the smallest in modulus, and whether it is a complex
// pair l, conj l (a Hopf point when the sum is zero) or two real eigenvalues (a neutral saddle).
struct SmallestSum {
    int i = -1, j = -1;
    bool complex_pair = false;
};
SmallestSum smallest_eigenvalue_sum(const Eigenvalues& ev);

}  // namespace f15::engine
