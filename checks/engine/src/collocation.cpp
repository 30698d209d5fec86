#include "f15/engine/collocation.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace f15::engine {

CollocationScheme::CollocationScheme(int ncol) : m_(ncol) {
    if (ncol < 2 || ncol > 7) throw std::invalid_argument("ncol must be 2..7 (AUTO's NCOL range)");
    // Gauss-Legendre by Golub-Welsch: the eigenvalues of the Jacobi matrix of the Legendre
    // recurrence are the points on [-1, 1]; the weights are 2 (first eigenvector component)^2.
    Matrix J = Matrix::Zero(m_, m_);
    for (int k = 1; k < m_; ++k) J(k - 1, k) = J(k, k - 1) = k / std::sqrt(4.0 * k * k - 1.0);
    Eigen::SelfAdjointEigenSolver<Matrix> es(J);
    for (int i = 0; i < m_; ++i) {
        zeta_.push_back(0.5 * (es.eigenvalues()[i] + 1.0));
        weight_.push_back(es.eigenvectors()(0, i) * es.eigenvectors()(0, i));  // sums to 1 on [0, 1]
    }
    L_.resize(m_, m_ + 1);
    dL_.resize(m_, m_ + 1);
    for (int i = 0; i < m_; ++i) {
        const double x = zeta_[i];
        for (int k = 0; k <= m_; ++k) {
            L_(i, k) = basis_at(k, x);
            double d = 0.0;
            const double sk = double(k) / m_;
            for (int l = 0; l <= m_; ++l) {
                if (l == k) continue;
                const double sl = double(l) / m_;
                double prod = 1.0 / (sk - sl);
                for (int r = 0; r <= m_; ++r) {
                    if (r == k || r == l) continue;
                    const double sr = double(r) / m_;
                    prod *= (x - sr) / (sk - sr);
                }
                d += prod;
            }
            dL_(i, k) = d;
        }
    }
    double factorial = 1.0;
    for (int k = 2; k <= m_; ++k) factorial *= k;
    for (int k = 0; k <= m_; ++k) {
        double denom = 1.0;
        for (int l = 0; l <= m_; ++l)
            if (l != k) denom *= double(k - l) / m_;
        dmL_.push_back(factorial / denom);
    }
}

double CollocationScheme::basis_at(int k, double x) const {
    const double sk = double(k) / m_;
    double v = 1.0;
    for (int l = 0; l <= m_; ++l) {
        if (l == k) continue;
        const double sl = double(l) / m_;
        v *= (x - sl) / (sk - sl);
    }
    return v;
}

Profile constant_profile(const Vector& u, int ntst, int ncol) {
    Profile p;
    for (int j = 0; j <= ntst; ++j) p.mesh.push_back(double(j) / ntst);
    p.nodes = u.replicate(1, ntst * ncol + 1);
    return p;
}

Matrix values_at_gauss(const Profile& p, const CollocationScheme& s) {
    const int N = p.intervals(), m = s.ncol();
    Matrix out = Matrix::Zero(p.nodes.rows(), N * m);
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < m; ++i)
            for (int k = 0; k <= m; ++k) out.col(j * m + i) += s.basis(i, k) * p.nodes.col(j * m + k);
    return out;
}

Matrix derivatives_at_gauss(const Profile& p, const CollocationScheme& s) {
    const int N = p.intervals(), m = s.ncol();
    Matrix out = Matrix::Zero(p.nodes.rows(), N * m);
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < m; ++i)
            for (int k = 0; k <= m; ++k)
                out.col(j * m + i) += (s.basis_derivative(i, k) / p.h(j)) * p.nodes.col(j * m + k);
    return out;
}

Vector value_at(const Profile& p, const CollocationScheme& s, double t) {
    const int N = p.intervals(), m = s.ncol();
    t -= std::floor(t);
    int j = static_cast<int>(std::upper_bound(p.mesh.begin(), p.mesh.end(), t) - p.mesh.begin()) - 1;
    j = std::clamp(j, 0, N - 1);
    const double x = (t - p.mesh[j]) / p.h(j);
    Vector v = Vector::Zero(p.nodes.rows());
    for (int k = 0; k <= m; ++k) v += s.basis_at(k, x) * p.nodes.col(j * m + k);
    return v;
}

double integral_inner(const Profile& a, const Profile& b, const CollocationScheme& s) {
    const Matrix ga = values_at_gauss(a, s), gb = values_at_gauss(b, s);
    const int N = a.intervals(), m = s.ncol();
    double sum = 0.0;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < m; ++i) sum += a.h(j) * s.gauss_weight(i) * ga.col(j * m + i).dot(gb.col(j * m + i));
    return sum;
}

Matrix integral_weights(const std::vector<double>& mesh, const Matrix& b_at_gauss, const CollocationScheme& s) {
    const int N = static_cast<int>(mesh.size()) - 1, m = s.ncol();
    Matrix W = Matrix::Zero(b_at_gauss.rows(), N * m + 1);
    for (int j = 0; j < N; ++j) {
        const double h = mesh[j + 1] - mesh[j];
        for (int i = 0; i < m; ++i)
            for (int k = 0; k <= m; ++k) W.col(j * m + k) += (h * s.gauss_weight(i) * s.basis(i, k)) * b_at_gauss.col(j * m + i);
    }
    return W;
}

Profile interpolate(const Profile& p, const CollocationScheme& s, const std::vector<double>& new_mesh) {
    const int N = static_cast<int>(new_mesh.size()) - 1, m = s.ncol();
    Profile q;
    q.mesh = new_mesh;
    q.nodes.resize(p.nodes.rows(), N * m + 1);
    for (int j = 0; j < N; ++j)
        for (int k = 0; k < m; ++k) q.nodes.col(j * m + k) = value_at(p, s, q.node_time(j, k, m));
    q.nodes.col(N * m) = p.nodes.col(p.nodes.cols() - 1);
    return q;
}

namespace {

// Per interval, the estimate of |u^(m+1)|_inf from the jumps of the m-th derivative at its ends.
std::vector<double> higher_derivative(const Profile& p, const CollocationScheme& s) {
    const int N = p.intervals(), m = s.ncol();
    std::vector<Vector> D(N);
    for (int j = 0; j < N; ++j) {
        D[j] = Vector::Zero(p.nodes.rows());
        for (int k = 0; k <= m; ++k) D[j] += s.basis_mth_derivative(k) * p.nodes.col(j * m + k);
        D[j] /= std::pow(p.h(j), m);
    }
    std::vector<double> at_mesh(N);  // at mesh point j, between intervals j - 1 and j (periodic)
    for (int j = 0; j < N; ++j) {
        const int prev = (j + N - 1) % N;
        at_mesh[j] = (D[j] - D[prev]).lpNorm<Eigen::Infinity>() / (0.5 * (p.h(prev) + p.h(j)));
    }
    std::vector<double> out(N);
    for (int j = 0; j < N; ++j) out[j] = 0.5 * (at_mesh[j] + at_mesh[(j + 1) % N]);
    return out;
}

}  // namespace

std::vector<double> adapted_mesh(const Profile& p, const CollocationScheme& s) {
    const int N = p.intervals(), m = s.ncol();
    const std::vector<double> d = higher_derivative(p, s);
    std::vector<double> phi(N);
    double mean = 0.0;
    for (int j = 0; j < N; ++j) {
        phi[j] = std::pow(d[j], 1.0 / (m + 1));
        mean += phi[j] * p.h(j);
    }
    if (!(mean > 0.0) || !std::isfinite(mean)) return p.mesh;
    // A floor keeps intervals from growing without bound where the orbit is nearly polynomial.
    for (double& v : phi) v = std::max(v, 0.05 * mean);
    std::vector<double> cumulative(N + 1, 0.0);
    for (int j = 0; j < N; ++j) cumulative[j + 1] = cumulative[j] + phi[j] * p.h(j);
    std::vector<double> mesh(N + 1);
    mesh[0] = 0.0;
    mesh[N] = 1.0;
    int l = 0;
    for (int i = 1; i < N; ++i) {
        const double target = cumulative[N] * i / N;
        while (l < N - 1 && cumulative[l + 1] < target) ++l;
        mesh[i] = p.mesh[l] + (target - cumulative[l]) / phi[l];
    }
    return mesh;
}

double collocation_error_estimate(const Profile& p, const CollocationScheme& s) {
    const std::vector<double> d = higher_derivative(p, s);
    double e = 0.0;
    for (int j = 0; j < p.intervals(); ++j) e = std::max(e, std::pow(p.h(j), s.ncol() + 1) * d[j]);
    return e;
}

void assemble_collocation(const Problem& problem, const Profile& pr, double T, double lambda, const CollocationScheme& s,
                          CollocationSystem& sys) {
    const int N = pr.intervals(), m = s.ncol(), n = static_cast<int>(pr.nodes.rows());
    const Matrix g = values_at_gauss(pr, s);
    const Eigen::Index rows = Eigen::Index(n) * (N * m + 1);
    if (sys.r.size() < rows) sys.r.resize(rows);
    sys.fu.resize(N * m);
    sys.blocks.resize(N);
    sys.globals.resize(N);
    sys.finite = true;
    Vector f, fl;
    for (int j = 0; j < N; ++j) {
        const double h = pr.h(j);
        Matrix& B = sys.blocks[j];
        B.resize(n * m, n * (m + 1));
        sys.globals[j].resize(n * m, 2);
        for (int i = 0; i < m; ++i) {
            const int c = j * m + i;
            Matrix& fu = sys.fu[c];
            problem.jacobians(g.col(c), lambda, f, fu, fl);
            if (!f.allFinite() || !fu.allFinite()) sys.finite = false;
            auto res = sys.r.segment(Eigen::Index(c) * n, n);
            res = -h * T * f;
            for (int k = 0; k <= m; ++k) res += s.basis_derivative(i, k) * pr.nodes.col(j * m + k);
            for (int k = 0; k <= m; ++k) {
                B.block(i * n, k * n, n, n) = (-h * T * s.basis(i, k)) * fu;
                B.block(i * n, k * n, n, n).diagonal().array() += s.basis_derivative(i, k);
            }
            sys.globals[j].block(i * n, 0, n, 1) = -h * f;
            sys.globals[j].block(i * n, 1, n, 1) = -h * T * fl;
        }
    }
    const Eigen::Index per = Eigen::Index(N) * m * n;
    sys.collocation_residual = sys.r.head(per).lpNorm<Eigen::Infinity>();
    sys.r.segment(per, n) = pr.nodes.col(N * m) - pr.nodes.col(0);
    if (!sys.r.head(rows).allFinite()) sys.finite = false;
}

}  // namespace f15::engine
