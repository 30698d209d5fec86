// The periodic-orbit engine on problems with known answers: the Hopf normal form (exact cycles)
// and the period doubling of the Lur'e adaptive-control system published in MatCont's manual.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <numbers>

#include "engine_problems.hpp"
#include <Eigen/Dense>
#include <Eigen/SVD>
#include <limits>
#include <boost/numeric/odeint.hpp>

#include "f15/engine/condensed_solver.hpp"
#include "f15/engine/continuation.hpp"
#include "f15/engine/hopf.hpp"
#include "f15/engine/periodic_continuation.hpp"
#include "f15/engine/floquet.hpp"

using namespace f15;
using namespace f15::checks;
using engine::CycleSettings;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

engine::HopfStart hopf_at_origin(const engine::Problem& p, int n, double lambda, double omega) {
    engine::HopfStart h;
    h.u = Vector::Zero(n);
    h.lambda = lambda;
    h.omega = omega;
    h.lyapunov1 = engine::first_lyapunov_coefficient(p, h.u, lambda, omega);
    return h;
}

// The Lur'e system's cycles from its Hopf point at alpha = 1 down to alpha_min (NTST 40, NCOL 4).
template <class P>
engine::CycleFamily lure_cycles(const P& p, double alpha_min, double locate_tolerance) {
    CycleSettings s;
    s.ntst = 40;
    s.lambda_min = alpha_min;
    s.lambda_max = 1.0;
    s.ds = 0.05;
    s.ds_max = 0.2;
    s.locate_tolerance = locate_tolerance;
    return engine::continue_cycles_from_hopf(p, hopf_at_origin(p, 3, 1.0, 1.0), s);
}

// The nontrivial multiplier of a planar cycle.
double nontrivial_multiplier(const engine::Orbit& o) {
    const auto& c = o.stability;
    return c.multipliers[c.trivial == 0 ? 1 : 0].real();
}

struct NormalFormErrors {
    double mesh_radius = 0, radius = 0, period = 0, multiplier = 0, trivial = 0;
    int orbits = 0;
};

// Worst errors over the family of the supercritical normal form (sigma = -1) up to l = 0.5:
// radius sqrt(l), period 2 pi, nontrivial multiplier exp(-4 pi l).
NormalFormErrors normal_form_errors(int ntst, int ncol) {
    const auto p = hopf_problem(-1.0);
    CycleSettings s;
    s.ntst = ntst;
    s.ncol = ncol;
    s.lambda_max = 0.5;
    s.ds = 0.05;
    s.ds_max = 0.1;
    s.adapt_every = 1000;  // the exact cycles are uniform in time: keep the uniform mesh
    const auto fam = engine::continue_cycles_from_hopf(p, hopf_at_origin(p, 2, 0.0, 1.0), s);
    NormalFormErrors e;
    for (const auto& o : fam.orbits) {
        const double l = o.lambda;
        for (int c = 0; c < o.profile.nodes.cols(); ++c) {
            const double err = std::abs(o.profile.nodes.col(c).norm() - std::sqrt(l));
            e.radius = std::max(e.radius, err);
            if (c % ncol == 0) e.mesh_radius = std::max(e.mesh_radius, err);
        }
        e.period = std::max(e.period, std::abs(o.period - kTwoPi));
        e.multiplier = std::max(e.multiplier, std::abs(nontrivial_multiplier(o) - std::exp(-4.0 * std::numbers::pi * l)));
        e.trivial = std::max(e.trivial, o.stability.trivial_error);
        ++e.orbits;
    }
    REQUIRE(fam.stop_reason == "parameter bound reached");
    return e;
}

}  // namespace

TEST_CASE("Hopf normal form: cycles of radius sqrt(l), period 2 pi, multiplier exp(-4 pi l)", "[engine][cycles]") {
    // Collocation at Gauss points is superconvergent at the mesh points: there, and in the period
    // and the monodromy matrix, the error is O(h^(2 NCOL)); at the nodes inside the intervals it
    // is O(h^(NCOL + 1)). The convergence study checks both orders (halving h must divide the
    // error by about 2^8 = 256, and 2^5 = 32, for NCOL = 4) and the bounds at NTST = 20.
    const auto coarse = normal_form_errors(10, 4);
    const auto fine = normal_form_errors(20, 4);
    std::cout << "Hopf normal form, NCOL 4, worst over " << fine.orbits << " orbits (NTST 10 -> 20): radius at mesh points "
              << coarse.mesh_radius << " -> " << fine.mesh_radius << ", at all nodes " << coarse.radius << " -> "
              << fine.radius << ", period " << coarse.period << " -> " << fine.period
              << ", multiplier " << coarse.multiplier << " -> " << fine.multiplier << ", trivial multiplier "
              << coarse.trivial << " -> " << fine.trivial << "\n";
    CHECK(fine.orbits >= 10);
    CHECK(fine.mesh_radius <= 1e-9);
    CHECK(fine.radius <= 1e-7);
    CHECK(fine.period <= 1e-9);
    CHECK(fine.multiplier <= 1e-9);
    CHECK(fine.trivial <= 1e-9);
    // Order: at least 2^7 per halving where the coarse error is above rounding.
    if (coarse.mesh_radius > 1e-12) CHECK(coarse.mesh_radius / std::max(fine.mesh_radius, 1e-300) >= 128.0);
    CHECK(coarse.radius / fine.radius >= 24.0);  // 2^5 less a margin for the pre-asymptotic range
    if (coarse.period > 1e-12) CHECK(coarse.period / std::max(fine.period, 1e-300) >= 128.0);
}

TEST_CASE("Hopf normal form: the first Lyapunov coefficient gives the side of the cycles", "[engine][cycles]") {
    for (const double sigma : {-1.0, +1.0}) {
        const auto p = hopf_problem(sigma);
        CycleSettings s;
        s.ntst = 20;
        s.lambda_min = -0.3;
        s.lambda_max = 0.3;
        s.ds = 0.02;
        const auto fam = engine::continue_cycles_from_hopf(p, hopf_at_origin(p, 2, 0.0, 1.0), s);
        // l1 = 2 sigma / w; the cycles of radius ds lie at l = -sigma ds^2.
        CHECK(fam.predicted_shift == Approx(-sigma * s.ds * s.ds).epsilon(1e-6));
        CHECK(fam.first_shift == Approx(-sigma * s.ds * s.ds).epsilon(1e-6));
        REQUIRE(fam.orbits.size() > 5);
        for (const auto& o : fam.orbits) {
            CHECK(o.lambda * -sigma > 0.0);
            CHECK(o.stability.stable() == (sigma < 0));  // supercritical: stable cycles
        }
    }
}

TEST_CASE("Floquet multipliers from collocation agree with the variational equations", "[engine][cycles]") {
    // A nonlinear orbit with a nontrivial profile: the Lur'e system's cycle at alpha ~ 0.8.
    const auto p = lure_problem();
    const auto fam = lure_cycles(p, 0.8, 1e-7);
    REQUIRE(fam.stop_reason == "parameter bound reached");
    const auto& o = fam.orbits.back();
    const engine::Matrix by_collocation =
        engine::monodromy_from_collocation(p, o.profile, o.period, o.lambda, engine::CollocationScheme(4));
    const engine::Matrix by_integration = engine::monodromy_by_integration(p, o.profile.nodes.col(0), o.period, o.lambda, 1e-12);
    const auto a = engine::cycle_stability(by_collocation), b = engine::cycle_stability(by_integration);
    double worst = 0.0;
    for (std::size_t i = 0; i < a.multipliers.size(); ++i) worst = std::max(worst, std::abs(a.multipliers[i] - b.multipliers[i]));
    std::cout << "Lur'e orbit at alpha " << o.lambda << ", period " << o.period << ": multipliers collocation vs integration differ by "
              << worst << "; trivial multiplier error " << a.trivial_error << " (collocation), " << b.trivial_error
              << " (integration)\n";
    // Integration at 1e-12 over one period; collocation O(h^8) with h = 1/40: both well below 1e-7.
    CHECK(worst <= 1e-7);
    CHECK(a.trivial_error <= 1e-8);
}

TEST_CASE("Lur'e system: the period doubling at MatCont's published location", "[engine][cycles]") {
    // MatCont manual (Dhooge, Govaerts, Kuznetsov et al.), section "Adaptive control example",
    // testrun testadapt.m: "Period Doubling (period = 6.364071e+000, parameter = 6.303020e-001)".
    // Seven significant digits: the tolerance is half a unit in the last one, plus MatCont's own
    // discretisation (NTST 20, NCOL 4, tolerances 1e-6) of the same order.
    const auto p = lure_problem();
    const auto fam = lure_cycles(p, 0.5, 1e-9);
    const engine::CycleSpecialPoint* pd = cycle_point(fam, engine::CyclePointType::PD, true);
    REQUIRE(pd != nullptr);
    std::cout.precision(10);
    std::cout << "Lur'e PD at alpha = " << pd->orbit.lambda << ", period " << pd->orbit.period << " (MatCont 0.6303020, 6.364071); "
              << fam.orbits.size() << " orbits, " << fam.newton_iterations << " Newton iterations\n";
    CHECK(std::abs(pd->orbit.lambda - 0.6303020) <= 1e-6);
    CHECK(std::abs(pd->orbit.period - 6.364071) <= 1e-5);
    // The multiplier at -1 is there.
    double nearest = INFINITY;
    for (const auto& mu : pd->orbit.stability.multipliers) nearest = std::min(nearest, std::abs(mu + 1.0));
    CHECK(nearest <= 1e-5);
    // Cycles from the supercritical Hopf point are stable until the PD.
    for (const auto& o : fam.orbits)
        if (o.lambda > pd->orbit.lambda + 1e-3) CHECK(o.stability.stable());
}

TEST_CASE("the condensed collocation solver agrees with a dense LU of the whole system", "[engine][cycles]") {
    // A random system with the collocation structure (n = 3, N = 6, m = 4), diagonally weighted
    // like a collocation matrix so that it is well conditioned: both solutions must agree to
    // rounding (condition number x machine epsilon, printed).
    const int n = 3, N = 6, m = 4;
    engine::CondensedSolver solver(n, N, m);
    const int size = solver.size();
    std::srand(7);
    std::vector<Matrix> blocks(N), globals(N);
    Matrix dense = Matrix::Zero(size, size);
    for (int j = 0; j < N; ++j) {
        blocks[j] = Matrix::Random(n * m, n * (m + 1));
        blocks[j].middleCols(n, n * (m - 1)).diagonal().array() += 4.0;
        globals[j] = Matrix::Random(n * m, 2);
        dense.block(n * m * j, n * m * j, n * m, n * (m + 1)) = blocks[j];
        dense.block(n * m * j, size - 2, n * m, 2) = globals[j];
    }
    for (int a = 0; a < n; ++a) {
        dense(n * m * N + a, n * N * m + a) = 1.0;
        dense(n * m * N + a, a) = -1.0;
    }
    const Matrix border = Matrix::Random(2, size);
    dense.bottomRows(2) = border;
    REQUIRE(solver.factorize(blocks, globals, border));
    const Vector rhs = Vector::Random(size);
    const Vector x = solver.solve(rhs), y = dense.partialPivLu().solve(rhs);
    Eigen::JacobiSVD<Matrix> svd(dense);
    const double cond = svd.singularValues()(0) / svd.singularValues()(size - 1);
    const double err = (x - y).norm() / y.norm();
    std::cout << "condensed vs dense solve: relative difference " << err << ", condition number " << cond << "\n";
    CHECK(err <= 100.0 * cond * std::numeric_limits<double>::epsilon());
    CHECK((dense * x - rhs).norm() <= 1e-10 * rhs.norm() * cond);
}

TEST_CASE("cycles are not started at a zero-Hopf point, and the message says why", "[engine][periodic][hopf]") {
    // Rossler's fold at c = 0.4 with eigenvalues 0, +-1.4i (engine_problems.hpp). The start used to
    // solve equilibria at c +- 1e-5 for d Re mu / d c, one side of which has none: "Newton did not
    // converge to an equilibrium", which named neither the Hopf point nor the reason.
    const checks::Rossler r;
    const auto p = r.problem();
    engine::HopfStart h;
    h.lambda = r.c_fold();
    h.u = r.lower_equilibrium(h.lambda);
    h.omega = 1.4;
    h.lyapunov1 = std::numeric_limits<double>::quiet_NaN();
    CycleSettings s;
    s.lambda_min = 0.0;
    s.lambda_max = 1.0;
    try {
        engine::continue_cycles_from_hopf(p, h, s);
        FAIL("the start at a zero-Hopf point did not throw");
    } catch (const engine::ConvergenceError& e) {
        const std::string what = e.what();
        INFO(what);
        CHECK(what.find("zero-Hopf") != std::string::npos);
        CHECK(what.find("lambda = 0.4") != std::string::npos);
    }
}

TEST_CASE("the cycle start's transversality comes from the eigenvalue's derivative along the branch",
          "[engine][periodic][hopf]") {
    // The Hopf normal form with Re mu = l: d Re mu / d l = 1 exactly.
    const auto p = hopf_problem(-1.0);
    CycleSettings s;
    s.lambda_min = -1.0;
    s.lambda_max = 1.0;
    s.max_points = 3;
    const auto fam = engine::continue_cycles_from_hopf(p, hopf_at_origin(p, 2, 0.0, 1.0), s);
    CHECK(fam.dRe_dlambda == Approx(1.0).epsilon(1e-8));
}

TEST_CASE("Lur'e system: the period-2 family from the period doubling, checked by integration", "[engine][cycles]") {
    // From the located PD (alpha 0.6303020, period 6.364071, above) the period-2 family starts
    // at twice the period and leaves the period-1 family; each of its orbits must be a true
    // orbit of twice the period (integration over one period returns to the start: an
    // independent check of the collocation) and not the period-1 orbit traversed twice.
    const auto p = lure_problem();
    const auto fam = lure_cycles(p, 0.5, 1e-9);
    const engine::CycleSpecialPoint* pd = cycle_point(fam, engine::CyclePointType::PD, true);
    REQUIRE(pd != nullptr);
    CycleSettings s;
    s.ntst = 80;
    s.lambda_min = 0.5;
    s.lambda_max = 1.0;
    s.ds = 0.02;
    s.ds_max = 0.1;
    s.max_points = 200;
    const auto two = engine::continue_cycles_from_period_doubling(p, pd->orbit, s);
    REQUIRE(two.orbits.size() > 5);
    std::cout.precision(10);
    std::cout << "Lur'e period-2 family: " << two.orbits.size() << " orbits from alpha " << two.orbits.front().lambda << " (period "
              << two.orbits.front().period << ") to " << two.orbits.back().lambda << "; " << two.stop_reason << "\n";
    for (const auto& sp : two.special)
        std::cout << "  " << engine::to_string(sp.type) << " at alpha " << sp.orbit.lambda << ", period " << sp.orbit.period << "\n";
    CHECK(std::abs(two.orbits.front().period - 2.0 * pd->orbit.period) <= 1e-2 * pd->orbit.period);
    CHECK(std::abs(two.orbits.front().lambda - pd->orbit.lambda) <= 1e-2);
    // The family exists below the PD (alpha decreasing: a supercritical period doubling).
    for (const auto& o : two.orbits) CHECK(o.lambda <= pd->orbit.lambda + 1e-6);
    const engine::CollocationScheme cs(s.ncol);
    const engine::Orbit& o = two.orbits[two.orbits.size() / 2];
    const Vector u0 = engine::value_at(o.profile, cs, 0.0), u_half = engine::value_at(o.profile, cs, 0.5);
    CHECK((u0 - u_half).norm() >= 1e-2);  // not the period-1 orbit twice
    const auto returned = [&] {
        namespace odeint = boost::numeric::odeint;
        std::vector<double> y(u0.data(), u0.data() + 3);
        auto rhs = [&](const std::vector<double>& x, std::vector<double>& dx, double) {
            const Vector f = p.f(Eigen::Map<const Vector>(x.data(), 3), o.lambda);
            dx.assign(f.data(), f.data() + 3);
        };
        odeint::integrate_adaptive(odeint::make_controlled<odeint::runge_kutta_dopri5<std::vector<double>>>(1e-11, 1e-11), rhs, y,
                                   0.0, o.period, 1e-3);
        return Eigen::Map<const Vector>(y.data(), 3).eval();
    }();
    std::cout << "  orbit at alpha " << o.lambda << ": |u(T) - u(0)| by integration " << (returned - u0).norm()
              << ", |u(T/2) - u(0)| " << (u_half - u0).norm() << "\n";
    CHECK((returned - u0).norm() <= 1e-5);
    // The cascade goes on: the period-2 family's own PD starts the period-4 family, which has
    // a PD of its own further down (alpha decreasing); the ratio of the intervals between the
    // three PDs is printed beside Feigenbaum's delta = 4.669, which it approaches.
    const engine::CycleSpecialPoint* pd2 = cycle_point(two, engine::CyclePointType::PD, true);
    REQUIRE(pd2 != nullptr);
    CHECK(std::abs(pd2->orbit.period - 2.0 * pd->orbit.period) <= 2e-2 * pd->orbit.period);
    s.ntst = 160;
    const auto four = engine::continue_cycles_from_period_doubling(p, pd2->orbit, s);
    const engine::CycleSpecialPoint* pd4 = cycle_point(four, engine::CyclePointType::PD);
    REQUIRE(pd4 != nullptr);
    std::cout << "  period-4 family: " << four.orbits.size() << " orbits, PD at alpha " << pd4->orbit.lambda << ", period "
              << pd4->orbit.period << "; (a1 - a2)/(a2 - a4) = "
              << (pd->orbit.lambda - pd2->orbit.lambda) / (pd2->orbit.lambda - pd4->orbit.lambda) << "\n";
    CHECK(std::abs(four.orbits.front().period - 4.0 * pd->orbit.period) <= 4e-2 * pd->orbit.period);
    CHECK(pd4->orbit.lambda < pd2->orbit.lambda);
}

TEST_CASE("a branch point of cycles: the other family, known in closed form", "[engine][cycles]") {
    // x' = l x - y - x r^2, y' = x + l y - y r^2 (r^2 = x^2 + y^2), z' = (r^2 - c) z - z^3: the
    // Hopf cycles r^2 = l, z = 0, period 2 pi, have the z-multiplier exp(2 pi (l - c)), which
    // passes +1 at l = c: a pitchfork of cycles (BPC), where the family z = +-sqrt(l - c) on the
    // same circle branches off. c = 0.5.
    const double c = 0.5;
    const auto p = make_problem(3, [c](const Vector& u, double l, Vector& f, Matrix& fu, Vector& fl) {
        const double x = u[0], y = u[1], z = u[2], r2 = x * x + y * y;
        f.resize(3);
        f << l * x - y - x * r2, x + l * y - y * r2, (r2 - c) * z - z * z * z;
        fu.resize(3, 3);
        fu << l - r2 - 2 * x * x, -1 - 2 * x * y, 0, 1 - 2 * x * y, l - r2 - 2 * y * y, 0, 2 * x * z, 2 * y * z, r2 - c - 3 * z * z;
        fl.resize(3);
        fl << x, y, 0;
    });
    CycleSettings s;
    s.ntst = 20;
    s.lambda_min = -1.0;
    s.lambda_max = 1.0;
    s.ds = 0.05;
    s.ds_max = 0.1;
    const auto fam = engine::continue_cycles_from_hopf(p, hopf_at_origin(p, 3, 0.0, 1.0), s);
    const engine::CycleSpecialPoint* bpc = cycle_point(fam, engine::CyclePointType::BPC, true);
    REQUIRE(bpc != nullptr);
    CHECK(std::abs(bpc->orbit.lambda - c) <= 1e-6);
    // Located by regula falsi on the bordered test function to a tolerance tied to the family's
    // discretisation error (a hundredth of it, within [locate_tolerance, 1e-6]). The whole
    // family (start, remeshed first orbit, the BPC, the end on the parameter bound) measured 12
    // extra orbits; sign bisection of the determinant to 1e-7 alone takes about 20.
    std::cout << "BPC located to " << bpc->location_tolerance << " (parameter error estimate " << bpc->parameter_error << "), "
              << fam.corrected_orbits - static_cast<int>(fam.orbits.size()) << " extra orbits in the family of " << fam.orbits.size()
              << "\n";
    CHECK(bpc->location_tolerance >= s.locate_tolerance);
    CHECK(bpc->location_tolerance <= 1e-6);
    CHECK(bpc->parameter_error > 0.0);
    CHECK(fam.corrected_orbits - static_cast<int>(fam.orbits.size()) <= 14);
    std::vector<int> signs;
    for (const int side : {+1, -1}) {
        const auto other = engine::continue_cycles_from_branch_point(p, fam, *bpc, s, side);
        REQUIRE(other.orbits.size() > 3);
        double worst = 0.0;
        int sign = 0;
        for (const auto& o : other.orbits) {
            // z is constant on each orbit: sqrt(l - c), of the side's sign; r^2 = l, period 2 pi.
            const double z = 0.5 * (o.profile.nodes.row(2).maxCoeff() + o.profile.nodes.row(2).minCoeff());
            worst = std::max({worst, std::abs(std::abs(z) - std::sqrt(std::max(0.0, o.lambda - c))),
                              std::abs(o.period - kTwoPi)});
            CHECK(o.lambda >= c - 1e-9);
            if (sign == 0 && std::abs(z) > 1e-3) sign = z > 0 ? 1 : -1;
        }
        std::cout << "BPC at l = " << bpc->orbit.lambda << " (exact 0.5), side " << side << ": " << other.orbits.size()
                  << " orbits to l = " << other.orbits.back().lambda << ", worst error in |z| and period " << worst << "\n";
        CHECK(worst <= 1e-6);
        signs.push_back(sign);
    }
    // The two sides are the two families z > 0 and z < 0.
    CHECK(signs[0] * signs[1] == -1);
}

TEST_CASE("cycles from a given orbit: a rough guess of the normal form's cycle is corrected and continued", "[engine][cycles]") {
    // Supercritical Hopf normal form: at l = 0.25 the cycle is the circle of radius 0.5, period
    // 2 pi. From 16 samples of a wrong circle (radius 0.4, period 6) the family is found and
    // continued up to l = 0.5 (radius sqrt(l) on every orbit), and down towards the Hopf point
    // (where the family stops once its orbits are half the first one's size).
    const auto p = hopf_problem(-1.0);
    std::vector<Vector> samples;
    for (int k = 0; k < 16; ++k) {
        const double th = kTwoPi * k / 16.0;
        samples.push_back((Vector(2) << 0.4 * std::cos(th), 0.4 * std::sin(th)).finished());
    }
    CycleSettings s;
    s.ntst = 20;
    s.lambda_min = 0.0;
    s.lambda_max = 0.5;
    s.ds = 0.05;
    s.ds_max = 0.1;
    for (const int direction : {+1, -1}) {
        s.direction = direction;
        const auto fam = engine::continue_cycles_from_orbit(p, samples, 6.0, 0.25, s);
        REQUIRE(fam.orbits.size() >= 3);
        double worst = 0.0;
        for (const auto& o : fam.orbits)
            for (int c = 0; c < o.profile.nodes.cols(); ++c)
                worst = std::max({worst, std::abs(o.profile.nodes.col(c).norm() - std::sqrt(o.lambda)), std::abs(o.period - kTwoPi)});
        std::cout << "from a given orbit, direction " << direction << ": " << fam.orbits.size() << " orbits from l = "
                  << fam.orbits.front().lambda << " to " << fam.orbits.back().lambda << ", worst error " << worst << "; "
                  << fam.stop_reason << "\n";
        // Corrected at l = 0.25; the mesh adapted to that orbit and the orbit corrected again on it
        // moves it along the family by the interpolation's error (measured: 1e-10).
        CHECK(std::abs(fam.orbits.front().lambda - 0.25) <= 1e-8);
        CHECK(worst <= 1e-6);
        CHECK((fam.orbits.back().lambda - fam.orbits.front().lambda) * direction > 0.1);
    }
    CHECK_THROWS_AS(engine::continue_cycles_from_orbit(p, {samples[0], samples[1]}, 6.0, 0.25, s), std::invalid_argument);
}

TEST_CASE("the condensed solver on a strongly unstable orbit: solution, determinant sign and log |det|", "[engine][cycles]") {
    // The collocation system of v' = T A v, A = diag(k, -k, 0) + a rotation, over a period on
    // which the unstable mode grows by exp(k T) = e^14 (1.2e6, the order of the F-15's largest
    // multipliers), with a phase and an arclength row, against a dense LU of the whole system:
    // the same solution (to the condition number times rounding), the same log |det|, and a
    // determinant sign that differs from the dense one's by a factor fixed by the sizes only (the
    // same for every such system; it changes exactly where the determinant does: the BPC test).
    const int n = 3, N = 20, m = 4;
    const engine::CollocationScheme cs(m);
    engine::CondensedSolver solver(n, N, m);
    const int size = solver.size();
    std::srand(11);
    int sign_ratio = 0;
    for (int trial = 0; trial < 4; ++trial) {
        const double k = 7.0, T = 2.0;
        Matrix A = Matrix::Zero(n, n);
        A(0, 0) = k;
        A(1, 1) = -k;
        A(0, 2) = 1.0 + trial;
        A(2, 0) = -(1.0 + trial);
        A += 0.3 * Matrix::Random(n, n);
        std::vector<double> mesh(N + 1);
        for (int j = 0; j <= N; ++j) mesh[j] = std::pow(double(j) / N, 1.0 + 0.1 * trial);  // non-uniform
        std::vector<Matrix> blocks(N), globals(N);
        Matrix dense = Matrix::Zero(size, size);
        for (int j = 0; j < N; ++j) {
            const double h = mesh[j + 1] - mesh[j];
            blocks[j].resize(n * m, n * (m + 1));
            for (int i = 0; i < m; ++i)
                for (int c = 0; c <= m; ++c) {
                    blocks[j].block(i * n, c * n, n, n) = (-h * T * cs.basis(i, c)) * A;
                    blocks[j].block(i * n, c * n, n, n).diagonal().array() += cs.basis_derivative(i, c);
                }
            globals[j] = Matrix::Random(n * m, 2);
            dense.block(n * m * j, n * m * j, n * m, n * (m + 1)) = blocks[j];
            dense.block(n * m * j, size - 2, n * m, 2) = globals[j];
        }
        for (int a = 0; a < n; ++a) {
            dense(n * m * N + a, n * N * m + a) = 1.0;
            dense(n * m * N + a, a) = -1.0;
        }
        const Matrix border = Matrix::Random(2, size);
        dense.bottomRows(2) = border;
        REQUIRE(solver.factorize(blocks, globals, border));
        const Vector rhs = Vector::Random(size);
        Vector x;
        solver.solve_into(rhs, x);
        const Eigen::PartialPivLU<Matrix> lu(dense);
        const Vector y = lu.solve(rhs);
        Eigen::JacobiSVD<Matrix> svd(dense);
        const double cond = svd.singularValues()(0) / svd.singularValues()(size - 1);
        double log_det = 0.0;
        for (int d = 0; d < size; ++d) log_det += std::log(std::abs(lu.matrixLU()(d, d)));
        const int dense_sign = lu.determinant() > 0 ? 1 : -1;
        std::cout << "unstable collocation system " << trial << ": condition " << cond << ", solution difference "
                  << (x - y).norm() / y.norm() << ", residual " << (dense * x - rhs).norm() / rhs.norm() << ", log|det| "
                  << solver.log_abs_determinant() << " (dense " << log_det << ")\n";
        CHECK((x - y).norm() <= 100.0 * cond * std::numeric_limits<double>::epsilon() * y.norm());
        CHECK((dense * x - rhs).norm() <= 1e-12 * cond * rhs.norm());
        CHECK(std::abs(solver.log_abs_determinant() - log_det) <= 1e-9 * (1.0 + std::abs(log_det)));
        const int ratio = solver.determinant_sign() * dense_sign;
        if (sign_ratio == 0) sign_ratio = ratio;
        CHECK(ratio == sign_ratio);
        // The same matrix with one row negated: the determinant changes sign, and so must the test.
        std::vector<Matrix> flipped = blocks;
        flipped[N / 2].row(0) *= -1.0;
        std::vector<Matrix> flipped_globals = globals;
        flipped_globals[N / 2].row(0) *= -1.0;
        REQUIRE(solver.factorize(flipped, flipped_globals, border));
        CHECK(solver.determinant_sign() * dense_sign == -sign_ratio);
        CHECK(std::abs(solver.log_abs_determinant() - log_det) <= 1e-9 * (1.0 + std::abs(log_det)));
    }
}

TEST_CASE("cycle families reuse factorisations: chord steps from the last orbit's", "[engine][cycles]") {
    // The Hopf normal form (cycles of radius sqrt(l)) up to l = 0.5 with the mesh adapted every 3
    // orbits: each orbit's corrector starts from the previous orbit's factorisation and
    // refactorises only where the chord steps contract poorly, and the converged orbit is
    // factorised once (its tangent, its determinant, the next seed); the mesh adaptation
    // corrects no orbit but the first. Measured: 11 orbits, 17 corrected (the start and its
    // remeshed orbit, the end on the bound), 33 factorisations: 1.94 a correction (Newton with
    // a final refactorisation, as before, typically 3).
    const auto p = hopf_problem(-1.0);
    CycleSettings s;
    s.ntst = 20;
    s.lambda_max = 0.5;
    s.ds = 0.05;
    s.ds_max = 0.1;
    const auto fam = engine::continue_cycles_from_hopf(p, hopf_at_origin(p, 2, 0.0, 1.0), s);
    const double n = static_cast<double>(fam.orbits.size());
    std::cout << "normal form: " << fam.orbits.size() << " orbits, " << fam.factorizations / n << " factorisations and "
              << (fam.corrected_orbits - n) / n << " extra orbits per orbit, " << fam.newton_iterations / n
              << " corrector iterations per orbit\n";
    REQUIRE(fam.orbits.size() >= 10);
    CHECK(fam.factorizations <= 2.2 * fam.corrected_orbits);
    CHECK(fam.corrected_orbits - n <= 7);
    double worst = 0.0;
    for (const auto& o : fam.orbits)
        for (int c = 0; c < o.profile.nodes.cols(); ++c) worst = std::max(worst, std::abs(o.profile.nodes.col(c).norm() - std::sqrt(o.lambda)));
    CHECK(worst <= 1e-6);
}

namespace {
// The fold-of-cycles problem's family from its Hopf point at l = 0 to the bound l = 0.1, past
// the fold at l = -1/4 (NTST 20 on the uniform mesh the exact cycles keep).
engine::CycleFamily folded_cycles(double ds_max, bool rescue, double ds_grow = 1.3) {
    const auto p = cycle_fold_problem();
    CycleSettings s;
    s.ntst = 20;
    s.lambda_min = -1.0;
    s.lambda_max = 0.1;
    s.ds = 0.05;
    s.ds_max = ds_max;
    s.rescue_turned_steps = rescue;
    s.ds_grow = ds_grow;
    s.adapt_every = 1000;
    engine::HopfStart h;
    h.u = Vector::Zero(2);
    h.omega = 1.0;
    h.lambda = 0.0;
    h.lyapunov1 = engine::first_lyapunov_coefficient(p, h.u, 0.0, 1.0);
    return engine::continue_cycles_from_hopf(p, h, s);
}
}  // namespace

TEST_CASE("a fold of cycles at its closed-form location, from the Hermite estimate in few orbits", "[engine][cycles]") {
    const auto fam = folded_cycles(0.2, true);
    const auto* lpc = cycle_point(fam, engine::CyclePointType::LPC);
    REQUIRE(lpc);
    REQUIRE(fam.stop_reason == "parameter bound reached");
    std::cout.precision(12);
    std::cout << "fold of cycles: LPC at " << lpc->orbit.lambda << ", period " << lpc->orbit.period << "; " << fam.orbits.size()
              << " orbits, " << fam.corrected_orbits << " corrected\n";
    // The exact fold: l = -1/4 on the circle r2 = 1/2 of period 2 pi (measured: -0.249999999363,
    // within the location tolerance 1e-7 of cycles beside the discretisation error, 1e-11 here).
    CHECK(std::abs(lpc->orbit.lambda + 0.25) <= 1e-7);
    CHECK(std::abs(lpc->orbit.profile.nodes.col(0).squaredNorm() - 0.5) <= 1e-3);
    CHECK(std::abs(lpc->orbit.period - kTwoPi) <= 1e-8);
    // Measured: 14 orbits, 21 corrected (the start and its remeshed orbit, the fold, the end on
    // the bound); 22 with the secant of d lambda/ds alone from the fold's bracket.
    CHECK(fam.corrected_orbits - static_cast<int>(fam.orbits.size()) <= 7);
}

TEST_CASE("a step the tangent rule turns down is taken as two half steps where they keep it", "[engine][cycles]") {
    // Long steps (doubled after every fast one, up to 1) round the fold of cycles: with the
    // rescue, the turned step's far end is kept where the half steps to it each turn the tangent
    // less than the rule allows; without it the step is halved and computed again. Both trace
    // the same family. Measured: 11 orbits, 17 corrected with the rescue, 20 without.
    const auto with = folded_cycles(1.0, true, 2.0), without = folded_cycles(1.0, false, 2.0);
    std::cout << "turned steps: " << with.orbits.size() << " orbits, " << with.corrected_orbits << " corrected with the rescue; "
              << without.orbits.size() << " orbits, " << without.corrected_orbits << " corrected without\n";
    for (const auto* f : {&with, &without}) {
        REQUIRE(f->stop_reason == "parameter bound reached");
        const auto* lpc = cycle_point(*f, engine::CyclePointType::LPC);
        REQUIRE(lpc);
        CHECK(std::abs(lpc->orbit.lambda + 0.25) <= 1e-7);
        for (const auto& o : f->orbits)  // every orbit on the family: r2 (1 - r2) = -l
            CHECK(std::abs(o.profile.nodes.col(0).squaredNorm() * (1.0 - o.profile.nodes.col(0).squaredNorm()) + o.lambda) <= 1e-6);
    }
    CHECK(with.corrected_orbits - static_cast<int>(with.orbits.size()) < without.corrected_orbits - static_cast<int>(without.orbits.size()));
}
