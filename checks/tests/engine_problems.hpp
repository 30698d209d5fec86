#pragma once
// Small problems with known answers for the engine tests.
#include <array>
#include <cmath>
#include <vector>

#include "f15/engine/continuation.hpp"
#include "f15/engine/periodic_continuation.hpp"
#include "f15/engine/problem.hpp"

namespace f15::checks {

// The location requirement for special points, in the parameter (the engine locates
// equilibria's to ContinuationSettings::locate_tolerance = 1e-10).
constexpr double kLocate = 1e-9;

// A branch's special points of one type, in order.
inline std::vector<engine::SpecialPoint> of_type(const engine::Branch& b, engine::PointType t) {
    std::vector<engine::SpecialPoint> out;
    for (const auto& s : b.special)
        if (s.type == t) out.push_back(s);
    return out;
}

// A cycle family's first (last: last = true) special point of one type, or nullptr.
inline const engine::CycleSpecialPoint* cycle_point(const engine::CycleFamily& f, engine::CyclePointType t, bool last = false) {
    const engine::CycleSpecialPoint* found = nullptr;
    for (const auto& sp : f.special)
        if (sp.type == t && (last || !found)) found = &sp;
    return found;
}

using engine::Matrix;
using engine::Vector;

// A problem from a callable giving f, df/du, df/dl.
template <class F>
class LambdaProblem : public engine::Problem {
public:
    LambdaProblem(int n, F f) : n_(n), f_(f) {}
    int dimension() const override { return n_; }
    Vector f(const Vector& u, double l) const override {
        Vector f, fl;
        Matrix fu;
        f_(u, l, f, fu, fl);
        return f;
    }
    void jacobians(const Vector& u, double l, Vector& f, Matrix& fu, Vector& fl) const override { f_(u, l, f, fu, fl); }

private:
    int n_;
    F f_;
};
template <class F>
LambdaProblem<F> make_problem(int n, F f) {
    return LambdaProblem<F>(n, f);
}

// The thesis's fold example y' = l - y^2: LP at (l, y) = (0, 0).
inline auto fold_problem() {
    return make_problem(1, [](const Vector& u, double l, Vector& f, Matrix& fu, Vector& fl) {
        f = Vector::Constant(1, l - u[0] * u[0]);
        fu = Matrix::Constant(1, 1, -2.0 * u[0]);
        fl = Vector::Constant(1, 1.0);
    });
}

// The thesis's pitchfork y' = l y - y^3: BP at (0, 0), branches y = 0 and y^2 = l.
inline auto pitchfork_problem() {
    return make_problem(1, [](const Vector& u, double l, Vector& f, Matrix& fu, Vector& fl) {
        const double y = u[0];
        f = Vector::Constant(1, l * y - y * y * y);
        fu = Matrix::Constant(1, 1, l - 3.0 * y * y);
        fl = Vector::Constant(1, y);
    });
}

// Hopf normal form x' = l x - w y + s x r2, y' = w x + l y + s y r2 (r2 = x^2 + y^2): HB at l = 0
// with frequency w; cycles of radius sqrt(-l/s); first Lyapunov coefficient s/w... for w = 1 it is s.
inline auto hopf_problem(double sigma, double omega = 1.0) {
    return make_problem(2, [sigma, omega](const Vector& u, double l, Vector& f, Matrix& fu, Vector& fl) {
        const double x = u[0], y = u[1], r2 = x * x + y * y;
        f.resize(2);
        f << l * x - omega * y + sigma * x * r2, omega * x + l * y + sigma * y * r2;
        fu.resize(2, 2);
        fu << l + sigma * (r2 + 2 * x * x), -omega + 2 * sigma * x * y, omega + 2 * sigma * x * y,
            l + sigma * (r2 + 2 * y * y);
        fl.resize(2);
        fl << x, y;
    });
}

// A fold of cycles: x' = x g - y, y' = x + y g with g = l + r2 - r2^2 (r2 = x^2 + y^2), the
// Bautin normal form's truncation at l1 = 1 > 0. Its subcritical Hopf point at l = 0 sends cycles
// of radius sqrt(r2), r2 (1 - r2) = -l, period 2 pi, into l < 0; they fold at r2 = 1/2, l = -1/4,
// and return to l = 0 at r2 = 1. The nontrivial multiplier is exp(4 pi r2 (1 - 2 r2)).
inline auto cycle_fold_problem() {
    return make_problem(2, [](const Vector& u, double l, Vector& f, Matrix& fu, Vector& fl) {
        const double x = u[0], y = u[1], r2 = x * x + y * y, g = l + r2 - r2 * r2, dg = 1.0 - 2.0 * r2;  // dg/dr2
        f.resize(2);
        f << x * g - y, x + y * g;
        fu.resize(2, 2);
        fu << g + 2.0 * x * x * dg, -1.0 + 2.0 * x * y * dg, 1.0 + 2.0 * x * y * dg, g + 2.0 * y * y * dg;
        fl.resize(2);
        fl << x, y;
    });
}

// The A -> B reaction in a CSTR (Uppal, Ray and Poore 1974; AUTO-07p demo 'ab'):
//   x1' = -x1 + D (1 - x1) exp(x2),  x2' = -x2 + D B (1 - x1) exp(x2) - beta x2,
// continued in the Damkoehler number D. On equilibria x2 = B x1/(1 + beta) and
// D = x1 exp(-x2)/(1 - x1), so folds (dD/dx1 = 0) lie exactly where x1 (1 - x1) = (1 + beta)/B.
struct Cstr {
    double B = 14.0, beta = 2.0;
    double x2_of(double x1) const { return B * x1 / (1.0 + beta); }
    double D_of(double x1) const { return x1 * std::exp(-x2_of(x1)) / (1.0 - x1); }
    std::array<double, 2> fold_x1() const {
        const double disc = std::sqrt(1.0 - 4.0 * (1.0 + beta) / B);
        return {0.5 * (1.0 - disc), 0.5 * (1.0 + disc)};
    }
    auto problem() const {
        const double B_ = B, beta_ = beta;
        return make_problem(2, [B_, beta_](const Vector& u, double D, Vector& f, Matrix& fu, Vector& fl) {
            const double x1 = u[0], x2 = u[1], e = std::exp(x2);
            f.resize(2);
            f << -x1 + D * (1 - x1) * e, -x2 + D * B_ * (1 - x1) * e - beta_ * x2;
            fu.resize(2, 2);
            fu << -1 - D * e, D * (1 - x1) * e, -D * B_ * e, -1 + D * B_ * (1 - x1) * e - beta_;
            fl.resize(2);
            fl << (1 - x1) * e, B_ * (1 - x1) * e;
        });
    }
};

// The adaptive-control system of Lur'e type in MatCont's manual and testruns (adaptx):
//   x' = y, y' = z, z' = -alpha z - beta y - x + x^2,
// continued in alpha at beta = 1: a Hopf point at the origin at alpha = 1, and on its cycles a
// period doubling the manual reports at alpha = 0.6303020, period 6.364071.
inline auto lure_problem(double beta = 1.0) {
    return make_problem(3, [beta](const Vector& u, double alpha, Vector& f, Matrix& fu, Vector& fl) {
        const double x = u[0], y = u[1], z = u[2];
        f.resize(3);
        f << y, z, -alpha * z - beta * y - x + x * x;
        fu.resize(3, 3);
        fu << 0, 1, 0, 0, 0, 1, -1 + 2 * x, -beta, -alpha;
        fl.resize(3);
        fl << 0, 0, -z;
    });
}

// Rossler's system x' = -y - z, y' = x + a y, z' = b + z (x - c), continued in c. Its equilibria
// solve x^2 - c x + a b = 0 (y = -x/a, z = x/a) and meet in a fold at c = 2 sqrt(ab); with
// a = b = 0.2 that is c = 0.4 at x = 0.2, where the Jacobian [[0, -1, -1], [1, a, 0], [z, 0, x - c]]
// has trace 0, determinant 0 and sum of principal minors 1.96: eigenvalues 0 and +-1.4i, a
// zero-Hopf point (a fold and a Hopf point together).
struct Rossler {
    double a = 0.2, b = 0.2;
    double c_fold() const { return 2.0 * std::sqrt(a * b); }
    // The equilibrium on the branch x = (c - sqrt(c^2 - 4ab)) / 2.
    Vector lower_equilibrium(double c) const {
        const double x = 0.5 * (c - std::sqrt(c * c - 4 * a * b));
        Vector u(3);
        u << x, -x / a, x / a;
        return u;
    }
    auto problem() const {
        const double a_ = a, b_ = b;
        return make_problem(3, [a_, b_](const Vector& u, double c, Vector& f, Matrix& fu, Vector& fl) {
            const double x = u[0], y = u[1], z = u[2];
            f.resize(3);
            f << -y - z, x + a_ * y, b_ + z * (x - c);
            fu.resize(3, 3);
            fu << 0, -1, -1, 1, a_, 0, z, 0, x - c;
            fl.resize(3);
            fl << 0, 0, -z;
        });
    }
};

}  // namespace f15::checks
