#pragma once
// The first Lyapunov coefficient at a Hopf point: its sign says whether the bifurcating cycles
// are stable (l1 < 0, supercritical) or unstable (l1 > 0, subcritical).
#include "f15/engine/problem.hpp"

namespace f15::engine {

// Kuznetsov, Elements of Applied Bifurcation Theory (3rd ed.), eq. (10.52): with A q = i w q,
// A^T p = -i w p, <q, q> = <p, q> = 1,
//   l1 = Re[ <p, C(q,q,conj q)> - 2 <p, B(q, A^-1 B(q, conj q))> + <p, B(conj q, (2iw - A)^-1 B(q,q))> ] / (2 w).
// B and C (second and third derivatives of f) are central differences of the exact Jacobian.
// The value scales with |q|^2; with <q, q> = 1 the normal form x' = l x - w y + s x r^2 gives
// l1 = 2 s / w. Only the sign is invariant; the value is comparable between runs of this suite.
double first_lyapunov_coefficient(const Problem& p, const Vector& u, double lambda, double omega);

}  // namespace f15::engine
