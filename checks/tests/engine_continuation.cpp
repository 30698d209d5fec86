// The continuation engine on problems with known answers (label `engine`).
#include <catch2/catch.hpp>
#include <cmath>

#include "engine_problems.hpp"
#include "f15/engine/continuation.hpp"
#include "f15/engine/hopf.hpp"

using namespace f15;
using engine::PointType;
using checks::kLocate;
using checks::of_type;
using engine::Vector;


TEST_CASE("fold y' = l - y^2: one LP at l = 0", "[engine][fold]") {
    const auto p = checks::fold_problem();
    engine::ContinuationSettings s;
    s.lambda_min = -1.0;
    s.lambda_max = 2.0;
    s.direction = -1;
    s.ds = 0.1;
    s.ds_max = 0.2;
    const auto b = engine::continue_branch(p, Vector::Constant(1, 1.0), 1.0, s);
    const auto lps = of_type(b, PointType::LP);
    REQUIRE(lps.size() == 1);
    CHECK(std::abs(lps[0].lambda) <= kLocate);
    CHECK(std::abs(lps[0].u[0]) <= 1e-4);  // y = sqrt(l) near the fold: 1e-9 in l is 3e-5 in y
    CHECK(of_type(b, PointType::BP).empty());
    CHECK(of_type(b, PointType::HB).empty());
    // The branch turns: it starts on y > 0 (stable) and ends on y < 0 (unstable) at l = 2.
    CHECK(b.points.front().stability.unstable == 0);
    CHECK(b.points.back().stability.unstable == 1);
    CHECK(b.points.back().u[0] < -1.0);
    CHECK(b.stop_reason == "parameter bound reached");
    CHECK(b.points.back().lambda == Approx(2.0).margin(1e-10));
}

TEST_CASE("pitchfork y' = l y - y^3: BP at 0 and both branches by switching", "[engine][pitchfork]") {
    const auto p = checks::pitchfork_problem();
    engine::ContinuationSettings s;
    s.lambda_min = -1.0;
    s.lambda_max = 1.0;
    s.ds = 0.05;
    s.ds_max = 0.1;
    const auto trivial = engine::continue_branch(p, Vector::Constant(1, 0.0), -1.0, s);
    const auto bps = of_type(trivial, PointType::BP);
    REQUIRE(bps.size() == 1);
    CHECK(std::abs(bps[0].lambda) <= kLocate);
    REQUIRE(bps[0].switch_direction.size() == 2);
    // The other branch leaves along u (the trivial one along l), with the canonical sign: the
    // direction's largest component positive, so "+" does not depend on the last bits.
    CHECK(bps[0].switch_direction[0] == Approx(1.0).margin(1e-6));
    for (double sign : {+1.0, -1.0}) {
        const engine::Vector dir = sign * bps[0].switch_direction;
        const engine::Vector start = bps[0].u + 0.05 * dir.head(1);
        const auto other = engine::continue_branch(p, start, bps[0].lambda + 0.05 * dir[1], s, &dir);
        REQUIRE(other.points.size() > 5);
        for (const auto& pt : other.points) CHECK(pt.u[0] * pt.u[0] == Approx(pt.lambda).margin(1e-9));
        CHECK(sign * other.points.back().u[0] == Approx(1.0).margin(1e-9));  // reaches l = 1 at y = +-1
        CHECK(other.points.back().stability.unstable == 0);  // supercritical: the new branches are stable
    }
}

TEST_CASE("Hopf normal form: HB at l = 0 with frequency 1 and the known Lyapunov coefficient", "[engine][hopf]") {
    for (double sigma : {-1.0, +1.0}) {
        const auto p = checks::hopf_problem(sigma);
        engine::ContinuationSettings s;
        s.lambda_min = -1.0;
        s.lambda_max = 1.0;
        s.ds = 0.1;
        const auto b = engine::continue_branch(p, Vector::Zero(2), -1.0, s);
        const auto hbs = of_type(b, PointType::HB);
        REQUIRE(hbs.size() == 1);
        CHECK(std::abs(hbs[0].lambda) <= kLocate);
        CHECK(hbs[0].frequency == Approx(1.0).epsilon(1e-9));
        // l1 depends on the normalisation of q; with Kuznetsov's <q, q> = 1, x = 2 Re(z q) gives
        // |x|^2 = 2 |z|^2, so z' = i z + 2 sigma z |z|^2 and l1 = Re(g21)/(2 w) = 2 sigma / w.
        // Tolerance: the central differences of B and C are accurate to ~1e-8 relative.
        CHECK(hbs[0].lyapunov1 == Approx(2.0 * sigma).epsilon(1e-6));
        CHECK(hbs[0].unstable_before == 0);
        CHECK(hbs[0].unstable_after == 2);
    }
}

TEST_CASE("at a kink of the Jacobian the first Lyapunov coefficient is not defined", "[engine][hopf]") {
    // x' = l x - y + k |x| - x r2, y' = x + l y + k |x| - y r2: continuous, but the Jacobian jumps
    // by 2k across x = 0, where the equilibrium sits for every l (as the F-15's symmetric branch
    // sits on beta = 0). The differences across the jump grow as the steps shrink (here as
    // 1/step^2: l1 -4.4e8, and a quarter of it at twice the steps); without the kink (k = 0)
    // the two agree, and the point is a supercritical Hopf point with l1 = -2.
    for (const double k : {0.0, 0.5}) {
        const auto p = checks::make_problem(2, [k](const Vector& u, double l, Vector& f, engine::Matrix& fu, Vector& fl) {
            const double x = u[0], y = u[1], r2 = x * x + y * y, sx = x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0);
            f.resize(2);
            f << l * x - y + k * std::abs(x) - x * r2, x + l * y + k * std::abs(x) - y * r2;
            fu.resize(2, 2);
            fu << l + k * sx - (r2 + 2 * x * x), -1 - 2 * x * y, 1 + k * sx - 2 * x * y, l - (r2 + 2 * y * y);
            fl.resize(2);
            fl << x, y;
        });
        const auto e = engine::first_lyapunov_coefficient_checked(p, Vector::Zero(2), 0.0, 1.0);
        INFO("k = " << k << ": l1 " << e.value << ", at twice the steps " << e.at_double_steps);
        if (k == 0.0) {
            CHECK(e.defined());
            CHECK(e.value == Approx(-2.0).epsilon(1e-6));
        } else {
            CHECK_FALSE(e.defined());
            CHECK(std::abs(e.value) > 1.5 * std::abs(e.at_double_steps));
        }
        // The continuation reports the Hopf point with l1 NaN and says why.
        engine::ContinuationSettings s;
        s.lambda_min = -1.0;
        s.lambda_max = 1.0;
        s.ds = 0.1;
        const auto hbs = of_type(engine::continue_branch(p, Vector::Zero(2), -1.0, s), PointType::HB);
        REQUIRE(hbs.size() == 1);
        CHECK(std::isnan(hbs[0].lyapunov1) == (k != 0.0));
        CHECK((hbs[0].note.find("not defined") != std::string::npos) == (k != 0.0));
    }
}

TEST_CASE("a neutral saddle is not a Hopf point", "[engine][hopf]") {
    // x' = y, y' = l x: eigenvalues +-sqrt(l) pass from +-i sqrt(-l) (a centre, l < 0) through 0
    // to a real pair +-sqrt(l). Re stays 0 for l < 0: no eigenvalue crosses with Im != 0.
    // Shifted so that the real pair crosses zero as a neutral saddle: x' = y + (x^2 - l), y' = x.
    const auto p = checks::make_problem(2, [](const engine::Vector& u, double l, engine::Vector& f,
                                              engine::Matrix& fu, engine::Vector& fl) {
        // Linear with eigenvalues l + 1 +- 1 ... a saddle with trace 2l: the real pair (l+1, l-1)
        // crosses zero one at a time; no complex pair exists.
        f.resize(2);
        f << (l + 1) * u[0], (l - 1) * u[1];
        fu.resize(2, 2);
        fu << l + 1, 0, 0, l - 1;
        fl.resize(2);
        fl << u[0], u[1];
    });
    engine::ContinuationSettings s;
    s.lambda_min = -0.5;
    s.lambda_max = 0.5;
    const auto b = engine::continue_branch(p, engine::Vector::Zero(2), -0.5, s);
    CHECK(of_type(b, PointType::HB).empty());
}

TEST_CASE("a complex pair with a small imaginary part crossing is a Hopf point", "[engine][hopf]") {
    const auto p = checks::hopf_problem(-1.0, 1e-3);
    engine::ContinuationSettings s;
    s.lambda_min = -0.01;
    s.lambda_max = 0.01;
    s.ds = 1e-3;
    s.ds_max = 2e-3;
    const auto b = engine::continue_branch(p, engine::Vector::Zero(2), -0.01, s);
    const auto hbs = of_type(b, PointType::HB);
    REQUIRE(hbs.size() == 1);
    CHECK(std::abs(hbs[0].lambda) <= kLocate);
    CHECK(hbs[0].frequency == Approx(1e-3).epsilon(1e-6));
}

TEST_CASE("CSTR (AUTO demo ab): both folds at their closed-form locations", "[engine][cstr]") {
    const checks::Cstr cstr;
    const auto p = cstr.problem();
    engine::ContinuationSettings s;
    s.lambda_min = 0.0;
    s.lambda_max = 0.2;
    s.ds = 0.01;
    s.ds_max = 0.05;
    s.max_points = 5000;
    // Start on the low-conversion branch at small D (x1 from the closed form).
    const double x1 = 0.02;
    engine::Vector u0(2);
    u0 << x1, cstr.x2_of(x1);
    const auto b = engine::continue_branch(p, u0, cstr.D_of(x1), s);
    const auto lps = of_type(b, PointType::LP);
    REQUIRE(lps.size() == 2);
    const auto fx = cstr.fold_x1();
    // The branch meets the fold at small x1 (D = 0.1057...) first, then the one at large x1.
    CHECK(lps[0].lambda == Approx(cstr.D_of(fx[0])).margin(kLocate));
    CHECK(lps[1].lambda == Approx(cstr.D_of(fx[1])).margin(kLocate));
    CHECK(lps[0].u[0] == Approx(fx[0]).margin(1e-4));
    CHECK(lps[1].u[0] == Approx(fx[1]).margin(1e-4));
    // The folds are located on their tangents alone (their iterates' eigenvalues are not
    // computed): the located point has its eigenvalues, one of them the fold's zero.
    for (const auto& lp : lps) {
        REQUIRE(lp.eigenvalues.size() == 2);
        CHECK(std::min(std::abs(lp.eigenvalues[0]), std::abs(lp.eigenvalues[1])) <= 1e-6);
    }
    // And every point lies on the closed-form equilibrium curve.
    for (const auto& pt : b.points) CHECK(pt.lambda == Approx(cstr.D_of(pt.u[0])).epsilon(1e-9));
}

namespace {
// f = l - g(u) with g piecewise linear: slope +1 below u = 1, -0.5 above. The branch l = g(u)
// turns at the corner and loses stability there without any smooth fold: an NS-fit point.
class CornerProblem : public engine::Problem {
public:
    int dimension() const override { return 1; }
    static double slope(double u) { return u < 1.0 ? 1.0 : -0.5; }
    static double g(double u) { return u < 1.0 ? u : 1.0 - 0.5 * (u - 1.0); }
    engine::Vector f(const engine::Vector& u, double l) const override { return engine::Vector::Constant(1, l - g(u[0])); }
    void jacobians(const engine::Vector& u, double l, engine::Vector& f, engine::Matrix& fu, engine::Vector& fl) const override {
        f = this->f(u, l);
        fu = engine::Matrix::Constant(1, 1, -slope(u[0]));
        fl = engine::Vector::Constant(1, 1.0);
    }
    std::uint64_t smooth_piece(const engine::Vector& u, double) const override { return u[0] >= 1.0 ? 1 : 0; }
};
}  // namespace

TEST_CASE("a change of stability at a breakpoint is NS-fit, not LP", "[engine][nonsmooth]") {
    const CornerProblem p;
    engine::ContinuationSettings s;
    s.lambda_min = -1.0;
    s.lambda_max = 2.0;
    s.ds = 0.13;
    s.max_points = 100;
    const auto b = engine::continue_branch(p, engine::Vector::Constant(1, 0.0), 0.0, s);
    const auto ns = of_type(b, PointType::NS_fit);
    REQUIRE(ns.size() == 1);
    CHECK(ns[0].lambda == Approx(1.0).margin(1e-9));
    CHECK(ns[0].unstable_before == 0);
    CHECK(ns[0].unstable_after == 1);
    // The breakpoint is bisected on the iterates' pieces alone; the two points beside it get
    // their eigenvalues afterwards: -1 below the corner, +0.5 above.
    REQUIRE(ns[0].eigenvalues_before.size() == 1);
    REQUIRE(ns[0].eigenvalues_after.size() == 1);
    CHECK(ns[0].eigenvalues_before[0].real() == -1.0);
    CHECK(ns[0].eigenvalues_after[0].real() == 0.5);
    CHECK(of_type(b, PointType::LP).empty());
}

TEST_CASE("two unstable real eigenvalues meeting and turning complex are not a Hopf point", "[engine][hopf]") {
    // u' = J(l) u, J = diag([[1, 1], [l, 1]], [[-1, 2], [-2, -1]]): eigenvalues 1 +- sqrt(l), a
    // complex pair 1 +- i sqrt(-l) for l < 0 and two real ones for 0 < l < 1, all unstable; and a
    // stable pair -1 +- 2i throughout. At l = 0 the count of unstable eigenvalues in complex pairs
    // changes (2 -> 0) with nothing on the imaginary axis. (The F-15 runs had eleven such false
    // Hopf points, where a complex pair on the other side of the step was taken for the same pair.)
    const auto p = checks::make_problem(4, [](const Vector& u, double l, Vector& f, engine::Matrix& fu, Vector& fl) {
        fu = engine::Matrix::Zero(4, 4);
        fu(0, 0) = 1.0, fu(0, 1) = 1.0, fu(1, 0) = l, fu(1, 1) = 1.0;
        fu(2, 2) = -1.0, fu(2, 3) = 2.0, fu(3, 2) = -2.0, fu(3, 3) = -1.0;
        f = fu * u;
        fl = Vector::Zero(4);
        fl[1] = u[0];
    });
    engine::ContinuationSettings s;
    s.lambda_min = -1.0;
    s.lambda_max = 0.5;
    s.ds = 0.05;
    s.ds_max = 0.1;
    const auto b = engine::continue_branch(p, Vector::Zero(4), -1.0, s);
    CHECK(b.points.front().stability.unstable_complex == 2);
    CHECK(b.points.back().stability.unstable_complex == 0);
    CHECK(b.points.back().stability.unstable == 2);
    CHECK(of_type(b, PointType::HB).empty());
    CHECK(of_type(b, PointType::NS_fit).empty());  // the unstable count stays 2: nothing changes
}

TEST_CASE("a Hopf point beside a stable pair of nearly the same frequency is located on the crossing pair",
          "[engine][hopf]") {
    // Two pairs: (l - 0.2) +- i (3 + 0.5 l), crossing at l = 0.2 with frequency 3.1, and a stable
    // one -0.58 +- 3.101i. One step from l = -0.6 to 1.0: the mean of the crossing pair's
    // frequencies at the step's ends (3.3) lies nearer the stable pair's than the crossing pair's
    // own at most of the step, so following "the pair nearest the mean frequency" locates a jump
    // from one pair to the other (near l = 0.202, real part 0.004) instead of the Hopf point,
    // which is what reported the F-15's spin_thrust_right and spin_yaw_vector_8p3 Hopf points as
    // NS-fit. Cubic terms make the Hopf point nondegenerate: l1 = -2/w = -0.6452 (Kuznetsov's
    // <q, q> = 1 scaling, as in the normal-form test).
    const auto p = checks::make_problem(4, [](const Vector& u, double l, Vector& f, engine::Matrix& fu, Vector& fl) {
        const double x = u[0], y = u[1], z = u[2], w = u[3], r2 = x * x + y * y;
        const double mu = l - 0.2, om = 3.0 + 0.5 * l, s = -0.58, om2 = 3.101;
        f.resize(4);
        f << mu * x - om * y - x * r2, om * x + mu * y - y * r2, s * z - om2 * w, om2 * z + s * w;
        fu = engine::Matrix::Zero(4, 4);
        fu(0, 0) = mu - (r2 + 2 * x * x), fu(0, 1) = -om - 2 * x * y;
        fu(1, 0) = om - 2 * x * y, fu(1, 1) = mu - (r2 + 2 * y * y);
        fu(2, 2) = s, fu(2, 3) = -om2, fu(3, 2) = om2, fu(3, 3) = s;
        fl.resize(4);
        fl << x - 0.5 * y, 0.5 * x + y, 0, 0;
    });
    engine::ContinuationSettings s;
    s.lambda_min = -1.0;
    s.lambda_max = 2.0;
    s.ds = 1.6;
    s.ds_max = 2.0;
    s.max_points = 2;  // the start and one step: the whole crossing inside it
    const auto b = engine::continue_branch(p, Vector::Zero(4), -0.6, s);
    REQUIRE(b.points.size() == 2);
    CHECK(b.points.back().lambda == Approx(1.0).margin(1e-12));
    const auto hbs = of_type(b, PointType::HB);
    REQUIRE(hbs.size() == 1);
    CHECK(std::abs(hbs[0].lambda - 0.2) <= 1e-10);
    CHECK(hbs[0].frequency == Approx(3.1).epsilon(1e-9));
    CHECK(hbs[0].lyapunov1 == Approx(-2.0 / 3.1).epsilon(1e-6));
    CHECK(of_type(b, PointType::NS_fit).empty());
    CHECK(b.warnings.empty());
}

TEST_CASE("Rossler's zero-Hopf point: LP and HB reported, l1 not defined", "[engine][hopf]") {
    const checks::Rossler r;
    const auto p = r.problem();
    engine::ContinuationSettings s;
    s.lambda_min = 0.0;
    s.lambda_max = 1.0;
    s.direction = -1;
    s.ds = 0.02;
    s.ds_max = 0.05;
    const auto b = engine::continue_branch(p, r.lower_equilibrium(1.0), 1.0, s);
    const auto lps = of_type(b, PointType::LP);
    const auto hbs = of_type(b, PointType::HB);
    REQUIRE(lps.size() == 1);
    REQUIRE(hbs.size() == 1);
    CHECK(lps[0].lambda == Approx(r.c_fold()).margin(kLocate));
    CHECK(hbs[0].lambda == Approx(r.c_fold()).margin(kLocate));
    CHECK(hbs[0].frequency == Approx(1.4).epsilon(1e-6));
    CHECK(std::isnan(hbs[0].lyapunov1));
    CHECK(hbs[0].note.find("zero-Hopf, the Jacobian is singular") != std::string::npos);
    CHECK(b.warnings.empty());
}
