#pragma once
// The continuation driver: pseudo-arclength continuation written once, for every problem the
// engine continues (equilibria, periodic orbits, fold and Hopf curves; a user's own). The driver
// owns the loop: predictor, corrector call, step control, the tangent rule, the point budget,
// the domain edge, the parameter bounds, closed loops, and the location of special points
// inside a step (regula falsi, bisection). A problem owns what it continues: its unknowns, its
// corrector, its inner product, its test functions and what it records.
//
// A problem P is a class with
//   struct Point { Vector x; Vector t; ... };   // the unknowns (parameter included) and the unit
//                                               // tangent, plus whatever its tests need
//   std::optional<Point> step(const Point& base, double sigma, int* iterations) const;
//       the corrected point from the predictor base.x + sigma base.t, on the hyperplane through
//       it orthogonal to base.t, with its tangent oriented along base.t; empty on failure
//   double inner(const Vector& a, const Vector& b) const;     // the arclength's inner product
//   double parameter_distance(const Point& a, const Point& b) const;  // for the locate tolerance
//   double parameter_rate(const Point& p) const;  // d lambda / ds at p, NaN where not known
//   std::optional<std::string> outside_domain(const Point& p) const;  // why p is outside
//   std::optional<Bound> crossed_bound(const Point& p) const;         // a parameter bound passed
//   bool tangent_may_jump(const Point& a, const Point& b, double ds) const;  // exempt from the tangent rule
//   bool scan(const Driver<P>& d, const Point& a, const Point& b, double h);
//       the test functions between two accepted points and the special points they locate
//       (with d.locate, d.bisect, d.point_at); true when the run ends there (the problem has then
//       recorded the end)
//   void accept(Point& p);                       // record an accepted point (may adjust p)
//   int accepted() const;                        // how many are recorded
//   void end(const Point& p, const std::string& note, bool failed);  // record the end
//   std::optional<std::string> stop_after(const Point& a, const Point& b, double ds) const;
//       a stop of the problem's own after b was accepted (a period bound, say)
//   void stepped(int iterations);                // a step's corrector converged (for counts)
//   void after_step(Point& p);                   // after a step is taken (mesh adaptation)
//   std::string where(const Point& p) const;     // " at lambda = ...", for failure messages
//   static constexpr const char* kPointNoun;     // "points", "orbits" (the budget's message)
//   static constexpr const char* kClosedNote;    // nullptr: closed loops are not looked for
//   static constexpr const char* kDomainNote;    // prefix of the domain exit's note
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "f15/engine/problem.hpp"
#include "f15/engine/settings.hpp"

namespace f15::engine {

// A parameter bound crossed by a step: the component of x and the bound's value, and the end's note.
struct Bound {
    int index = 0;
    double value = 0.0;
    std::string note;
};

// Defaults for the hooks most problems do not need (derive from it).
template <class Point>
struct DriverDefaults {
    bool tangent_may_jump(const Point&, const Point&, double) const { return false; }
    std::optional<std::string> stop_after(const Point&, const Point&, double) const { return {}; }
    double parameter_rate(const Point&) const { return std::numeric_limits<double>::quiet_NaN(); }
    void stepped(int) {}
    void after_step(Point&) {}
    static constexpr const char* kPointNoun = "points";
    static constexpr const char* kClosedNote = nullptr;
    static constexpr const char* kDomainNote = "left the domain: ";
};

template <class P>
class Driver {
public:
    using Point = typename P::Point;

    Driver(P& problem, const ContinuationSettings& s) : p_(problem), s_(s) {}
    const ContinuationSettings& settings() const { return s_; }

    // Continues from the first point (already on the solution set, its tangent set) until a
    // stop rule fires; everything found is recorded by the problem.
    void run(Point first) {
        Point a = std::move(first);
        p_.accept(a);
        const Point start = a;
        double ds = s_.ds;
        // The far end of a step the tangent rule turned down but its midpoint rescued: taken next,
        // from the midpoint (rescue_turned_steps).
        std::optional<Point> far_end;
        while (true) {
            if (p_.accepted() >= s_.max_points) {
                p_.end(a, "point budget of " + std::to_string(s_.max_points) + " " + P::kPointNoun + " reached", false);
                return;
            }
            int iterations = 0;
            double h = ds;  // the step's length along a's tangent
            const bool rescued_end = far_end.has_value();
            std::optional<Point> b;
            if (rescued_end) {
                b = std::move(far_end);
                far_end.reset();
                h = p_.inner(b->x - a.x, a.t);
            } else {
                b = p_.step(a, ds, &iterations);
                bool turned = b && !tangent_kept(a, *b, ds);
                if (turned && s_.rescue_turned_steps) {
                    const Point turned_end = std::move(*b);
                    far_end = rescue(a, turned_end, ds, b, iterations);
                    ds *= 0.5, h = ds;  // where the midpoint failed or turned too, the halving below goes on from it
                    if (b) turned = false;
                }
                if (!b || turned) {
                    ds *= 0.5;
                    if (ds < s_.ds_min) {
                        std::ostringstream os;
                        os.precision(10);
                        os << "the corrector failed with the step size below its minimum " << s_.ds_min << p_.where(a);
                        p_.end(a, os.str(), true);
                        return;
                    }
                    continue;
                }
                p_.stepped(iterations);
            }
            if (const auto why = p_.outside_domain(*b)) {
                Point inside = a;
                const double e = edge_of_domain(a, h, inside);
                if (p_.scan(*this, a, inside, e)) return;
                p_.accept(inside);
                p_.end(inside, std::string(P::kDomainNote) + *why, false);
                return;
            }
            if (const auto bound = p_.crossed_bound(*b)) {
                Point e = locate(a, *b, h, [&](const Point& q) { return q.x[bound->index] - bound->value; });
                if (p_.scan(*this, a, e, p_.inner(e.x - a.x, a.t))) return;
                p_.accept(e);
                p_.end(e, bound->note, false);
                return;
            }
            if (p_.scan(*this, a, *b, h)) return;
            p_.accept(*b);
            if (const auto why = p_.stop_after(a, *b, h)) {
                p_.end(*b, *why, false);
                return;
            }
            // A closed branch (an isola, a loop through two branch points) is traced once.
            if (P::kClosedNote && p_.accepted() > 3 && (b->x - start.x).norm() <= 1.5 * ds && b->t.dot(start.t) > 0.0 &&
                (a.x - start.x).norm() > (b->x - start.x).norm()) {
                p_.end(*b, P::kClosedNote, false);
                return;
            }
            a = std::move(*b);
            if (!far_end && !rescued_end && iterations <= s_.fast_iterations) ds = std::min(ds * s_.ds_grow, s_.ds_max);
            // The far end is on the mesh the midpoint was computed on: the problem's after-step
            // work (a new mesh) waits until it is taken.
            if (!far_end) p_.after_step(a);
        }
    }

    // The corrected point at distance sigma along base's tangent.
    std::optional<Point> point_at(const Point& base, double sigma) const {
        int iterations = 0;
        return p_.step(base, sigma, &iterations);
    }

    // The zero of psi along the step base -> end (length h), where psi changes sign: regula
    // falsi with the Illinois modification, to the settings' location tolerance. Returns the end
    // of the last bracket with the smaller |psi| (or a point where psi is exactly 0).
    // With the settings' locate_secant (for a smooth psi) the next point is the secant's zero
    // through the two newest points where that lies inside the bracket (superlinear, where
    // regula falsi's stuck end makes it linear), and the newest point is returned as soon as
    // that secant puts the zero within the tolerances of it (zero_next_to): the secant's slope
    // is right to first order, and the zero's distance from a point where |psi| is that small
    // is known better than a bracket would know it.
    // first: the problem's own estimate of the zero, tried first where it lies inside (0, h).
    template <class Psi>
    Point locate(const Point& base, const Point& end, double h, const Psi& psi,
                 double first = std::numeric_limits<double>::quiet_NaN()) const {
        double a = 0.0, b = h, fa = psi(base), fb = psi(end);
        Point ea = base, eb = end;
        int side = 0;  // which end moved last: the other end's psi is halved when the same end moves twice
        // The newest point is the end last moved (b at first); the one before it, with its own psi.
        bool newest_is_b = true;
        Point previous = base;
        double s_new = h, f_new = fb, s_previous = 0.0, f_previous = fa;
        // Secant mode's safeguard (psi may still have a kink, as where a Gauss point crosses a
        // breakpoint of the model): a bisection after two points in a row that did not halve
        // the smallest |psi| met so far.
        double smallest = std::min(std::abs(fa), std::abs(fb));
        int slow = 0;
        for (int it = 0; it < s_.locate_max_iterations && !narrow(ea, eb, a, b); ++it) {
            double c = (fa * b - fb * a) / (fa - fb);
            if (s_.locate_secant && f_new != f_previous) {
                const double secant = s_new - f_new * (s_new - s_previous) / (f_new - f_previous);
                if (secant > a && secant < b) c = secant;
            }
            const bool bisect_now = (s_.locate_bisect_every > 0 && it % s_.locate_bisect_every == s_.locate_bisect_every - 1) ||
                                    (s_.locate_secant && slow >= 2);
            if (bisect_now) slow = 0;
            if (it == 0 && first > a && first < b) c = first;
            if (!(c > a && c < b) || bisect_now) c = 0.5 * (a + b);  // also catches a NaN or infinite c
            auto ec = point_at(base, c);
            bool illinois = true;
            if (!ec) {
                if (!s_.locate_bisect_on_failure) break;
                c = 0.5 * (a + b);
                ec = point_at(base, c);
                if (!ec) break;
                illinois = false;
            }
            const double fc = psi(*ec);
            if (fc == 0.0) return *ec;
            slow = std::abs(fc) > 0.5 * smallest ? slow + 1 : 0;
            smallest = std::min(smallest, std::abs(fc));
            previous = newest_is_b ? eb : ea;
            s_previous = s_new, f_previous = f_new;
            s_new = c, f_new = fc;
            newest_is_b = (fc < 0) != (fa < 0);
            if (!newest_is_b) {
                a = c, fa = fc, ea = std::move(*ec);
                if (illinois && side == -1) fb /= 2;
                if (illinois) side = -1;
            } else {
                b = c, fb = fc, eb = std::move(*ec);
                if (illinois && side == +1) fa /= 2;
                if (illinois) side = +1;
            }
            const Point& newest = newest_is_b ? eb : ea;
            if (s_.locate_secant && zero_next_to(newest, previous, s_new, s_previous, f_new, f_previous)) return newest;
        }
        return std::abs(fa) < std::abs(fb) ? ea : eb;
    }

    // Bisection of the step base -> end (length h) on a two-sided predicate: on_base_side(q) is
    // true for base and false for end. Halves while done(lo, hi, s_lo, s_hi) is false, at most
    // max_iterations times; a point where the corrector fails counts as on end's side when
    // failure_is_far, and stops the bisection otherwise. Returns the bracket's ends.
    struct Bracket {
        Point near, far;
        double s_near = 0.0, s_far = 0.0;
    };
    template <class Side, class Done>
    Bracket bisect(const Point& base, const Point& end, double h, const Side& on_base_side, const Done& done,
                   int max_iterations, bool failure_is_far = false) const {
        Bracket br{base, end, 0.0, h};
        for (int it = 0; it < max_iterations && !done(br); ++it) {
            const double c = 0.5 * (br.s_near + br.s_far);
            auto ec = point_at(base, c);
            if (!ec && !failure_is_far) break;
            if (ec && on_base_side(*ec)) {
                br.s_near = c;
                br.near = std::move(*ec);
            } else {
                br.s_far = c;
                if (ec) br.far = std::move(*ec);
            }
        }
        return br;
    }

private:
    P& p_;
    const ContinuationSettings& s_;

    // The tangent rule: the step a -> b (length ds) did not turn the tangent too far.
    bool tangent_kept(const Point& a, const Point& b, double ds) const {
        return !(p_.inner(b.t, a.t) < s_.min_tangent_cosine) || p_.tangent_may_jump(a, b, ds);
    }

    // A step a -> b (length ds) turned the tangent too far: the point m halfway is corrected, the
    // step the halving would take next. Where the two half steps a -> m -> b each keep the
    // tangent rule and b lies ahead of m, the step is taken as those two (b was corrected from
    // a's predictor and is a point of the curve as much as m is): returns b, m in `mid` with
    // its iterations. Where only a -> m keeps it, m is the step (nothing returned, m in `mid`);
    // otherwise `mid` is left empty.
    std::optional<Point> rescue(const Point& a, const Point& b, double ds, std::optional<Point>& mid, int& iterations) const {
        int it = 0;
        mid = p_.step(a, 0.5 * ds, &it);
        if (!mid || !tangent_kept(a, *mid, 0.5 * ds)) {
            mid.reset();
            return std::nullopt;
        }
        const bool both = tangent_kept(*mid, b, 0.5 * ds) && p_.inner(b.x - mid->x, mid->t) > 0.0;
        if (both) p_.stepped(iterations);  // b's own corrector
        iterations = it;
        return both ? std::optional<Point>(b) : std::nullopt;
    }

    bool narrow(const Point& ea, const Point& eb, double a, double b) const {
        if (p_.parameter_distance(ea, eb) > s_.locate_tolerance) return false;
        if (std::isfinite(s_.locate_state_factor) &&
            !((eb.x - ea.x).template lpNorm<Eigen::Infinity>() <= s_.locate_state_factor * s_.locate_tolerance))
            return false;
        if (std::isfinite(s_.locate_step_factor) && !(std::abs(b - a) <= s_.locate_step_factor * s_.locate_tolerance))
            return false;
        return true;
    }

    // The secant through the newest point and the one before it (at arclengths s_new, s_other,
    // with their psi) puts the zero within the tolerances of the newest: its distance along the
    // step, and the parameter's and the state's distances.
    bool zero_next_to(const Point& e_new, const Point& e_other, double s_new, double s_other, double psi_new,
                      double psi_other) const {
        if (!(psi_new != psi_other)) return false;
        const double fraction = std::abs(psi_new / (psi_new - psi_other));  // of the bracket, from e_new
        if (!(fraction <= 0.5)) return false;
        const double step = fraction * std::abs(s_other - s_new);
        // The parameter's distance: to second order from its rates along the curve where the
        // problem gives them (at a fold the first-order term vanishes), else scaled from the
        // bracket's.
        const double rate = p_.parameter_rate(e_new), rate_other = p_.parameter_rate(e_other);
        const double parameter = std::isfinite(rate) && std::isfinite(rate_other)
                                     ? std::abs(rate) * step + 0.5 * std::abs((rate_other - rate) / (s_other - s_new)) * step * step
                                     : fraction * p_.parameter_distance(e_new, e_other);
        if (!(parameter <= s_.locate_tolerance)) return false;
        if (std::isfinite(s_.locate_state_factor) &&
            !(fraction * (e_other.x - e_new.x).template lpNorm<Eigen::Infinity>() <= s_.locate_state_factor * s_.locate_tolerance))
            return false;
        if (std::isfinite(s_.locate_step_factor) && !(step <= s_.locate_step_factor * s_.locate_tolerance)) return false;
        return true;
    }

    // The last point inside the domain on the step from a (length ds), by bisection; returns its
    // distance along the step.
    double edge_of_domain(const Point& a, double ds, Point& inside) const {
        const auto br = bisect(
            a, a, ds, [this](const Point& q) { return !p_.outside_domain(q); },
            [&](const Bracket& x) { return !(x.s_far - x.s_near > s_.domain_edge_tolerance * (1.0 + ds)); },
            s_.domain_edge_iterations, true);
        inside = br.near;
        return br.s_near;
    }
};

}  // namespace f15::engine
