#pragma once
// The linear solver of the collocation system, by condensation of parameters (as AUTO does): on
// every mesh interval the interior nodes are eliminated, leaving n equations that couple the
// interval's two end nodes and the two global unknowns (period, parameter). The end nodes
// u_1 .. u_(N-1) of that block bidiagonal system are then eliminated one after the other, each by
// a Householder QR factorisation of the 2n x n column it occupies in the running equation and the
// next interval's. What is left is a dense (2n + 2) system in u_0, u_N and the globals (LU with
// partial pivoting). The two border rows (phase and arclength conditions, dense in every node)
// follow every elimination. The cost is linear in N: a sparse LU of the whole system was ten
// times slower.
//
// Which elimination where, and why:
// - the interior nodes of an interval: Gaussian elimination with partial pivoting of the
//   n m x n (m - 1) column (row interchanges over all n m rows of the interval). The block is the
//   collocation differentiation matrix plus h T (basis x fu): its growth is bounded by the
//   interval, not by the orbit's instability, and it is half the operations of Householder QR.
// - the chain over the end nodes: Householder QR, as before. That elimination runs across the
//   whole period, and Gaussian elimination with partial pivoting on exactly this kind of
//   structure (multiple shooting / collocation of a boundary-value problem with growing modes)
//   can grow like the monodromy's largest multiplier (S. J. Wright, SIAM J. Sci. Comput. 14,
//   1993): the orbits here have multipliers up to 1e6. Orthogonal transformations do not grow.
// Every workspace is allocated once, in the constructor: solve_into allocates nothing, and
// factorize only in Eigen's condition estimate of the final (2n + 2) LU (PartialPivLU::rcond,
// 11 small blocks a call; kept as the singularity test it was).
//
// The system, in the unknown order nodes (column-major, n per node: node j m + k is node k of
// interval j), then the two globals:
//   rows of interval j:  block_j * (nodes j m .. j m + m) + globals_j * g = r_j    (n m rows)
//   periodicity:         u_(N m) - u_0 = r_p                                         (n rows)
//   border:              border * x = r_b                                            (2 rows)
#include <Eigen/LU>
#include <vector>

#include "f15/engine/problem.hpp"

namespace f15::engine {

class CondensedSolver {
public:
    CondensedSolver(int n, int ntst, int ncol);

    int size() const { return n_ * (N_ * m_ + 1) + 2; }
    int dimension() const { return n_; }
    int intervals() const { return N_; }
    int ncol() const { return m_; }
    // blocks[j]: n m x n (m + 1); globals[j]: n m x 2; border: 2 x size(). False if singular.
    bool factorize(const std::vector<Matrix>& blocks, const std::vector<Matrix>& globals, const Matrix& border);
    Vector solve(const Vector& rhs) const;
    // The same into x (resized to size() if needed; no allocation when it has that size).
    void solve_into(const Vector& rhs, Vector& x) const;
    // The sign of the whole system's determinant up to a factor fixed by the sizes (the column
    // order of the eliminations): it changes exactly where the determinant does, the BPC test.
    int determinant_sign() const { return sign_; }
    // log |det| of the whole system (the pivots' and R's diagonals and the final LU's): with
    // determinant_sign, the signed determinant without overflow.
    double log_abs_determinant() const { return log_abs_det_; }

private:
    int n_, N_, m_, ni_, nm_, w_;
    // Interior elimination of interval j: [C | rest] (n m x (ni + w)) reduced in place: the unit
    // lower L below the diagonal of the first ni columns, U above it; rows 0..ni-1 of the rest
    // are "top" (what the interior unknowns are solved from), rows ni.. the condensed equations
    // on (u_j, u_j+1, g). piv: the row interchanges. K = border's interior columns U^-1 (2 x ni).
    std::vector<Matrix> interior_;
    std::vector<std::vector<int>> interior_piv_;
    std::vector<Matrix> interior_K_;
    // Chain elimination of end node u_j, j = 1..N-1: [column | rest] (2n x (n + w)) by Householder
    // reflections stored below the diagonal (tau: their coefficients), R above; rows 0..n-1 of
    // the rest on (u_0, u_j+1, g) are its "top". K = border's u_j columns R^-1 (2 x n).
    std::vector<Matrix> chain_;
    std::vector<Vector> chain_tau_;
    std::vector<Matrix> chain_K_;
    Eigen::PartialPivLU<Matrix> final_;  // in (u_0, u_N, g)
    // Workspaces.
    Matrix Eb_;          // 2 x n (N + 1): the border rows on the end nodes, updated by the eliminations
    Matrix Eg_;          // 2 x 2: on the globals
    Matrix X_, Y_, Z_;   // the running equation X u_0 + Y u_j + Z g
    Matrix F_;           // the final (2n + 2) system
    mutable Matrix t_;   // n m x N: every interval's transformed right-hand side
    mutable Matrix v_;   // 2 n x N: the chain's transformed right-hand sides
    mutable Vector frhs_, y_, ends_;
    int sign_ = 0;
    double log_abs_det_ = 0.0;
};

}  // namespace f15::engine
