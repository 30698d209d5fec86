#include "f15/engine/hopf.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>

namespace f15::engine {
namespace {

using Complex = std::complex<double>;
using CVector = Eigen::VectorXcd;
using CMatrix = Eigen::MatrixXcd;

// Steps of the central differences: the error of B is O(h^2) + O(eps/h) in relative terms, of C
// O(h^2) + O(eps/h^2); these balance both near 1e-8 relative for states of order 1-100.
constexpr double kStepB = 1e-5;
constexpr double kStepC = 1e-4;

class Derivatives {
public:
    // step_scale multiplies both steps (2 for the check of LyapunovEstimate).
    Derivatives(const Problem& p, const Vector& u, double lambda, double step_scale = 1.0)
        : p_(p), u_(u), lambda_(lambda), step_b_(kStepB * step_scale), step_c_(kStepC * step_scale) {}

    Matrix jac(const Vector& u) const {
        Vector f, fl;
        Matrix fu;
        p_.jacobians(u, lambda_, f, fu, fl);
        return fu;
    }
    // d2f[a, b] for real a, b.
    Vector B(const Vector& a, const Vector& b) const {
        const double nb = b.norm();
        if (nb == 0.0) return Vector::Zero(u_.size());
        const double h = step_b_ / nb;
        return (jac(u_ + h * b) * a - jac(u_ - h * b) * a) / (2.0 * h);
    }
    // d3f[a, b, c] for real a, b, c.
    Vector C(const Vector& a, const Vector& b, const Vector& c) const {
        const double nb = b.norm(), nc = c.norm();
        if (nb == 0.0 || nc == 0.0) return Vector::Zero(u_.size());
        const double hb = step_c_ / nb, hc = step_c_ / nc;
        return (jac(u_ + hb * b + hc * c) * a - jac(u_ - hb * b + hc * c) * a - jac(u_ + hb * b - hc * c) * a +
                jac(u_ - hb * b - hc * c) * a) / (4.0 * hb * hc);
    }
    // Complex arguments by multilinearity over real and imaginary parts.
    CVector B(const CVector& x, const CVector& y) const {
        const Vector xr = x.real(), xi = x.imag(), yr = y.real(), yi = y.imag();
        return (B(xr, yr) - B(xi, yi)).cast<Complex>() + Complex(0, 1) * (B(xr, yi) + B(xi, yr)).cast<Complex>();
    }
    CVector C(const CVector& x, const CVector& y, const CVector& z) const {
        const Vector parts[3][2] = {{x.real(), x.imag()}, {y.real(), y.imag()}, {z.real(), z.imag()}};
        CVector sum = CVector::Zero(u_.size());
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j)
                for (int k = 0; k < 2; ++k) {
                    const Complex factor = std::pow(Complex(0, 1), i + j + k);
                    sum += factor * C(parts[0][i], parts[1][j], parts[2][k]).cast<Complex>();
                }
        return sum;
    }

private:
    const Problem& p_;
    Vector u_;
    double lambda_;
    double step_b_, step_c_;
};

// The eigenvector of M for the eigenvalue nearest target.
CVector eigenvector_near(const Matrix& M, Complex target) {
    Eigen::EigenSolver<Matrix> es(M);
    int best = 0;
    for (int i = 1; i < es.eigenvalues().size(); ++i) {
        if (std::abs(es.eigenvalues()[i] - target) < std::abs(es.eigenvalues()[best] - target)) best = i;
    }
    return es.eigenvectors().col(best);
}

// The formula's three terms (before the division by 2 w) with the given step scale.
struct LyapunovTerms {
    Complex c, b1, b2;  // <p, C(q,q,conj q)>, <p, B(q, A^-1 B(q, conj q))>, <p, B(conj q, (2iw - A)^-1 B(q,q))>
    Matrix A;              // the Jacobian at the point
};
LyapunovTerms lyapunov_terms(const Problem& p, const Vector& u, double lambda, double omega, double step_scale) {
    const Derivatives d(p, u, lambda, step_scale);
    const Matrix A = d.jac(u);
    const int n = static_cast<int>(u.size());
    const Complex iw(0.0, omega);
    CVector q = eigenvector_near(A, iw);
    q.normalize();
    CVector pv = eigenvector_near(A.transpose(), -iw);
    pv /= std::conj(pv.dot(q));  // Eigen's dot conjugates the first argument: <p, q> = p^H q = 1
    const CVector qb = q.conjugate();
    const CVector b_qqb = d.B(q, qb);
    const CVector b_qq = d.B(q, q);
    const CVector s1 = A.cast<Complex>().partialPivLu().solve(b_qqb);
    const CMatrix shifted = (Complex(2.0) * iw) * CMatrix::Identity(n, n) - A.cast<Complex>();
    const CVector s2 = shifted.partialPivLu().solve(b_qq);
    return {pv.dot(d.C(q, q, qb)), pv.dot(d.B(q, s1)), pv.dot(d.B(qb, s2)), A};
}
double combine(const LyapunovTerms& t, double omega) { return (t.c - 2.0 * t.b1 + t.b2).real() / (2.0 * omega); }

}  // namespace

double zero_hopf_ratio(const Matrix& A, double omega) {
    // The pair is the eigenvalue nearest iw and its conjugate; the others' smallest modulus.
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Matrix>(A, false).eigenvalues();
    const Complex iw(0.0, omega);
    const int n = static_cast<int>(ev.size());
    int at = 0;
    for (int i = 1; i < n; ++i)
        if (std::abs(ev[i] - iw) < std::abs(ev[at] - iw)) at = i;
    double smallest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i)
        if (i != at && ev[i] != std::conj(ev[at])) smallest = std::min(smallest, std::abs(ev[i]));
    return smallest / std::abs(omega);
}

double first_lyapunov_coefficient(const Problem& p, const Vector& u, double lambda, double omega) {
    return combine(lyapunov_terms(p, u, lambda, omega, 1.0), omega);
}

bool LyapunovEstimate::zero_hopf() const { return !(conditioning >= kZeroHopfConditioning); }

bool LyapunovEstimate::defined() const {
    return !zero_hopf() && std::isfinite(value) && std::abs(value - at_double_steps) <= 1e-3 * terms + rounding;
}

std::string LyapunovEstimate::why_undefined() const {
    std::ostringstream os;
    if (zero_hopf()) {
        os << "first Lyapunov coefficient not defined: zero-Hopf, the Jacobian is singular (an eigenvalue of "
           << conditioning << " times the frequency beside the pair, below " << kZeroHopfConditioning
           << ": a fold at the same point)";
    } else {
        os << "first Lyapunov coefficient not defined: the Jacobian is not smooth here (the differences give " << value
           << " at their steps, " << at_double_steps << " at twice the steps)";
    }
    return os.str();
}

double LyapunovEstimate::value_if_defined() const {
    return defined() ? value : std::numeric_limits<double>::quiet_NaN();
}

LyapunovEstimate first_lyapunov_coefficient_checked(const Problem& p, const Vector& u, double lambda, double omega) {
    const LyapunovTerms t = lyapunov_terms(p, u, lambda, omega, 1.0);
    LyapunovEstimate e;
    e.value = combine(t, omega);
    e.conditioning = zero_hopf_ratio(t.A, omega);
    e.at_double_steps = combine(lyapunov_terms(p, u, lambda, omega, 2.0), omega);
    e.terms = (std::abs(t.c) + 2.0 * std::abs(t.b1) + std::abs(t.b2)) / (2.0 * std::abs(omega));
    e.rounding = 1e3 * std::numeric_limits<double>::epsilon() * t.A.norm() / (kStepC * kStepC) / (2.0 * std::abs(omega));
    return e;
}

}  // namespace f15::engine
