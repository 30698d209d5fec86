#pragma once
// Regula falsi with the Illinois modification, the location of a special point inside an
// accepted continuation step: the zero of a test function psi along the step, between its start
// (distance 0) and its end (distance h), where psi changes sign. Shared by the one-parameter,
// periodic and two-parameter continuations, which differ only in what they pass:
// - point_at(c): the corrected point at distance c along the step (an optional; empty when the
//   corrector fails there);
// - converged(ea, eb, a, b): whether the bracket [a, b] with its end points is narrow enough.
// Returns the end point of the last bracket with the smaller |psi| (or a point with psi == 0).
#include <cmath>

namespace f15::engine::detail {

struct IllinoisOptions {
    int max_iterations = 60;
    int bisect_every = 0;            // a plain bisection every n-th iteration (0: never)
    bool bisect_on_failure = false;  // where the corrector fails, try the midpoint once before giving up
};

template <class Point, class PointAt, class Psi, class Converged>
Point illinois_locate(const Point& start, const Point& end, double h, const PointAt& point_at, const Psi& psi,
                      const Converged& converged, const IllinoisOptions& options) {
    double a = 0.0, b = h, fa = psi(start), fb = psi(end);
    Point ea = start, eb = end;
    int side = 0;  // which end moved last: the other end's psi is halved when the same end moves twice
    for (int it = 0; it < options.max_iterations && !converged(ea, eb, a, b); ++it) {
        double c = (fa * b - fb * a) / (fa - fb);
        const bool bisect_now = options.bisect_every > 0 && it % options.bisect_every == options.bisect_every - 1;
        if (!(c > a && c < b) || bisect_now) c = 0.5 * (a + b);  // also catches a NaN or infinite c
        const auto ec = point_at(c);
        if (!ec) {
            if (!options.bisect_on_failure) break;
            c = 0.5 * (a + b);
            const auto em = point_at(c);
            if (!em) break;
            const double fm = psi(*em);
            if ((fm < 0) == (fa < 0)) {
                a = c, fa = fm, ea = *em;
            } else {
                b = c, fb = fm, eb = *em;
            }
            continue;
        }
        const double fc = psi(*ec);
        if (fc == 0.0) return *ec;
        if ((fc < 0) == (fa < 0)) {
            a = c, fa = fc, ea = *ec;
            if (side == -1) fb /= 2;
            side = -1;
        } else {
            b = c, fb = fc, eb = *ec;
            if (side == +1) fa /= 2;
            side = +1;
        }
    }
    return std::abs(fa) < std::abs(fb) ? ea : eb;
}

}  // namespace f15::engine::detail
