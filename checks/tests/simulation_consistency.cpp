// The simulator against the analysis (label `simulation`): an equilibrium the analysis calls
// stable stays put; one it calls unstable departs with the growth rate and frequency of its
// critical eigenvalue pair; and the integrator tolerance used for the golden runs is set by a
// convergence study of the event times. The events mean what a flight-dynamics reader takes
// them to: a limit cycle is a sustained oscillation, and every step above alpha 90 deg (the
// fits extrapolated) is flagged.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "f15/aircraft/cycle_run.hpp"
#include "f15/aircraft/equilibrium_problem.hpp"
#include "f15/aircraft/settled_orbit.hpp"
#include "f15/aircraft/simulation.hpp"
#include "f15/engine/continuation.hpp"
#include "f15/model/domain.hpp"

using namespace f15;

namespace {

model::ParamVector spin_params(double elevator) {
    model::ParamVector p;
    p << elevator, 0, 0, 4.15, 4.15, 0, 0, 8.3;
    return p;
}

model::StateVector equilibrium(const model::StateVector& guess, const model::ParamVector& p) {
    const aircraft::EquilibriumProblem problem(model::FastModel{}, p, model::kElevatorDeg);
    return engine::solve_equilibrium(problem, guess, p[model::kElevatorDeg]);
}

aircraft::SimulationSpec free_flight(const model::StateVector& u, const model::ParamVector& p, double duration) {
    aircraft::SimulationSpec s;
    s.name = "free";
    s.start_state = u;
    s.start_params = p;
    s.duration = duration;
    s.output_step = 0.01;
    return s;
}

const model::StateVector kTableOneGuess =
    (model::StateVector() << 72.4384, -4.6754, 0.61204, -0.0875, 1.93209, -17.56, -2.593, 0.232923).finished();

}  // namespace

TEST_CASE("started on the stable Table I spin, the simulation stays there", "[simulation]") {
    const auto p = spin_params(-19.14);
    const auto u = equilibrium(kTableOneGuess, p);
    const auto r = aircraft::simulate(free_flight(u, p, 30.0));
    double worst = 0.0;
    for (const auto& x : r.x) worst = std::max(worst, (x - u).lpNorm<Eigen::Infinity>());
    std::cout << "[simulation] Table I spin held 30 s: largest departure " << worst << "\n";
    // The integrator's local tolerance is 1e-9; the equilibrium is stable, so errors do not grow.
    CHECK(worst < 1e-6);
    CHECK(r.completed);
}

TEST_CASE("started off the unstable spin at elevator 0, it departs with the predicted growth and frequency",
          "[simulation]") {
    const auto p = spin_params(0.0);
    const model::StateVector guess =
        (model::StateVector() << 64.2911, -6.7125, 0.76301, -0.09008, 1.59285, -25.5598, -3.2367, 0.238013).finished();
    const auto u = equilibrium(guess, p);
    const model::FastModel m;
    model::Jacobians jac;
    m.rhs_and_jacobians(u, p, jac);
    Eigen::EigenSolver<model::StateJacobian> es(jac.states);
    int k = 0;
    for (int i = 1; i < 8; ++i)
        if (es.eigenvalues()[i].real() > es.eigenvalues()[k].real()) k = i;
    const double sigma = es.eigenvalues()[k].real(), omega = std::abs(es.eigenvalues()[k].imag());
    REQUIRE(sigma > 0.0);
    // Perturb along the real part of the critical eigenvector only, small enough to stay linear
    // over the run (exp(sigma 30 s) = 25 times 1e-6 of the state).
    const model::StateVector mode = es.eigenvectors().col(k).real();
    auto spec = free_flight(u, p, 30.0);
    spec.perturbation = 1e-6 * mode / mode.lpNorm<Eigen::Infinity>();
    const auto r = aircraft::simulate(spec);
    // Maxima of the alpha deviation: their spacing is the period, their ratio the growth.
    std::vector<double> tmax, amax;
    for (std::size_t i = 1; i + 1 < r.x.size(); ++i) {
        const double a0 = r.x[i - 1][0] - u[0], a1 = r.x[i][0] - u[0], a2 = r.x[i + 1][0] - u[0];
        if (a1 > a0 && a1 >= a2 && a1 > 0) {
            // Parabola through the three samples: the maximum between grid points.
            const double d = a0 - 2 * a1 + a2;
            const double shift = d != 0 ? 0.5 * (a0 - a2) / d : 0.0;
            tmax.push_back(r.t[i] + shift * 0.01);
            amax.push_back(a1 - 0.25 * (a0 - a2) * shift);
        }
    }
    REQUIRE(tmax.size() >= 8);
    const std::size_t a = 2, b = tmax.size() - 2;  // skip the first maxima (other modes' transients)
    const double period = (tmax[b] - tmax[a]) / double(b - a);
    const double growth = std::log(amax[b] / amax[a]) / (tmax[b] - tmax[a]);
    std::cout << "[simulation] unstable spin at elevator 0: eigenvalue " << sigma << " +/- " << omega
              << "i; simulated growth " << growth << ", frequency " << 2 * M_PI / period << "\n";
    // The 1 %.
    CHECK(growth == Approx(sigma).epsilon(0.01));
    CHECK(2 * M_PI / period == Approx(omega).epsilon(0.01));
}

TEST_CASE("convergence study: event times stop moving as the tolerance is tightened", "[simulation]") {
    // The golden runs use 1e-9 (absolute and relative). Halving the tolerance step by step, the
    // recovery time of the anti-spin rudder scenario must settle well below the thesis's reading
    // precision of event times (2 s): here, to 1e-3 s between 1e-9 and 1e-11.
    const auto p = spin_params(-19.14);
    aircraft::SimulationSpec s;
    s.name = "convergence";
    s.start_state = kTableOneGuess;
    s.start_params = p;
    s.start_at_equilibrium = true;
    s.controls = {{0.0, {{model::kRudderDeg, 30.0}}}};
    s.duration = 20.0;
    s.output_step = 0.1;
    double previous = 0.0, at_1e9 = 0.0, at_1e11 = 0.0;
    std::cout << "[simulation] convergence of the anti-spin rudder recovery time\n  tolerance   recovery_s   steps   change_s\n";
    for (double tol = 1e-6; tol >= 0.99e-11; tol /= 10.0) {
        s.abs_tolerance = s.rel_tolerance = tol;
        const auto r = aircraft::simulate(s);
        const auto* e = aircraft::first_event(r, "recovery");
        REQUIRE(e != nullptr);
        std::printf("  %9.0e %12.6f %7ld %10.2e\n", tol, e->t, r.steps, previous ? e->t - previous : 0.0);
        if (std::abs(tol - 1e-9) < 1e-12) at_1e9 = e->t;
        if (std::abs(tol - 1e-11) < 1e-14) at_1e11 = e->t;
        previous = e->t;
    }
    CHECK(std::abs(at_1e9 - at_1e11) < 1e-3);
}

TEST_CASE("a simulation is deterministic: the same run twice gives identical histories", "[simulation]") {
    const auto p = spin_params(-19.14);
    aircraft::SimulationSpec s = free_flight(kTableOneGuess, p, 10.0);
    s.start_at_equilibrium = true;
    s.controls = {{0.0, {{model::kRudderDeg, 30.0}}}};
    const auto a = aircraft::simulate(s), b = aircraft::simulate(s);
    REQUIRE(a.x.size() == b.x.size());
    for (std::size_t i = 0; i < a.x.size(); ++i) CHECK((a.x[i].array() == b.x[i].array()).all());
}

namespace {
aircraft::SimulationSpec from_table_one(int param, double value, double duration) {
    aircraft::SimulationSpec s = free_flight(equilibrium(kTableOneGuess, spin_params(-19.14)), spin_params(-19.14), duration);
    s.output_step = 0.05;
    s.controls.push_back({0.0, {{param, value}}});
    return s;
}
}  // namespace

TEST_CASE("limit_cycle means a sustained oscillation: not fired by one that decays", "[simulation]") {
    // Off the stable Table I spin by 2 deg of alpha: the oscillation decays back to it.
    aircraft::SimulationSpec s = free_flight(equilibrium(kTableOneGuess, spin_params(-19.14)), spin_params(-19.14), 60.0);
    s.perturbation[model::kAlphaDeg] = 2.0;
    CHECK(aircraft::first_event(aircraft::simulate(s), "limit_cycle") == nullptr);
    // Nose-down pitch vectoring: a decaying oscillation to the new spin (it fired the old rule at 7.08 s).
    CHECK(aircraft::first_event(aircraft::simulate(from_table_one(model::kPitchVectorDeg, -20, 120)), "limit_cycle") == nullptr);
    // Anti-spin rudder: recovery, then wing rock that keeps its amplitude.
    const auto r = aircraft::simulate(from_table_one(model::kRudderDeg, 30, 60));
    const auto* lc = aircraft::first_event(r, "limit_cycle");
    REQUIRE(lc != nullptr);
    CHECK(lc->t > aircraft::first_event(r, "recovery")->t);
    CHECK(lc->state[model::kAlphaDeg] < 35);
}

TEST_CASE("past alpha 90 deg only when allowed, and every step there is flagged", "[simulation]") {
    aircraft::SimulationSpec s = from_table_one(model::kRudderDeg, -30, 60);
    const auto stopped = aircraft::simulate(s);
    REQUIRE(aircraft::first_event(stopped, "domain_exit") != nullptr);
    CHECK(aircraft::first_event(stopped, "extrapolation_start") == nullptr);
    CHECK(stopped.extrapolated_steps == 0);
    s.alpha_extrapolation_deg = 20;
    const auto r = aircraft::simulate(s);
    CHECK(aircraft::first_event(r, "domain_exit") == nullptr);
    CHECK(r.extrapolated_steps > 0);
    CHECK(r.extrapolated_time > 0);
    // Each output sample above 90 deg lies in an interval an extrapolation_start opens and an
    // extrapolation_end (or the end of the run) closes.
    std::vector<std::pair<double, double>> above;
    for (const auto& e : r.events) {
        if (e.type == "extrapolation_start") above.push_back({e.t, r.t.back()});
        if (e.type == "extrapolation_end") above.back().second = e.t;
    }
    REQUIRE_FALSE(above.empty());
    double total = 0;
    for (const auto& [a, b] : above) total += b - a;
    CHECK(std::abs(total - r.extrapolated_time) < 1e-9);
    for (std::size_t i = 0; i < r.t.size(); ++i) {
        if (r.x[i][model::kAlphaDeg] <= model::kAlphaMaxDeg) continue;
        bool inside = false;
        for (const auto& [a, b] : above) inside = inside || (r.t[i] >= a && r.t[i] <= b);
        CHECK(inside);
    }
    CHECK(r.alpha_max > 90);
    CHECK(r.alpha_max <= 110);
}

TEST_CASE("the wing rock a simulation settles on is a stable periodic orbit of the collocation, with its period and extent",
          "[simulation]") {
    // examples/wing_rock_from_simulation.json: the anti-spin rudder recovery's wing rock as the
    // start of a cycle family (start.type limit_cycle).
    auto spec = aircraft::read_cycle_run_file(std::string(F15_SOURCE_DIR) + "/examples/wing_rock_from_simulation.json");
    REQUIRE(spec.simulation);
    spec.settings.max_points = 2;  // the first orbit is what is checked
    const auto settled = aircraft::settled_orbit(aircraft::simulate(*spec.simulation), 200);
    const auto r = aircraft::run_cycles(spec);
    REQUIRE_FALSE(r.family.orbits.empty());
    const auto& first = r.family.orbits.front();
    // Corrected at the simulation's final rudder, then again after the mesh adapts to it: each
    // correction stops within newton_tolerance (1 + |x|_inf) = 1e-10 x 64 of its root (measured:
    // 2.5e-8 from the rudder set); 1e-6 deg is still far below any reading of the rudder.
    CHECK(std::abs(first.lambda - settled.params[model::kRudderDeg]) < 1e-6);
    CHECK(first.stability.unstable == 0);  // the simulation settled on it, so it attracts
    // The period the simulation's alpha maxima give (parabolas through grid points 0.05 s apart:
    // a few ms), and the extent of alpha over the last simulated cycle (the grid's 0.05 s misses
    // the extremes by at most |alpha''| dt^2 / 8, about 0.02 deg at 12.7 deg peak to trough and
    // a 2.6 s period).
    CHECK(std::abs(first.period - settled.period) < 0.01);
    double lo = 1e9, hi = -1e9;
    for (const auto& x : settled.samples) lo = std::min(lo, x[model::kAlphaDeg]), hi = std::max(hi, x[model::kAlphaDeg]);
    const auto& nodes = first.profile.nodes;
    CHECK(std::abs(nodes.row(model::kAlphaDeg).maxCoeff() - hi) < 0.05);
    CHECK(std::abs(nodes.row(model::kAlphaDeg).minCoeff() - lo) < 0.05);
    std::cout << "[simulation] settled wing rock: period " << settled.period << " s (collocation " << first.period << "), alpha "
              << lo << ".." << hi << " (collocation " << nodes.row(model::kAlphaDeg).minCoeff() << ".."
              << nodes.row(model::kAlphaDeg).maxCoeff() << ")\n";
}

TEST_CASE("a limit_cycle start from a simulation that settles on no limit cycle says so", "[simulation]") {
    auto spec = aircraft::read_cycle_run_file(std::string(F15_SOURCE_DIR) + "/examples/wing_rock_from_simulation.json");
    auto simulation = *spec.simulation;
    simulation.duration = 20.0;  // the limit_cycle event comes at 35.2 s
    spec.simulation = std::make_shared<const aircraft::SimulationSpec>(simulation);
    CHECK_THROWS_WITH(aircraft::run_cycles(spec), Catch::Contains("the simulation reports no limit cycle"));
}
