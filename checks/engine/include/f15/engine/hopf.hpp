#pragma once
// The first Lyapunov coefficient at a Hopf point: its sign says whether the bifurcating cycles
// are stable (l1 < 0, supercritical) or unstable (l1 > 0, subcritical).
#include <string>

#include "f15/engine/problem.hpp"

namespace f15::engine {

// Kuznetsov, Elements of Applied Bifurcation Theory (3rd ed.), eq. (10.52): with A q = i w q,
// A^T p = -i w p, <q, q> = <p, q> = 1,
//   l1 = Re[ <p, C(q,q,conj q)> - 2 <p, B(q, A^-1 B(q, conj q))> + <p, B(conj q, (2iw - A)^-1 B(q,q))> ] / (2 w).
// B and C (second and third derivatives of f) are central differences of the exact Jacobian.
// The value scales with |q|^2; with <q, q> = 1 the normal form x' = l x - w y + s x r^2 gives
// l1 = 2 s / w. Only the sign is invariant; the value is comparable between runs of this suite.
double first_lyapunov_coefficient(const Problem& p, const Vector& u, double lambda, double omega);

// The same, computed twice: with the difference steps above and with steps twice as large. Where
// f is three times differentiable the two agree to truncation and rounding (about 1e-8 of the
// terms' size); where the Jacobian jumps within a step of u (the F-15's |beta| kinks: its
// symmetric branch lies on beta = 0, where the wing-rock Hopf point is) the differences measure
// the jump over the step and the value scales as 1/step: l1 is not defined there.
struct LyapunovEstimate {
    double value = 0.0;            // at the standard steps
    // The smallest modulus of the Jacobian's other eigenvalues (the pair +-iw left out) over w.
    // Below kZeroHopfConditioning a zero eigenvalue sits beside the pair (a zero-Hopf point, a
    // fold and a Hopf point together): the formula's A^-1 grows without bound there and l1 is
    // not defined. Eigenvalues, not singular values: a ratio of rates, so it does not depend on
    // the states' units (the F-15's mix degrees, rad/s and ft/s/1000).
    double conditioning = 1.0;
    double at_double_steps = 0.0;  // at steps twice as large
    double terms = 0.0;            // the size of the formula's terms, (|C| + 2|B s1| + |B s2|) / (2 w)
    double rounding = 0.0;         // a bound on the differences' rounding error, 1e3 eps |A| / h_C^2 / (2 w)
    // The two agree to 1e-3 of the terms' size, or to the rounding bound where the terms vanish
    // (at a GH point of a system without quadratic terms). Smooth points agree to about 1e-8 of
    // the terms; at a kink the value halves when the steps double.
    bool defined() const;
    bool zero_hopf() const;
    double value_if_defined() const;  // value, or NaN where not defined
    std::string why_undefined() const;  // the note for a point where l1 is not defined
};
// A located Hopf point next to a fold has its zero eigenvalue within the location's error:
// locating to 1e-10 in the parameter, where the parameter goes as the square of the distance to
// the fold, leaves an eigenvalue near 1e-5 (relative to w); the smallest ratio at the F-15's Hopf
// points is far above this bound (README, numerical choices).
inline constexpr double kZeroHopfConditioning = 1e-4;
// That ratio for the Jacobian A at a Hopf point of frequency omega.
double zero_hopf_ratio(const Matrix& A, double omega);
LyapunovEstimate first_lyapunov_coefficient_checked(const Problem& p, const Vector& u, double lambda, double omega);

}  // namespace f15::engine
