#pragma once
// Pseudo-arclength continuation of periodic orbits in (orbit, period, parameter), started at a
// Hopf point: orthogonal collocation (collocation.hpp) with AUTO's integral phase condition,
// Newton (chord steps) on the whole system by condensation (condensed_solver.hpp), Floquet multipliers at every orbit (floquet.hpp),
// and the cycle bifurcations located along the family (AUTO's labels: LPC fold of cycles, PD
// period doubling, TR torus / Neimark-Sacker, BPC branch point of cycles, EP end point).
#include <limits>
#include <string>
#include <vector>

#include "f15/engine/collocation.hpp"
#include "f15/engine/floquet.hpp"
#include "f15/engine/problem.hpp"
#include "f15/engine/settings.hpp"

namespace f15::engine {

// The driver's settings (settings.hpp) with the collocation mesh and the family's own stops.
struct CycleSettings : ContinuationSettings {
    int ntst = 40;                // mesh intervals (AUTO's NTST)
    int ncol = 4;                 // collocation points per interval (NCOL)
    double period_max = 500.0;    // longer orbits: approach to a homoclinic orbit, stop
    int adapt_every = 3;          // re-distribute the mesh every this many orbits (AUTO IAD)

    CycleSettings() {
        ds = 0.05;                // first step: the amplitude of the first orbit (integral norm)
        ds_min = 1e-6;
        max_points = 400;
        newton_max_iterations = 12;
        newton_tolerance = 1e-9;     // on the correction, relative to 1 + |x|_inf
        residual_tolerance = 1e-8;   // on the collocation residual (inf norm)
        locate_tolerance = 1e-7;     // special points to this in the parameter
        locate_state_factor = std::numeric_limits<double>::infinity();
        locate_step_factor = 1e2;    // and to 1e-5 in arclength (special points: periodic_continuation.cpp)
        locate_max_iterations = 60;
        locate_secant = true;        // the test functions of cycles are smooth in the arclength
        // A sharp turn of a family (beside its folds) is taken as two half steps where it can be:
        // of 50 steps the tangent rule turned down on the 13 families, 28 were rescued so, and
        // 10 more gave the half step the halving would have computed again.
        rescue_turned_steps = true;
        locate_bisect_on_failure = false;
        // The last orbit inside the domain to 1e-7 of the step (its parameter well inside the
        // drift check's 1e-5; 1e-10 cost 40 bisections, a dozen more than this).
        domain_edge_tolerance = 1e-7;
        domain_edge_iterations = 30;
    }
};

enum class CyclePointType { LPC, PD, TR, BPC, EP };
const char* to_string(CyclePointType t);

struct Orbit {
    Profile profile;        // on [0, 1]; time is t * period
    double period = 0.0;
    double lambda = 0.0;
    CycleStability stability;
    double arclength = 0.0;
    double error_estimate = 0.0;  // collocation_error_estimate of the profile
};

struct CycleSpecialPoint {
    CyclePointType type;
    Orbit orbit;
    int after_point = 0;  // index of the orbit it follows
    int unstable_before = 0, unstable_after = 0;
    std::string note;
    // LPC, PD, TR, BPC: the tolerance in the parameter it was located to, and the discretisation
    // error of its parameter that tolerance is tied to (a hundredth of it, within
    // [CycleSettings::locate_tolerance, 1e-6]): the trivial multiplier's distance from 1 (the
    // family's measure of its discretisation error) over the rate at which the multiplier whose
    // crossing makes the point changes with the parameter. 0 for an EP.
    double location_tolerance = 0.0;
    double parameter_error = 0.0;
};

struct HopfStart {
    Vector u;               // the equilibrium at the Hopf point
    double lambda = 0.0;
    double omega = 0.0;     // frequency of the critical pair
    double lyapunov1 = 0.0; // first Lyapunov coefficient (first_lyapunov_coefficient's scaling); NaN: not defined
};

struct CycleFamily {
    std::vector<Orbit> orbits;
    std::vector<CycleSpecialPoint> special;
    std::string stop_reason;
    bool failed = false;
    // The start: the side the first Lyapunov coefficient predicts, and what the corrector found.
    double dRe_dlambda = 0.0;       // transversality at the Hopf point
    double predicted_shift = 0.0;   // lambda - lambda_HB of the first orbit from l1
    double first_shift = 0.0;       // the same after correction
    int newton_iterations = 0;      // over the whole family
    // The work: factorisations of the collocation system, and orbits corrected (the accepted
    // ones, the rejected steps' and those corrected only to locate a special point or an edge).
    int factorizations = 0;
    int corrected_orbits = 0;
};

// Cycles born at a Hopf point. Throws ConvergenceError when not even the first orbit converges.
CycleFamily continue_cycles_from_hopf(const Problem& p, const HopfStart& start, const CycleSettings& s);

// Cycles of twice the period born at a period doubling: the orbit pd (a located PD, say, on
// settings' ncol) traversed twice, left along its Floquet mode of the multiplier nearest -1
// (antiperiodic over one period, so periodic over two). The family is continued from there on
// s.ntst intervals in the direction away from the period-1 family. Throws ConvergenceError when
// the multiplier nearest -1 is not real and negative or the first orbit does not converge.
CycleFamily continue_cycles_from_period_doubling(const Problem& p, const Orbit& pd, const CycleSettings& s);

// Cycles of the other family through a branch point of cycles: bpc is one of family.special (a
// located BPC). The other family's direction is the null vector, orthogonal to the family's own
// tangent, of the collocation Jacobian bordered by that tangent (singular at the BPC, as for
// equilibria), found by inverse iteration on its factorisation; side +1 or -1 picks the
// direction (its largest component positive for +1). Continued on s.ntst intervals. Throws
// ConvergenceError when the first orbit does not converge.
CycleFamily continue_cycles_from_branch_point(const Problem& p, const CycleFamily& family, const CycleSpecialPoint& bpc,
                                              const CycleSettings& s, int side = +1);

// Cycles through a given orbit, e.g. a limit cycle a simulation settled on: samples[k] is the
// state at time k T / K over one period (K = samples.size() >= 4, equally spaced, the first not
// repeated at the end), at parameter lambda. The samples are interpolated (periodic cubic) onto
// the settings' mesh, corrected at that lambda, and the family continued with d lambda/ds of the
// sign of s.direction. Throws ConvergenceError when the corrector does not converge.
CycleFamily continue_cycles_from_orbit(const Problem& p, const std::vector<Vector>& samples, double period, double lambda,
                                       const CycleSettings& s);

// The L2 size of an orbit: sqrt of the integral of |u(t) - mean u|^2 over one period.
double orbit_size(const Profile& orbit, const CollocationScheme& s);

}  // namespace f15::engine
