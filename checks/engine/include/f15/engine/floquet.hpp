#pragma once
// Floquet multipliers of a periodic orbit: the eigenvalues of its monodromy matrix, from the
// collocation Jacobian by condensation of the interior nodes of every mesh interval (the way AUTO
// does it), and, as a cross-check, from integrating the variational equations.
#include <vector>

#include "f15/engine/collocation.hpp"
#include "f15/engine/stability.hpp"

namespace f15::engine {

// The collocation blocks of the variational equation v' = T fu(u(t)) v on interval j give the
// transfer v(t_{j+1}) = Phi_j v(t_j); the monodromy matrix is Phi_{N-1} ... Phi_0.
// fu_at_gauss[j m + i] is df/du at Gauss point i of interval j.
Matrix monodromy_from_collocation(const std::vector<double>& mesh, const std::vector<Matrix>& fu_at_gauss,
                                  double period, const CollocationScheme& s);

// The solution of the variational equation v' = T fu(u(t)) v at every node of the mesh from v0
// at t = 0, by the same transfers (a Floquet mode where v0 is an eigenvector of the monodromy).
Profile variational_solution(const std::vector<double>& mesh, const std::vector<Matrix>& fu_at_gauss, double period,
                             const CollocationScheme& s, const Vector& v0);

// The same from the orbit's profile (evaluates the Jacobians itself).
Matrix monodromy_from_collocation(const Problem& p, const Profile& orbit, double period, double lambda,
                                  const CollocationScheme& s);

// The monodromy matrix from integrating u' = T f(u), Phi' = T fu(u) Phi over [0, 1] from u0
// (Dormand-Prince with the given relative and absolute tolerance).
Matrix monodromy_by_integration(const Problem& p, const Vector& u0, double period, double lambda,
                                double tolerance = 1e-11);

// What the continuation reads off the multipliers. The trivial multiplier (exactly 1 for the
// exact orbit) is the one nearest 1; its distance from 1 measures the accuracy.
struct CycleStability {
    Eigenvalues multipliers;  // sorted by decreasing modulus
    int trivial = -1;
    double trivial_error = 0.0;
    int unstable = 0;               // nontrivial multipliers with |mu| > 1
    int real_below_minus_one = 0;   // nontrivial real multipliers < -1 (changes at a PD)
    // Complex conjugate pairs of nontrivial multipliers outside the unit circle (TR). Near a fold
    // the trivial multiplier and the one passing +1 meet and leave the real axis as a pair: the
    // trivial one's partner is no pair of its own and is not counted here.
    int complex_pairs_outside = 0;
    bool stable() const { return unstable == 0; }
};

CycleStability cycle_stability(const Matrix& monodromy);

}  // namespace f15::engine
