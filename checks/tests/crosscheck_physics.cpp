// Check 4 of the model issue: physics the model must respect whatever its literals — mirror
// symmetry below the vortex-asymmetry onset, and the thrust terms' reductions and signs.
#include <catch2/catch.hpp>
#include <cmath>

#include "f15/model/fast_model.hpp"
#include "generated_families.hpp"
#include "reference_adapter.hpp"
#include "test_points.hpp"

using namespace f15;

namespace {

// Mirror image in the x-z plane: beta, p, r, phi, rudder, aileron, yaw vector change sign and
// the engines swap (so the thrust difference changes sign).
checks::ModelPoint mirror(const checks::ModelPoint& a) {
    checks::ModelPoint m = a;
    for (int i : {model::kBetaDeg, model::kRollRate, model::kYawRate, model::kPhiDeg}) m.u[i] = -a.u[i];
    for (int i : {model::kRudderDeg, model::kAileronDeg, model::kYawVectorDeg}) m.p[i] = -a.p[i];
    std::swap(m.p[model::kThrustLeftKlbf], m.p[model::kThrustRightKlbf]);
    return m;
}
// Parity of F(1..8) under the mirror: beta-dot, p-dot, r-dot and phi-dot are odd.
constexpr std::array<double, 8> kParity = {1, -1, -1, 1, -1, 1, -1, 1};

// Symmetry holds to rounding: a few ulps of the largest term (K14 CLM V^2 ~ 1e2).
constexpr double kSymmetryTolerance = 1e-12;

model::Coefficients fast_coefficients(const model::FastModel& m, const checks::ModelPoint& pt) {
    model::Coefficients c;
    m.rhs(pt.u, pt.p, &c);
    return c;
}

}  // namespace

TEST_CASE("mirror symmetry below alpha = 35 deg with the rudder neutral", "[crosscheck][physics]") {
    // Below 35 deg CYRB and CNRB are zero (their alpha guards are 35 and 40 deg).
    checks::PointSampler sampler(35);
    for (const char* name : {"mcdonnell_1990", "baumann_old_cmq"}) {
        const model::FastModel fast(model::variant_by_name(name));
        for (int k = 0; k < 2000; ++k) {
            auto pt = sampler.next();
            pt.u[model::kAlphaDeg] = sampler.uniform(-20, 34.99);
            pt.p[model::kRudderDeg] = 0.0;
            const auto mp = mirror(pt);
            const model::StateVector f = fast.rhs(pt.u, pt.p), fm = fast.rhs(mp.u, mp.p);
            const auto r = checks::reference_rhs(pt.u, pt.p, fast.variant());
            const auto rm = checks::reference_rhs(mp.u, mp.p, fast.variant());
            for (int i = 0; i < 8; ++i) {
                INFO(name << " F(" << i + 1 << ") at alpha " << pt.u[0]);
                CHECK(std::abs(fm[i] - kParity[i] * f[i]) <= kSymmetryTolerance * (1 + std::abs(f[i])));
                CHECK(std::abs(double(rm[i] - kParity[i] * r[i])) <= kSymmetryTolerance * (1 + std::abs(double(r[i]))));
            }
        }
    }
}

TEST_CASE("the asymmetric CYRB and CNRB terms are zero below 35 and 40 deg", "[crosscheck][physics]") {
    for (double alpha : {-20.0, 0.0, 20.0, 34.999}) {
        for (double beta : {-8.0, -2.0, 3.0, 9.0}) {
            CHECK(reference::CYRB<long double>(alpha / 57.29577951L, beta / 57.29577951L) == 0.0L);
        }
    }
    for (double alpha : {-20.0, 20.0, 35.0, 39.999}) {
        for (double beta : {-8.0, -2.0, 3.0, 9.0, 15.0}) {
            CHECK(reference::CNRB<long double>(alpha / 57.29577951L, beta / 57.29577951L) == 0.0L);
        }
    }
    // ... and not zero above, where they make the right yaw preferred (thesis M2).
    CHECK(reference::CNRB<long double>(60 / 57.29577951L, 5 / 57.29577951L) > 0.03L);
}

TEST_CASE("with rudder and sideslip together the printed CNDRD breaks mirror symmetry, in Cn only",
          "[crosscheck][physics]") {
    // CNDRD multiplies the signed rudder but carries terms odd in SIGNED beta (RBETA, RAL*RBETA,
    // RBETA*DELESR, RBETA*RARUD, RBETA^3, ...), so Cn(-beta, -rudder) != -Cn(beta, rudder). This is
    // the listing as printed (spec A-34 area, section 6): the suite keeps it and measures it here.
    const model::FastModel fast;
    const double* E = fast.expanded_literals().data();
    checks::PointSampler sampler(36);
    for (int k = 0; k < 500; ++k) {
        auto pt = sampler.next();
        pt.u[model::kAlphaDeg] = sampler.uniform(-20, 34.99);
        const auto mp = mirror(pt);
        const auto cf = fast_coefficients(fast, pt), cm = fast_coefficients(fast, mp);
        const double tol = kSymmetryTolerance;
        CHECK(std::abs(cm.CX - cf.CX) <= tol);
        CHECK(std::abs(cm.CY + cf.CY) <= tol);
        CHECK(std::abs(cm.CZ - cf.CZ) <= tol);
        CHECK(std::abs(cm.CLM + cf.CLM) <= tol);
        CHECK(std::abs(cm.CMM - cf.CMM) <= tol);
        // The whole Cn asymmetry is CNDRD's odd-in-beta part times the rudder and DRFLX3.
        const double RAL = pt.u[0] / 57.29577951, RBETA = pt.u[1] / 57.29577951;
        const double RARUD = std::abs(pt.p[1]) / 57.29577951, DELESR = pt.p[0] / 57.29577951;
        const double odd = model::generated::CNDRD(E, RAL, -RBETA, RARUD, DELESR) -
                           model::generated::CNDRD(E, RAL, RBETA, RARUD, DELESR);
        const double expected = -pt.p[1] * 0.89 * odd;
        CHECK(std::abs((cm.CNM + cf.CNM) - expected) <= tol);
    }
}

TEST_CASE("equal engines without vectoring reduce the thrust to Baumann's two terms", "[crosscheck][physics]") {
    // CX += T/(qbar S), CMM += T (0.25/12)/(qbar S cbar), nothing else (spec section 10).
    const model::FastModel fast;
    checks::PointSampler sampler(10);
    for (int k = 0; k < 200; ++k) {
        auto pt = sampler.next();
        pt.p[model::kPitchVectorDeg] = pt.p[model::kYawVectorDeg] = 0.0;
        const double half = sampler.uniform(0, 30);
        pt.p[model::kThrustLeftKlbf] = pt.p[model::kThrustRightKlbf] = half;
        auto idle = pt;
        idle.p[model::kThrustLeftKlbf] = idle.p[model::kThrustRightKlbf] = 0.0;
        const double V = pt.u[model::kSpeedKfps] * 1000.0;
        const double qbar_s = 0.5 * 0.0012673 * V * V * 608.0;
        const double T = 2.0 * half * 1000.0;
        const auto c = fast_coefficients(fast, pt), c0 = fast_coefficients(fast, idle);
        reference::Coefficients<long double> r, r0;
        checks::reference_rhs(pt.u, pt.p, fast.variant(), &r);
        checks::reference_rhs(idle.u, idle.p, fast.variant(), &r0);
        const double cx = T / qbar_s, cm = T * (0.25 / 12.0) / (qbar_s * 15.94);
        constexpr double tol = 1e-13;  // rounding of coefficients of order 1
        CHECK(std::abs((c.CX - c0.CX) - cx) <= tol * (1 + cx));
        CHECK(std::abs((c.CMM - c0.CMM) - cm) <= tol);
        CHECK(std::abs(double(r.CX - r0.CX) - cx) <= tol * (1 + cx));
        CHECK(std::abs(double(r.CMM - r0.CMM) - cm) <= tol);
        for (double d : {c.CY - c0.CY, c.CZ - c0.CZ, c.CLM - c0.CLM, c.CNM - c0.CNM,
                         double(r.CY - r0.CY), double(r.CZ - r0.CZ), double(r.CLM - r0.CLM), double(r.CNM - r0.CNM)}) {
            CHECK(std::abs(d) <= tol);
        }
    }
}

TEST_CASE("thrust asymmetry and vectoring turn the aircraft the way the spec's signs say", "[crosscheck][physics]") {
    const model::FastModel fast;
    auto pt = checks::table_one_spin();
    auto with = [&](double left, double right, double pitch_vec, double yaw_vec) {
        auto q = pt;
        q.p[model::kThrustLeftKlbf] = left;
        q.p[model::kThrustRightKlbf] = right;
        q.p[model::kPitchVectorDeg] = pitch_vec;
        q.p[model::kYawVectorDeg] = yaw_vec;
        return fast_coefficients(fast, q);
    };
    const auto base = with(0, 0, 0, 0);
    const double V = pt.u[model::kSpeedKfps] * 1000.0, qbar_s = 0.5 * 0.0012673 * V * V * 608.0;
    // Left engine alone: nose right (+Cn), by T * (25.5/12) / (b qbar S); no roll without vectoring.
    const auto left = with(10, 0, 0, 0), right = with(0, 10, 0, 0);
    CHECK(left.CNM - base.CNM == Approx(10000.0 * (25.5 / 12.0) / (42.8 * qbar_s)).epsilon(1e-12));
    CHECK(right.CNM - base.CNM == Approx(-10000.0 * (25.5 / 12.0) / (42.8 * qbar_s)).epsilon(1e-12));
    CHECK(std::abs(left.CLM - base.CLM) < 1e-15);
    // Pitch vector + (exhaust up): nose up; yaw vector + (exhaust left): nose left.
    CHECK(with(4.15, 4.15, 10, 0).CMM > with(4.15, 4.15, 0, 0).CMM);
    CHECK(with(4.15, 4.15, 0, 10).CNM < with(4.15, 4.15, 0, 0).CNM);
    // Pitch vector with one engine: roll towards the engine's side (CLMT = (CZS - CZP) y / b).
    CHECK(with(0, 10, 10, 0).CLM > with(0, 10, 0, 0).CLM);
}

TEST_CASE("total-thrust input splits PAR(8) about the engine difference (AUTO's ICP = 8)", "[crosscheck][physics]") {
    model::ModelVariant total = model::variant_by_name("mcdonnell_1990");
    total.thrust = model::ThrustInput::total_thrust;
    const model::FastModel per_engine, by_total(total);
    checks::PointSampler sampler(8);
    for (int k = 0; k < 200; ++k) {
        auto pt = sampler.next();
        auto split = pt;
        const double diff = pt.p[model::kThrustLeftKlbf] - pt.p[model::kThrustRightKlbf];
        split.p[model::kThrustLeftKlbf] = pt.p[model::kTotalThrustKlbf] / 2 + diff / 2;
        split.p[model::kThrustRightKlbf] = pt.p[model::kTotalThrustKlbf] / 2 - diff / 2;
        const model::StateVector a = by_total.rhs(pt.u, pt.p), b = per_engine.rhs(split.u, split.p);
        for (int i = 0; i < 8; ++i) CHECK(std::abs(a[i] - b[i]) <= 1e-12 * (1 + std::abs(b[i])));
    }
}
