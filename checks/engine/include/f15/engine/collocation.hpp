#pragma once
// Orthogonal collocation of periodic orbits, as in AUTO: time is scaled to [0, 1], the mesh
// 0 = t_0 < ... < t_N = 1 has N intervals (NTST), and on interval j the orbit is the polynomial of
// degree m (NCOL) through the m + 1 equally spaced nodes t_j + k h_j / m, k = 0..m. The ODE
// u' = T f(u, lambda) is imposed at the m Gauss-Legendre points of every interval.
#include <vector>

#include "f15/engine/problem.hpp"

namespace f15::engine {

// The per-interval constants: Gauss points and weights on [0, 1], the Lagrange basis of the m + 1
// equally spaced nodes and its derivative at those points, and its m-th derivative (a constant).
class CollocationScheme {
public:
    explicit CollocationScheme(int ncol);

    int ncol() const { return m_; }
    double gauss_point(int i) const { return zeta_[i]; }
    double gauss_weight(int i) const { return weight_[i]; }
    double basis(int i, int k) const { return L_(i, k); }             // L_k(zeta_i)
    double basis_derivative(int i, int k) const { return dL_(i, k); } // L_k'(zeta_i) on [0, 1]
    double basis_mth_derivative(int k) const { return dmL_[k]; }
    // L_k(x) for x in [0, 1] (interpolation between meshes).
    double basis_at(int k, double x) const;

private:
    int m_;
    std::vector<double> zeta_, weight_, dmL_;
    Matrix L_, dL_;
};

// A discretised periodic function: the mesh and the values at the nodes (column j * m + k is the
// node k of interval j; the last column is t = 1, equal to the first for a periodic orbit).
struct Profile {
    std::vector<double> mesh;  // N + 1 points
    Matrix nodes;              // n x (N m + 1)

    int intervals() const { return static_cast<int>(mesh.size()) - 1; }
    double h(int j) const { return mesh[j + 1] - mesh[j]; }
    double node_time(int j, int k, int m) const { return mesh[j] + k * h(j) / m; }
};

// A uniform mesh of N intervals with every node at u (a constant profile).
Profile constant_profile(const Vector& u, int ntst, int ncol);

// Values at the Gauss points (n x N m, column j m + i) and time derivatives there (d/dt on [0, 1]).
Matrix values_at_gauss(const Profile& p, const CollocationScheme& s);
Matrix derivatives_at_gauss(const Profile& p, const CollocationScheme& s);

// The profile's value at time t in [0, 1] (periodic).
Vector value_at(const Profile& p, const CollocationScheme& s, double t);

// The integral over [0, 1] of <a(t), b(t)> by Gauss quadrature (a and b on the same mesh).
double integral_inner(const Profile& a, const Profile& b, const CollocationScheme& s);

// Row weights for that integral as a linear function of a's nodes, for a fixed b given by its
// values at the Gauss points: integral <a, b> = sum over nodes of (weights .* a.nodes).
Matrix integral_weights(const std::vector<double>& mesh, const Matrix& b_at_gauss, const CollocationScheme& s);

// The same function on another mesh (evaluation of the polynomials at the new nodes).
Profile interpolate(const Profile& p, const CollocationScheme& s, const std::vector<double>& new_mesh);

// A mesh of the same size that equidistributes |u^(m+1)|^(1/(m+1)), the collocation error's
// leading term (u^(m+1) estimated from the jumps of the piecewise-constant m-th derivative).
std::vector<double> adapted_mesh(const Profile& p, const CollocationScheme& s);

// An estimate of the collocation error: max over intervals of h_j^(m+1) |u^(m+1)| (inf norm).
double collocation_error_estimate(const Profile& p, const CollocationScheme& s);

// The collocation equations of u' = T f(u, lambda) on p's mesh and their exact Jacobian, in the
// layout CondensedSolver takes: r (at least n (N m + 1) long; its first n N m entries are the
// collocation residuals, Gauss point by Gauss point, the next n the periodicity u(1) - u(0));
// blocks[j] (n m x n (m + 1)) and globals[j] (n m x 2, d/dT and d/dlambda) per interval; fu at
// every Gauss point (for the Floquet multipliers). Storage already of the right sizes is reused.
struct CollocationSystem {
    Vector r;
    std::vector<Matrix> blocks, globals, fu;
    double collocation_residual = 0.0;  // inf norm of the collocation rows
    bool finite = true;
};
void assemble_collocation(const Problem& problem, const Profile& p, double period, double lambda, const CollocationScheme& s,
                          CollocationSystem& sys);

}  // namespace f15::engine
