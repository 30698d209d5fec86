#include "f15/engine/floquet.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>

namespace f15::engine {

namespace {

// The transfer of interval j: its interior nodes and end node in terms of its start node.
Matrix interval_transfer(const std::vector<double>& mesh, const std::vector<Matrix>& fu_at_gauss, double period,
                         const CollocationScheme& s, int j, Matrix& block) {
    const int m = s.ncol();
    const int n = static_cast<int>(fu_at_gauss.front().rows());
    const double h = mesh[j + 1] - mesh[j];
    for (int i = 0; i < m; ++i) {
        const Matrix& A = fu_at_gauss[j * m + i];
        for (int k = 0; k <= m; ++k) {
            block.block(i * n, k * n, n, n) = (-h * period * s.basis(i, k)) * A;
            block.block(i * n, k * n, n, n).diagonal().array() += s.basis_derivative(i, k);
        }
    }
    return block.rightCols(n * m).partialPivLu().solve(-block.leftCols(n));
}

}  // namespace

Matrix monodromy_from_collocation(const std::vector<double>& mesh, const std::vector<Matrix>& fu_at_gauss,
                                  double period, const CollocationScheme& s) {
    const int N = static_cast<int>(mesh.size()) - 1, m = s.ncol();
    const int n = static_cast<int>(fu_at_gauss.front().rows());
    Matrix M = Matrix::Identity(n, n);
    Matrix block(n * m, n * (m + 1));
    for (int j = 0; j < N; ++j) M = interval_transfer(mesh, fu_at_gauss, period, s, j, block).bottomRows(n) * M;
    return M;
}

Profile variational_solution(const std::vector<double>& mesh, const std::vector<Matrix>& fu_at_gauss, double period,
                             const CollocationScheme& s, const Vector& v0) {
    const int N = static_cast<int>(mesh.size()) - 1, m = s.ncol();
    const int n = static_cast<int>(fu_at_gauss.front().rows());
    Profile v;
    v.mesh = mesh;
    v.nodes.resize(n, N * m + 1);
    v.nodes.col(0) = v0;
    Matrix block(n * m, n * (m + 1));
    for (int j = 0; j < N; ++j) {
        const Vector inner = interval_transfer(mesh, fu_at_gauss, period, s, j, block) * v.nodes.col(j * m);
        for (int k = 1; k <= m; ++k) v.nodes.col(j * m + k) = inner.segment((k - 1) * n, n);
    }
    return v;
}

Matrix monodromy_from_collocation(const Problem& p, const Profile& orbit, double period, double lambda,
                                  const CollocationScheme& s) {
    const Matrix g = values_at_gauss(orbit, s);
    std::vector<Matrix> fu(g.cols());
    Vector f, fl;
    for (int c = 0; c < g.cols(); ++c) p.jacobians(g.col(c), lambda, f, fu[c], fl);
    return monodromy_from_collocation(orbit.mesh, fu, period, s);
}

Matrix monodromy_by_integration(const Problem& p, const Vector& u0, double period, double lambda, double tolerance) {
    namespace odeint = boost::numeric::odeint;
    const int n = static_cast<int>(u0.size());
    using State = std::vector<double>;
    State y(n + n * n, 0.0);
    for (int i = 0; i < n; ++i) y[i] = u0[i];
    for (int i = 0; i < n; ++i) y[n + i * n + i] = 1.0;  // Phi column-major
    auto rhs = [&](const State& x, State& dxdt, double) {
        const Eigen::Map<const Vector> u(x.data(), n);
        const Eigen::Map<const Matrix> Phi(x.data() + n, n, n);
        Vector f, fl;
        Matrix fu;
        p.jacobians(u, lambda, f, fu, fl);
        Eigen::Map<Vector>(dxdt.data(), n) = period * f;
        Eigen::Map<Matrix>(dxdt.data() + n, n, n) = period * fu * Phi;
    };
    odeint::integrate_adaptive(odeint::make_controlled<odeint::runge_kutta_dopri5<State>>(tolerance, tolerance), rhs,
                               y, 0.0, 1.0, 1e-3);
    return Eigen::Map<const Matrix>(y.data() + n, n, n);
}

CycleStability cycle_stability(const Matrix& monodromy) {
    CycleStability c;
    Eigen::EigenSolver<Matrix> es(monodromy, false);
    for (int i = 0; i < es.eigenvalues().size(); ++i) c.multipliers.push_back(es.eigenvalues()[i]);
    std::sort(c.multipliers.begin(), c.multipliers.end(),
              [](const auto& a, const auto& b) { return std::abs(a) > std::abs(b); });
    c.trivial_error = INFINITY;
    for (int i = 0; i < static_cast<int>(c.multipliers.size()); ++i) {
        const double d = std::abs(c.multipliers[i] - 1.0);
        if (d < c.trivial_error) { c.trivial_error = d; c.trivial = i; }
    }
    int complex_outside = 0;  // nontrivial complex multipliers outside the circle
    for (int i = 0; i < static_cast<int>(c.multipliers.size()); ++i) {
        if (i == c.trivial) continue;
        const auto& mu = c.multipliers[i];
        if (std::abs(mu) > 1.0) {
            ++c.unstable;
            if (mu.imag() != 0.0) ++complex_outside;
        }
        if (mu.imag() == 0.0 && mu.real() < -1.0) ++c.real_below_minus_one;
    }
    // A complex trivial multiplier's partner has its modulus: counted above when outside.
    const bool partner_outside = c.trivial >= 0 && c.multipliers[c.trivial].imag() != 0.0 && std::abs(c.multipliers[c.trivial]) > 1.0;
    c.complex_pairs_outside = (complex_outside - (partner_outside ? 1 : 0)) / 2;
    return c;
}

}  // namespace f15::engine
