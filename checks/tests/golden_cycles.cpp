// The F-15's cycle families (the periodic-orbit runs of checks/f15/runs, label `golden`): every family traced without
// failing, its accuracy (the trivial multiplier), its Floquet multipliers against the monodromy
// matrix from integrating the variational equations, and its consistency with the equilibrium
// runs it starts from and ends on.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "f15/aircraft/equilibrium_problem.hpp"
#include "f15/engine/floquet.hpp"
#include "f15/golden/thesis_runs.hpp"

using f15::engine::CyclePointType;

namespace {

// Collocation of a right-hand side with kinks (|beta| terms, alpha breakpoints) converges only
// at first to second order where an orbit crosses one: the trivial multiplier's error measured
// at NTST 20/40/80/160 on the wing-rock family was worst 0.20/0.062/0.014/0.0049, median
// 0.024/0.0034/0.00042/0.000049. At NTST 40 the bounds below leave a factor of two over that.
constexpr double kWorstTrivial = 0.13;
constexpr double kMedianTrivial = 0.007;

double nontrivial_largest(const f15::engine::CycleStability& c) {
    double m = 0.0;
    for (int i = 0; i < static_cast<int>(c.multipliers.size()); ++i)
        if (i != c.trivial) m = std::max(m, std::abs(c.multipliers[i]));
    return m;
}

}  // namespace

TEST_CASE("every cycle family of the thesis's Hopf points is traced without failing, to the measured accuracy", "[golden][cycles]") {
    for (const auto& name : f15::golden::thesis_cycle_names()) {
        const auto& r = f15::golden::thesis_cycles(name);
        INFO(name << ": " << r.family.stop_reason);
        CHECK_FALSE(r.family.failed);
        CHECK(r.family.orbits.size() >= 10);
        std::vector<double> triv;
        for (const auto& o : r.family.orbits) triv.push_back(o.stability.trivial_error);
        std::sort(triv.begin(), triv.end());
        std::cout << "[cycles] " << name << ": " << r.family.orbits.size() << " orbits, trivial multiplier error median "
                  << triv[triv.size() / 2] << ", worst " << triv.back() << "; " << r.family.stop_reason << "\n";
        CHECK(triv.back() <= kWorstTrivial);
        CHECK(triv[triv.size() / 2] <= kMedianTrivial);
        // The first orbit lies on the side of the Hopf point the first Lyapunov coefficient
        // predicts (l1 < 0: where the equilibrium is unstable); where l1 is not defined (the
        // wing-rock Hopf point, on beta = 0) nothing is predicted.
        if (std::isfinite(r.hopf.lyapunov1)) CHECK(r.family.predicted_shift * r.family.first_shift > 0.0);
        else CHECK(r.family.predicted_shift == 0.0);
    }
}

TEST_CASE("F-15 Floquet multipliers from collocation agree with the variational equations", "[golden][cycles]") {
    // At the first, a middle and the last orbit of two families: the largest nontrivial
    // multiplier by condensation of the collocation system and by integrating the variational
    // equations (Dormand-Prince, tolerance 1e-10) from the orbit's first node. Both are limited
    // by the kinks the orbit crosses, each to about its own trivial multiplier's error: agreement
    // within 10 times the sum of the two (or 1e-6), measured below.
    for (const std::string name : {"wing_rock_cycles", "spin_cycles_lower"}) {
        const auto& r = f15::golden::thesis_cycles(name);
        const auto& eq = f15::golden::thesis_run(r.spec.start.run);
        const f15::aircraft::EquilibriumProblem problem(f15::model::FastModel(eq.spec.variant), eq.start_params, eq.spec.parameter);
        const auto& orbits = r.family.orbits;
        for (const std::size_t i : {std::size_t(0), orbits.size() / 2, orbits.size() - 1}) {
            const auto& o = orbits[i];
            const auto integrated = f15::engine::cycle_stability(
                f15::engine::monodromy_by_integration(problem, o.profile.nodes.col(0), o.period, o.lambda, 1e-10));
            const double a = nontrivial_largest(o.stability), b = nontrivial_largest(integrated);
            std::cout << "[cycles] " << name << " orbit " << i << " (parameter " << o.lambda << ", period " << o.period
                      << "): largest nontrivial |multiplier| " << a << " (collocation), " << b << " (integration); trivial error "
                      << o.stability.trivial_error << " / " << integrated.trivial_error << "\n";
            CHECK(std::abs(a - b) <= std::max(1e-6, 10.0 * (o.stability.trivial_error + integrated.trivial_error)) * std::max(1.0, b));
        }
    }
}

TEST_CASE("the cycles of the stable spin join its two Hopf points", "[golden][cycles]") {
    // Started from either Hopf point of spin_elevator, the family ends on the other one.
    const auto& lower = f15::golden::thesis_cycles("spin_cycles_lower");
    const auto& upper = f15::golden::thesis_cycles("spin_cycles_upper");
    const auto& end_lower = lower.family.special.back();
    const auto& end_upper = upper.family.special.back();
    REQUIRE(end_lower.type == CyclePointType::EP);
    REQUIRE(end_upper.type == CyclePointType::EP);
    // The end is the smallest orbit before the shape flips (at least a quarter of the first
    // orbit's size); near a Hopf point lambda moves like the amplitude squared, so it lies closer
    // to that Hopf point than the first orbit of the family started there (size ds).
    CHECK(std::abs(end_lower.orbit.lambda - upper.hopf.lambda) <= std::abs(upper.family.first_shift));
    CHECK(std::abs(end_upper.orbit.lambda - lower.hopf.lambda) <= std::abs(lower.family.first_shift));
    std::cout << "[cycles] spin families end " << end_lower.orbit.lambda - upper.hopf.lambda << " and "
              << end_upper.orbit.lambda - lower.hopf.lambda << " from the other Hopf point (first orbits "
              << upper.family.first_shift << ", " << lower.family.first_shift << " from theirs)\n";
    // And the folds of cycles between them are the same, found from both sides (each located
    // to 1e-7 in the parameter).
    std::vector<double> a, b;
    for (const auto& sp : lower.family.special)
        if (sp.type == CyclePointType::LPC) a.push_back(sp.orbit.lambda);
    for (const auto& sp : upper.family.special)
        if (sp.type == CyclePointType::LPC) b.push_back(sp.orbit.lambda);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i] == Approx(b[i]).margin(1e-5));
}
