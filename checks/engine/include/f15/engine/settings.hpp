#pragma once
// The settings of the continuation driver (driver.hpp), one type for every problem it continues:
// equilibria (continuation.hpp), periodic orbits (periodic_continuation.hpp, which adds the mesh)
// and fold and Hopf curves (two_parameter.hpp, which adds the second parameter's bounds). The
// defaults are those of equilibria; CycleSettings and CurveSettings set their own in their
// constructors.
#include <limits>

namespace f15::engine {

struct ContinuationSettings {
    // The continuation parameter's bounds (the first parameter of a two-parameter curve): the
    // run ends exactly on the one it crosses.
    double lambda_min = -1e300, lambda_max = 1e300;
    int direction = +1;  // sign of d(lambda)/ds at the start (two-parameter curves: of db/ds)

    // Step control.
    double ds = 0.05;        // initial arclength step
    double ds_min = 1e-7;    // below this after halvings the run stops and says so
    double ds_max = 1.0;
    double ds_grow = 1.3;    // growth after a corrector that converged fast
    int fast_iterations = 3; // "fast" means at most this many Newton iterations
    int max_points = 2000;   // point budget
    // The tangent rule: a step that turned the tangent to a cosine below this (about 25 deg) may
    // have jumped branches and is halved.
    double min_tangent_cosine = 0.9;
    // A step the tangent rule turns down is first tried as two half steps through its corrected
    // midpoint (driver.hpp: rescue); only where those do not keep the rule is it halved.
    bool rescue_turned_steps = false;

    // The corrector.
    int newton_max_iterations = 10;
    double newton_tolerance = 1e-10;   // on the correction, relative to 1 + |x|_inf
    double residual_tolerance = 1e-9;  // on the residual's inf norm at a converged point

    // Location of special points (regula falsi, Illinois) inside an accepted step: the bracket
    // is narrow enough when the parameter distance of its ends (|d lambda|, or |da| + |db| on a
    // curve) is at most locate_tolerance and, where the factors are finite, the ends' states
    // differ by at most locate_state_factor * locate_tolerance (inf norm) and the bracket is at
    // most locate_step_factor * locate_tolerance long in arclength.
    double locate_tolerance = 1e-10;
    double locate_state_factor = 1e3;
    double locate_step_factor = std::numeric_limits<double>::infinity();
    // For smooth test functions: secant steps through the two newest points, and the newest
    // point returned once their secant puts the zero within those tolerances of it (driver.hpp).
    bool locate_secant = false;
    int locate_max_iterations = 80;
    int locate_bisect_every = 0;           // a plain bisection every n-th iteration (0: never)
    bool locate_bisect_on_failure = true;  // where the corrector fails, try the midpoint once
    int max_refinement_depth = 8;          // bisections of a step to separate coincident events

    // The domain edge: the last point inside is found by bisection of the step to this
    // relative length, in at most this many halvings.
    double domain_edge_tolerance = 1e-12;
    int domain_edge_iterations = 50;
};

}  // namespace f15::engine
