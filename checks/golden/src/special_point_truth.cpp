// The 50-digit truth of the pinned LP and HB points (special_point_truth.hpp).
//
// Defining systems (the engine's, docs/numerics.md), unknowns x in 50 digits:
//   LP: x = (u, lambda, v):        f(u, lambda) = 0, J v = 0, <c, v> = 1;
//   HB: x = (u, lambda, v, kappa): f = 0, (J^2 + kappa I) v = 0, <c, v> = 1, <c, J v> = 0
// (kappa = omega^2), with c = v0 / |v0|^2 from the double pipeline's eigenvector (for HB the real
// part of the critical eigenvector, its phase turned so that its real and imaginary parts are
// orthogonal, which makes <c, J v0> = 0).
//
// Derivatives: central differences of the reference form in 50 digits, step h = 1e-13 max(1,
// |u_j|): truncation h^2 f''' / 6 ~ 1e-26 relative, rounding 1e-50 / h ~ 1e-37, so J and the
// located point carry >= 25 correct digits (checked: the same point refined with h = 1e-14 agrees
// to better than 1e-24, checks/tests/drift_calibration.cpp). Central differences rather than
// boost autodiff: the reference form is written for one scalar type T with its literals parsed
// in T (parse_literal), `pw`, and Fortran-style branches on values; autodiff's fvar type would need
// every one of them to accept it, and differences of a 50-digit evaluation are already 10 orders
// more precise than the double pipeline's error being measured. On the |beta| kink (the symmetric
// branch, beta = +-1e-40) the beta column is differenced one-sided (second order, h and 2h) on the
// side of the double's beta: the side whose Jacobian the double pipeline used. A point with
// another breakpoint inside its stencil is skipped with that reason.
//
// Newton: chord iterations in 50 digits with one Newton matrix, formed at the double point from
// the same system evaluated in long double (the reference form in long double, Jacobian step 1e-6,
// the u and lambda columns by central differences of step 1e-5, the v and kappa columns exact:
// ~1e-8 relative, so each 50-digit step gains ~8 digits; 4-6 steps from the double's ~1e-13).
// Where the corrections do not shrink a thousandfold a step, the matrix is formed again in 50
// digits (outer step 1e-15). Stop when the correction is below 1e-34 relative, or below 1e-30 and
// no longer shrinking (the residual's own rounding noise, ~1e-37 / h); 12 steps at most; accepted
// below 1e-30.
#include "f15/golden/special_point_truth.hpp"

#include <Eigen/Eigenvalues>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <complex>
#include <vector>

#include "f15/aircraft/equilibrium_problem.hpp"
#include "f15/aircraft/equilibrium_run.hpp"
#include "f15/aircraft/reference_options.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "f15/reference/model.hpp"

namespace f15::golden {

using nlohmann::json;

namespace {

using Big = boost::multiprecision::cpp_bin_float_50;
using BigVector = std::vector<Big>;

constexpr double kOuterStep = 1e-15;
constexpr double kConverged = 1e-34;
constexpr double kAccepted = 1e-30;
constexpr int kMaxSteps = 12;
// |beta| below this (deg) is on the kink: the symmetric branch's beta is +-1e-40.
constexpr double kOnKink = 1e-6;

template <class T>
T magnitude(const T& x) { return x < 0 ? T(-x) : x; }
Big big_abs(const Big& x) { return magnitude(x); }

// Solves A x = b (n x n, row-major) by Gaussian elimination with partial pivoting.
template <class T>
std::vector<T> solve(std::vector<T> A, std::vector<T> b) {
    const std::size_t n = b.size();
    for (std::size_t k = 0; k < n; ++k) {
        std::size_t p = k;
        for (std::size_t i = k + 1; i < n; ++i)
            if (magnitude(A[i * n + k]) > magnitude(A[p * n + k])) p = i;
        if (A[p * n + k] == 0) throw std::runtime_error("the defining system's Newton matrix is singular");
        if (p != k) {
            for (std::size_t j = 0; j < n; ++j) std::swap(A[k * n + j], A[p * n + j]);
            std::swap(b[k], b[p]);
        }
        for (std::size_t i = k + 1; i < n; ++i) {
            const T m = A[i * n + k] / A[k * n + k];
            if (m == 0) continue;
            for (std::size_t j = k; j < n; ++j) A[i * n + j] -= m * A[k * n + j];
            b[i] -= m * b[k];
        }
    }
    std::vector<T> x(n);
    for (std::size_t k = n; k-- > 0;) {
        T s = b[k];
        for (std::size_t j = k + 1; j < n; ++j) s -= A[k * n + j] * x[j];
        x[k] = s / A[k * n + k];
    }
    return x;
}

template <class T>
struct Model {
    std::array<T, 8> par;
    int swept = 0;
    reference::Options options;
    double relative_step = 1e-13;
    int beta_side = 0;  // 0: central in beta; +-1: one-sided on that side (the |beta| kink)

    std::array<T, 8> f(const T* u, const T& lambda) const {
        std::array<T, 8> U, P = par;
        for (int i = 0; i < 8; ++i) U[i] = u[i];
        P[swept] = lambda;
        return reference::FUNX(U, P, options);
    }
    // J (8 x 8, row-major) by differences.
    std::array<T, 64> jacobian(const T* u, const T& lambda) const {
        std::array<T, 64> J;
        for (int j = 0; j < 8; ++j) {
            const T h = T(relative_step) * std::max(T(1), magnitude(u[j]));
            std::array<T, 8> w;
            for (int i = 0; i < 8; ++i) w[i] = u[i];
            if (j == 1 && beta_side != 0) {
                const T s = h * beta_side;
                const auto f0 = f(u, lambda);
                w[1] = u[1] + s;
                const auto f1 = f(w.data(), lambda);
                w[1] = u[1] + 2 * s;
                const auto f2 = f(w.data(), lambda);
                for (int i = 0; i < 8; ++i) J[i * 8 + j] = (-3 * f0[i] + 4 * f1[i] - f2[i]) / (2 * s);
            } else {
                w[j] = u[j] + h;
                const auto fp = f(w.data(), lambda);
                w[j] = u[j] - h;
                const auto fm = f(w.data(), lambda);
                for (int i = 0; i < 8; ++i) J[i * 8 + j] = (fp[i] - fm[i]) / (2 * h);
            }
        }
        return J;
    }
};

template <class T>
std::array<T, 8> times(const std::array<T, 64>& J, const T* v) {
    std::array<T, 8> r;
    for (int i = 0; i < 8; ++i) {
        T s = 0;
        for (int j = 0; j < 8; ++j) s += J[i * 8 + j] * v[j];
        r[i] = s;
    }
    return r;
}

// The defining system G(y) (LP: n = 17, HB: n = 18, see the top of the file).
template <class T>
std::vector<T> residual(const Model<T>& m, const std::vector<T>& y, const std::array<T, 8>& c, bool hb,
                        std::array<T, 64>* J_out = nullptr) {
    const std::size_t n = y.size();
    std::vector<T> G(n);
    const auto f = m.f(y.data(), y[8]);
    const auto J = m.jacobian(y.data(), y[8]);
    const auto Jv = times(J, &y[9]);
    for (int i = 0; i < 8; ++i) G[i] = f[i];
    T cv = 0;
    for (int i = 0; i < 8; ++i) cv += c[i] * y[9 + i];
    if (hb) {
        const auto JJv = times(J, Jv.data());
        T cJv = 0;
        for (int i = 0; i < 8; ++i) {
            G[8 + i] = JJv[i] + y[17] * y[9 + i];
            cJv += c[i] * Jv[i];
        }
        G[16] = cv - 1;
        G[17] = cJv;
    } else {
        for (int i = 0; i < 8; ++i) G[8 + i] = Jv[i];
        G[16] = cv - 1;
    }
    if (J_out) *J_out = J;
    return G;
}

// The Newton matrix dG/dy at y: the u and lambda columns by central differences (step
// outer_step relative), the v and kappa columns exact (G is linear in them).
template <class T>
std::vector<T> newton_matrix(const Model<T>& m, const std::vector<T>& y, const std::array<T, 8>& c, bool hb, double outer_step) {
    const std::size_t n = y.size();
    std::vector<T> M(n * n, T(0));
    std::array<T, 64> J;
    residual(m, y, c, hb, &J);
    for (int j = 0; j <= 8; ++j) {
        const T d = T(outer_step) * std::max(T(1), magnitude(y[j]));
        std::vector<T> yp = y, ym = y;
        yp[j] += d;
        ym[j] -= d;
        const auto gp = residual(m, yp, c, hb), gm = residual(m, ym, c, hb);
        for (std::size_t i = 0; i < n; ++i) M[i * n + j] = (gp[i] - gm[i]) / (2 * d);
    }
    std::array<T, 64> J2;
    if (hb)
        for (int i = 0; i < 8; ++i)
            for (int k = 0; k < 8; ++k) {
                T s = 0;
                for (int j = 0; j < 8; ++j) s += J[i * 8 + j] * J[j * 8 + k];
                J2[i * 8 + k] = s;
            }
    for (int k = 0; k < 8; ++k) {
        const std::size_t col = 9 + k;
        for (int i = 0; i < 8; ++i) M[(8 + i) * n + col] = hb ? T(J2[i * 8 + k] + (i == k ? y[17] : T(0))) : J[i * 8 + k];
        M[16 * n + col] = c[k];
        if (hb) {
            T cJ = 0;
            for (int i = 0; i < 8; ++i) cJ += c[i] * J[i * 8 + k];
            M[17 * n + col] = cJ;
        }
    }
    if (hb)
        for (int i = 0; i < 8; ++i) M[(8 + i) * n + 17] = y[9 + i];
    return M;
}

}  // namespace

SpecialPointTruth special_point_truth(const aircraft::RunResult& run, const engine::SpecialPoint& sp, double relative_step) {
    SpecialPointTruth t;
    const bool hb = sp.type == engine::PointType::HB;
    if (sp.type == engine::PointType::BP) {
        t.skipped = std::abs(sp.u[model::kBetaDeg]) < kOnKink
                        ? "a branch point on the |beta| kink (beta = 0: the symmetric branch's pitchfork), where the Jacobian has two "
                          "one-sided values and the defining system is not smooth (an NS-fit type)"
                        : "a branch point off the kink: no defining system refined for BP (none pinned today)";
        return t;
    }
    if (!hb && sp.type != engine::PointType::LP) {
        t.skipped = "not an LP, BP or HB";
        return t;
    }
    Model<Big> m;
    try {
        m.options = aircraft::reference_options(run.spec.variant);
    } catch (const std::exception& e) {
        t.skipped = std::string("no reference form: ") + e.what();
        return t;
    }
    m.swept = run.spec.parameter;
    for (int i = 0; i < 8; ++i) m.par[i] = Big(run.start_params[i]);
    m.relative_step = relative_step;
    const bool on_kink = std::abs(sp.u[model::kBetaDeg]) < kOnKink;
    m.beta_side = on_kink ? (sp.u[model::kBetaDeg] < 0 || std::signbit(sp.u[model::kBetaDeg]) ? -1 : 1) : 0;

    // No other breakpoint inside the stencil (the double problem's smooth pieces).
    const aircraft::EquilibriumProblem problem(model::FastModel(run.spec.variant), run.start_params, run.spec.parameter);
    const engine::Vector u0 = sp.u;
    const auto piece = problem.smooth_piece(u0, sp.lambda);
    for (int j = 0; j <= 8; ++j) {
        const double h = 3 * relative_step * std::max(1.0, std::abs(j < 8 ? u0[j] : sp.lambda));
        for (int side : {-1, 1}) {
            if (j == 1 && on_kink && side != m.beta_side) continue;
            engine::Vector w = u0;
            double l = sp.lambda;
            (j < 8 ? w[j] : l) += side * h;
            if (problem.smooth_piece(w, l) != piece) {
                t.skipped = "a curve-fit breakpoint (" + problem.describe_breakpoint(piece, problem.smooth_piece(w, l)) +
                            ") lies within the difference step";
                return t;
            }
        }
    }

    // The start: the double point and its critical eigenvector.
    model::Jacobians jac;
    problem.model().rhs_and_jacobians(model::StateVector(u0), problem.params_at(sp.lambda), jac);
    Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> es(jac.states);
    int best = -1;
    for (int k = 0; k < 8; ++k) {
        const auto l = es.eigenvalues()[k];
        const double score = hb ? (l.imag() > 0 ? std::abs(l - std::complex<double>(0, sp.frequency)) : INFINITY) : std::abs(l);
        if (std::isfinite(score) && (best < 0 || score < (hb ? std::abs(es.eigenvalues()[best] - std::complex<double>(0, sp.frequency))
                                                             : std::abs(es.eigenvalues()[best]))))
            best = k;
    }
    if (best < 0) {
        t.skipped = "no critical eigenvalue found at the double point";
        return t;
    }
    Eigen::Matrix<double, 8, 1> v0;
    if (hb) {
        Eigen::Matrix<double, 8, 1> a = es.eigenvectors().col(best).real(), b = es.eigenvectors().col(best).imag();
        const double theta = 0.5 * std::atan2(-2 * a.dot(b), a.dot(a) - b.dot(b));
        v0 = a * std::cos(theta) - b * std::sin(theta);
    } else {
        v0 = es.eigenvectors().col(best).real();
    }
    v0 /= v0.norm();
    const int n = hb ? 18 : 17;
    BigVector x(n);
    for (int i = 0; i < 8; ++i) x[i] = Big(u0[i]);
    x[8] = Big(sp.lambda);
    std::array<Big, 8> c;
    for (int i = 0; i < 8; ++i) x[9 + i] = c[i] = Big(v0[i]);
    if (hb) x[17] = Big(sp.frequency) * Big(sp.frequency);

    // The Newton matrix in long double (the reference form in long double, Jacobian step 1e-6,
    // outer step 1e-5: ~1e-8 relative), converted: chord iterations in 50 digits then gain ~8
    // digits each. Where that does not converge, the matrix in 50 digits.
    Model<long double> ml;
    ml.options = m.options;
    ml.swept = m.swept;
    ml.beta_side = m.beta_side;
    ml.relative_step = 1e-6;
    for (int i = 0; i < 8; ++i) ml.par[i] = static_cast<long double>(run.start_params[i]);
    std::vector<long double> xl(n);
    std::array<long double, 8> cl;
    for (int i = 0; i < n; ++i) xl[i] = static_cast<long double>(x[i]);
    for (int i = 0; i < 8; ++i) cl[i] = static_cast<long double>(c[i]);
    const auto Ml = newton_matrix(ml, xl, cl, hb, 1e-5);
    std::vector<Big> M(Ml.size());
    for (std::size_t i = 0; i < Ml.size(); ++i) M[i] = Big(Ml[i]);

    BigVector G = residual(m, x, c, hb);
    double correction = INFINITY;
    bool fifty_digit_matrix = false;
    for (t.iterations = 0; t.iterations < kMaxSteps;) {
        BigVector dx;
        try {
            dx = solve(M, G);
        } catch (const std::exception& e) {
            t.skipped = e.what();
            return t;
        }
        const double previous = correction;
        correction = 0.0;
        for (int i = 0; i < n; ++i) {
            correction = std::max(correction, static_cast<double>(big_abs(dx[i]) / (1 + big_abs(x[i]))));
            x[i] -= dx[i];
        }
        ++t.iterations;
        if (correction < kConverged) break;
        // At the residual's own noise (the 50-digit rounding over the difference step, ~1e-37):
        // the corrections stop shrinking.
        if (correction < kAccepted && !(correction < 1e-2 * previous)) break;
        if (!fifty_digit_matrix && t.iterations >= 2 && !(correction < 1e-3 * previous)) {
            M = newton_matrix(m, x, c, hb, kOuterStep);  // the slow, sure way
            fifty_digit_matrix = true;
        }
        G = residual(m, x, c, hb);
    }
    t.last_correction = correction;
    if (!(correction < kAccepted)) {
        t.skipped = "Newton on the defining system did not converge in 50 digits (last correction " + std::to_string(correction) + ")";
        return t;
    }
    t.parameter = static_cast<double>(x[8]);
    t.parameter_low = static_cast<double>(x[8] - Big(t.parameter));
    t.parameter_error = static_cast<double>(big_abs(Big(sp.lambda) - x[8]));
    for (int i = 0; i < 8; ++i) {
        t.state[i] = static_cast<double>(x[i]);
        t.state_error = std::max(t.state_error, static_cast<double>(big_abs(Big(u0[i]) - x[i]) / (1 + big_abs(x[i]))));
    }
    if (hb) {
        const Big omega = sqrt(x[17]);
        t.frequency = static_cast<double>(omega);
        t.frequency_error = static_cast<double>(big_abs(Big(sp.frequency) - omega) / (1 + omega));
    }
    return t;
}

void add_special_point_truth(json& baselines) {
    if (!baselines.contains("equilibria")) return;
    for (auto& [name, entry] : baselines["equilibria"].items()) {
        if (entry.contains("error")) continue;
        const aircraft::RunResult& run = thesis_run(name);
        std::size_t k = 0;
        for (const auto& b : run.branches)
            for (const auto& sp : b.branch.special) {
                json& p = entry["special_points"].at(k++);
                if (sp.type != engine::PointType::LP && sp.type != engine::PointType::HB && sp.type != engine::PointType::BP) continue;
                const SpecialPointTruth t = special_point_truth(run, sp);
                if (!t.skipped.empty()) {
                    p["truth_skipped"] = t.skipped;
                    continue;
                }
                json truth = {{"parameter", t.parameter}, {"state", t.state}, {"iterations", t.iterations}};
                json error = {{"parameter", t.parameter_error}, {"state", t.state_error}};
                if (sp.type == engine::PointType::HB) {
                    truth["frequency"] = t.frequency;
                    error["frequency"] = t.frequency_error;
                }
                truth["error"] = error;
                p["truth"] = truth;
            }
    }
}

}  // namespace f15::golden
