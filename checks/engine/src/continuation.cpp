// Pseudo-arclength continuation. The loop: predict along the tangent, correct with Newton on the
// bordered system, accept or halve the step; between every two accepted points, look for sign
// changes of the test functions and locate each special point by regula falsi along the step.
#include "f15/engine/continuation.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "f15/engine/hopf.hpp"
#include "f15/engine/branch_switching.hpp"
#include "f15/engine/driver.hpp"

namespace f15::engine {

const char* to_string(PointType t) {
    switch (t) {
        case PointType::LP: return "LP";
        case PointType::BP: return "BP";
        case PointType::HB: return "HB";
        case PointType::NS_fit: return "NS-fit";
        case PointType::EP: return "EP";
    }
    return "?";
}

namespace {

// A fold this close (relative) to a branch point is that branch point seen from a side branch:
// locating the fold to 1e-10 in lambda, where lambda ~ s^2, leaves ~1e-5 in arclength.
constexpr double kSameAsBranchPoint = 1e-4;

// Everything known at one point on the branch.
struct EquilibriumPoint {
    Vector x;  // (u, lambda)
    Vector t;  // unit tangent
    double det = 0.0;  // det [fu fl; t^T]: changes sign at a branch point, not at a fold
    Stability stab;
    bool complete = true;  // false where only part was computed (EquilibriumCurve::Partial)
    std::uint64_t piece = 0;
};

// The equilibrium problem for the driver: unknowns x = (u, lambda), f(u, lambda) = 0, the
// Euclidean inner product; its test functions are the fold (d lambda/ds), the branch point
// (det of the bordered Jacobian), the Hopf test and the breakpoints of the smooth pieces.
class EquilibriumCurve : public DriverDefaults<EquilibriumPoint> {
public:
    using Point = EquilibriumPoint;
    static constexpr const char* kClosedNote = "closed loop: the branch returned to its start";

    EquilibriumCurve(const Problem& p, const ContinuationSettings& s, const Vector* origin)
        : p_(p), s_(s), n_(p.dimension()) {
        if (origin) branch_points_.push_back(*origin);
    }

    Branch run(const Vector& u0, double lambda0, const Vector* initial_tangent);

    // The driver's hooks (driver.hpp).
    std::optional<Point> step(const Point& base, double sigma, int* iterations) const {
        const Vector pred = base.x + sigma * base.t;
        Vector x;
        const auto k = correct(x, pred, base.t);
        if (!k) return std::nullopt;
        *iterations = *k;
        return evaluate(x, base.t);
    }
    double inner(const Vector& a, const Vector& b) const { return a.dot(b); }
    double parameter_distance(const Point& a, const Point& b) const { return std::abs(lambda_of(b.x) - lambda_of(a.x)); }
    std::optional<std::string> outside_domain(const Point& q) const { return p_.outside_domain(u_of(q.x), lambda_of(q.x)); }
    std::optional<Bound> crossed_bound(const Point& q) const {
        const double lam = lambda_of(q.x);
        if (!(lam > s_.lambda_max || lam < s_.lambda_min)) return std::nullopt;
        return Bound{n_, lam > s_.lambda_max ? s_.lambda_max : s_.lambda_min, "parameter bound reached"};
    }
    // Across a breakpoint the tangent itself jumps; there a small step is let through.
    bool tangent_may_jump(const Point& a, const Point& b, double ds) const { return b.piece != a.piece && ds <= 1e-3 * s_.ds_max; }
    bool scan(const Driver<EquilibriumCurve>& d, const Point& A, const Point& B, double h) {
        scan_step(d, A, B, h, 0);
        return false;
    }
    void accept(const Point& e) {
        BranchPoint bp;
        bp.u = u_of(e.x);
        bp.lambda = lambda_of(e.x);
        bp.tangent = e.t;
        bp.arclength = branch_.points.empty() ? 0.0
                                              : branch_.points.back().arclength +
                                                    (e.x - (Vector(n_ + 1) << branch_.points.back().u, branch_.points.back().lambda).finished()).norm();
        bp.stability = e.stab;
        branch_.points.push_back(std::move(bp));
    }
    int accepted() const { return static_cast<int>(branch_.points.size()); }
    void end(const Point& e, const std::string& why, bool failed) {
        SpecialPoint sp = make_special(PointType::EP, e, e, e);
        sp.note = why;
        branch_.special.push_back(sp);
        branch_.stop_reason = why;
        branch_.failed = failed;
        branch_.closed_loop = why == kClosedNote;
    }
    std::string where(const Point& e) const {
        std::ostringstream os;
        os.precision(10);
        os << " at lambda = " << lambda_of(e.x);
        return os.str();
    }

private:
    const Problem& p_;
    const ContinuationSettings& s_;
    const int n_;
    Branch branch_;
    std::vector<Vector> branch_points_;  // (u, lambda) of the BPs met, and of the one we left from

    bool near_branch_point(const Vector& x) const {
        for (const auto& b : branch_points_) {
            if ((b - x).norm() <= kSameAsBranchPoint * (1.0 + x.norm())) return true;
        }
        return false;
    }

    Vector u_of(const Vector& x) const { return x.head(n_); }
    double lambda_of(const Vector& x) const { return x[n_]; }

    Matrix bordered(const Vector& x, const Vector& row, Vector* f_out = nullptr) const {
        Vector f, fl;
        Matrix fu;
        p_.jacobians(u_of(x), lambda_of(x), f, fu, fl);
        Matrix A(n_ + 1, n_ + 1);
        A.topLeftCorner(n_, n_) = fu;
        A.topRightCorner(n_, 1) = fl;
        A.row(n_) = row.transpose();
        if (f_out) *f_out = f;
        return A;
    }

    // Newton on [f; t.(x - x_pred)] = 0. Returns the iteration count, or nullopt on failure.
    std::optional<int> correct(Vector& x, const Vector& x_pred, const Vector& t) const {
        x = x_pred;
        for (int k = 1; k <= s_.newton_max_iterations; ++k) {
            Vector f;
            const Matrix A = bordered(x, t, &f);
            Vector r(n_ + 1);
            r.head(n_) = f;
            r[n_] = t.dot(x - x_pred);
            if (!r.allFinite()) return std::nullopt;
            const Vector dx = A.partialPivLu().solve(-r);
            if (!dx.allFinite()) return std::nullopt;
            x += dx;
            if (dx.lpNorm<Eigen::Infinity>() <= s_.newton_tolerance * (1.0 + x.lpNorm<Eigen::Infinity>())) {
                const Vector fx = p_.f(u_of(x), lambda_of(x));
                if (fx.allFinite() && fx.lpNorm<Eigen::Infinity>() <= s_.residual_tolerance) return k;
            }
        }
        return std::nullopt;
    }

    Point evaluate(const Vector& x, const Vector& t_ref) const {
        Point e;
        e.x = x;
        e.piece = p_.smooth_piece(u_of(x), lambda_of(x));
        if (partial_ == Partial::piece) {
            e.complete = false;
            return e;
        }
        Matrix A = bordered(x, t_ref);
        Vector rhs = Vector::Zero(n_ + 1);
        rhs[n_] = 1.0;
        e.t = A.partialPivLu().solve(rhs);
        e.t.normalize();
        if (e.t.dot(t_ref) < 0.0) e.t = -e.t;
        A.row(n_) = e.t.transpose();
        e.det = A.partialPivLu().determinant();
        if (partial_ == Partial::tangent) e.complete = false;
        else e.stab = stability_of(A.topLeftCorner(n_, n_));
        return e;
    }

    // While a bisection or a location reads only its iterates' piece (a breakpoint's), or their
    // tangent and determinant (a fold's, a branch point's), the rest is not computed: the
    // eigenvalues are half the cost of a point, and a breakpoint's bisection takes 40-60 points.
    // The point it returns is completed afterwards, to the bits of a point computed whole: the
    // same x and the same reference tangent (the bracket's base, from which every iterate was
    // corrected).
    enum class Partial { none, tangent, piece };
    mutable Partial partial_ = Partial::none;
    struct Computing {
        const EquilibriumCurve& c;
        Computing(const EquilibriumCurve& curve, Partial what) : c(curve) { c.partial_ = what; }
        ~Computing() { c.partial_ = Partial::none; }
    };
    Point completed(const Point& e, const Point& base) const {
        assert(partial_ == Partial::none);
        return e.complete ? e : evaluate(e.x, base.t);
    }

    SpecialPoint make_special(PointType type, const Point& e, const Point& before, const Point& after) const {
        SpecialPoint sp;
        sp.type = type;
        sp.u = u_of(e.x);
        sp.lambda = lambda_of(e.x);
        sp.eigenvalues = e.stab.eigenvalues;
        sp.after_point = static_cast<int>(branch_.points.size()) - 1;
        sp.unstable_before = before.stab.unstable;
        sp.unstable_after = after.stab.unstable;
        return sp;
    }

    using D = Driver<EquilibriumCurve>;
    bool add_hopf(const D& d, const Point& A, const Point& B, double h);  // true where an HB was added
    void add_branch_point(const D& d, const Point& A, const Point& B, double h);
    void scan_step(const D& d, const Point& A, const Point& B, double h, int depth);
};

// Sign-change tests between two points. Hopf: the Hopf test function (stability.hpp: the sign of
// the bialternate product's determinant) changes sign, or the number of unstable eigenvalues in
// complex pairs changes (two pairs crossing in one step leave the sign as it was; two unstable
// real eigenvalues turning complex change the count with nothing crossing). Where more than one
// thing may happen within the step, it is bisected until they happen in different sub-steps.
void EquilibriumCurve::scan_step(const D& d, const Point& A, const Point& B, double h, int depth) {
    const bool lp = (A.t[n_] > 0) != (B.t[n_] > 0);
    const bool bp = (A.det > 0) != (B.det > 0);
    const bool hopf_sign = (A.stab.hopf_test > 0) != (B.stab.hopf_test > 0);
    const bool hopf_count = A.stab.unstable_complex != B.stab.unstable_complex;
    const bool hb = hopf_sign || hopf_count;
    // More than one pair crossing within the step: each must be located on its own.
    const bool several_hopf = std::abs(A.stab.unstable_complex - B.stab.unstable_complex) > 2 || (hopf_count && !hopf_sign);
    const bool collision = A.stab.complex_count != B.stab.complex_count;
    const bool piece = A.piece != B.piece;
    const bool stability_changes = A.stab.unstable_beyond_noise() != B.stab.unstable_beyond_noise();
    if (!lp && !bp && !hb && !piece && !stability_changes) return;

    // Every breakpoint crossed is isolated (even when stability is the same on both ends of the
    // step: it may change inside a sliver between two nearby breakpoints, as at 45 deg).
    if (piece && depth < s_.max_refinement_depth + 40) {
        // Isolate the breakpoint: bisect on which piece the point lies in.
        const auto br = [&] {
            const Computing pieces(*this, Partial::piece);
            return d.bisect(
                A, B, h, [&](const Point& q) { return q.piece == A.piece; },
                [&](const D::Bracket& x) { return !(x.s_far - x.s_near > 1e-13 * (1.0 + h)); }, 60);
        }();
        const Point ea = completed(br.near, A), eb = completed(br.far, A);
        if (ea.piece == A.piece && eb.piece != A.piece) {
            if (ea.stab.unstable_beyond_noise() != eb.stab.unstable_beyond_noise()) {
                SpecialPoint sp = make_special(PointType::NS_fit, eb, ea, eb);
                sp.eigenvalues_before = ea.stab.eigenvalues;
                sp.eigenvalues_after = eb.stab.eigenvalues;
                sp.note = "stability changes across " + p_.describe_breakpoint(ea.piece, eb.piece) +
                          " (the Jacobian jumps there)";
                branch_.special.push_back(sp);
            }
            const double h1 = (ea.x - A.x).dot(A.t);
            const double h2 = (B.x - eb.x).dot(eb.t);
            if (h1 > 0) scan_step(d, A, ea, h1, depth + 1);
            if (h2 > 0) scan_step(d, eb, B, h2, depth + 1);
            return;
        }
    }
    const int kinds = int(lp) + int(bp) + int(hb);
    if ((kinds > 1 || (hb && collision) || several_hopf) && depth < s_.max_refinement_depth) {
        if (const auto M = d.point_at(A, 0.5 * h)) {
            scan_step(d, A, *M, 0.5 * h, depth + 1);
            scan_step(d, *M, B, (B.x - M->x).dot(M->t), depth + 1);
            return;
        }
    }
    if (bp) add_branch_point(d, A, B, h);
    if (lp) {
        const Point e = completed(
            [&] {
                const Computing tangents(*this, Partial::tangent);
                return d.locate(A, B, h, [this](const Point& q) { return q.t[n_]; });
            }(),
            A);
        // On the side branch of a pitchfork the branch point is also a turning point in lambda;
        // AUTO labels it BP only, and so does this.
        if (!near_branch_point(e.x)) branch_.special.push_back(make_special(PointType::LP, e, A, B));
    }
    bool hopf_found = false;
    if (hopf_sign) hopf_found = add_hopf(d, A, B, h);
    // Within a smooth piece stability changes only where an eigenvalue crosses the imaginary
    // axis: a real one at an LP or BP, a pair at an HB. Anything else is a defect of the tests.
    if (stability_changes && !lp && !bp && !hopf_found && !piece) {
        std::ostringstream os;
        os.precision(10);
        os << "stability changes from " << A.stab.unstable_beyond_noise() << " to " << B.stab.unstable_beyond_noise()
           << " unstable eigenvalues between lambda = " << lambda_of(A.x) << " and " << lambda_of(B.x)
           << " with no eigenvalue crossing the imaginary axis located and no breakpoint between";
        branch_.warnings.push_back(os.str());
    }
}

void EquilibriumCurve::add_branch_point(const D& d, const Point& A, const Point& B, double h) {
    const Point e = completed(
        [&] {
            const Computing determinants(*this, Partial::tangent);
            return d.locate(A, B, h, [](const Point& q) { return q.det; });
        }(),
        A);
    SpecialPoint sp = make_special(PointType::BP, e, A, B);
    sp.switch_direction = branch_switch_direction(p_, e.x, e.t);
    branch_points_.push_back(e.x);
    branch_.special.push_back(sp);
}

bool EquilibriumCurve::add_hopf(const D& d, const Point& A, const Point& B, double h) {
    // The Hopf test is continuous within a smooth piece, so its zero is located with no pairing
    // of eigenvalues across the step; the pair is identified afterwards, at the located point:
    // the smallest sum l_i + l_j there is 2 Re l of a pair on the imaginary axis (a Hopf point),
    // or l + (-l) of two real eigenvalues (a neutral saddle, which is no bifurcation).
    const Point e = d.locate(A, B, h, [](const Point& q) { return q.stab.hopf_test; });
    const SmallestSum sum = smallest_eigenvalue_sum(e.stab.eigenvalues);
    if (sum.i < 0 || !sum.complex_pair) return false;
    const std::complex<double> l = e.stab.eigenvalues[sum.i];
    const double frequency = std::abs(l.imag()), real_part = l.real();
    // Located Hopf points have |Re| below 1e-13 |Im|; 1e-6 leaves the locate tolerance room.
    if (!(std::abs(real_part) <= 1e-6 * frequency)) {
        std::ostringstream os;
        os.precision(10);
        os << "the Hopf test changes sign between lambda = " << lambda_of(A.x) << " and " << lambda_of(B.x)
           << " but the located point (lambda = " << lambda_of(e.x) << ") has no pair on the imaginary axis"
           << " (the nearest pair: " << real_part << " +- " << frequency << "i)";
        branch_.warnings.push_back(os.str());
        return false;
    }
    SpecialPoint sp = make_special(PointType::HB, e, A, B);
    sp.frequency = frequency;
    const LyapunovEstimate l1 = first_lyapunov_coefficient_checked(p_, u_of(e.x), lambda_of(e.x), sp.frequency);
    // Where not defined, not a number to compare or to classify by (NaN, and null in the JSON
    // outputs); the note says why: a kink of the Jacobian, or a zero eigenvalue beside the pair.
    sp.lyapunov1 = l1.value_if_defined();
    if (!l1.defined()) sp.note = l1.why_undefined();
    branch_.special.push_back(sp);
    return true;
}

Branch EquilibriumCurve::run(const Vector& u0, double lambda0, const Vector* initial_tangent) {
    Vector x0(n_ + 1);
    if (initial_tangent) {
        // Branch switching: correct onto the new branch in the hyperplane through the guess
        // orthogonal to the requested direction (a fixed-lambda Newton would fall back onto the
        // branch point, where the equilibrium is singular).
        Vector guess(n_ + 1);
        guess << u0, lambda0;
        if (!correct(x0, guess, initial_tangent->normalized())) {
            throw ConvergenceError("the corrector did not converge onto the switched branch");
        }
    } else {
        x0 << solve_equilibrium(p_, u0, lambda0, s_), lambda0;
    }
    if (auto why = p_.outside_domain(u_of(x0), lambda_of(x0))) {
        throw ConvergenceError("the start point is outside the domain: " + *why);
    }
    Vector t_ref;
    if (initial_tangent) {
        t_ref = initial_tangent->normalized();
    } else {
        t_ref = Vector::Zero(n_ + 1);
        t_ref[n_] = s_.direction >= 0 ? 1.0 : -1.0;
    }
    Driver<EquilibriumCurve>(*this, s_).run(evaluate(x0, t_ref));
    return std::move(branch_);
}

}  // namespace

Vector solve_equilibrium(const Problem& p, Vector u, double lambda, const ContinuationSettings& s) {
    const int max_iterations = 4 * s.newton_max_iterations;
    double last_step = std::numeric_limits<double>::infinity();
    double residual = std::numeric_limits<double>::infinity();
    for (int k = 0; k < max_iterations; ++k) {
        Vector f, fl;
        Matrix fu;
        p.jacobians(u, lambda, f, fu, fl);
        if (!f.allFinite()) break;
        residual = f.lpNorm<Eigen::Infinity>();
        // Converged: a small residual after a small step, or (at a singular equilibrium, where
        // Newton creeps) a residual far below the tolerance.
        if ((residual <= s.residual_tolerance && last_step <= s.newton_tolerance * (1.0 + u.lpNorm<Eigen::Infinity>())) ||
            residual <= 1e-6 * s.residual_tolerance) {
            return u;
        }
        const Vector du = fu.partialPivLu().solve(-f);
        if (!du.allFinite()) break;
        // Damped Newton: halve the step until the residual drops (far from the root only).
        double step = 1.0;
        Vector trial = u + du;
        for (int b = 0; b < 30; ++b) {
            const Vector ft = p.f(trial, lambda);
            if (ft.allFinite() && ft.lpNorm<Eigen::Infinity>() <= std::max((1.0 - 0.25 * step) * residual, s.residual_tolerance)) break;
            step *= 0.5;
            trial = u + step * du;
        }
        last_step = (trial - u).lpNorm<Eigen::Infinity>();
        u = trial;
    }
    std::ostringstream os;
    os.precision(6);
    os << "Newton did not converge to an equilibrium at lambda = " << lambda << " (|f|_inf = " << residual
       << " after " << max_iterations << " iterations)";
    throw ConvergenceError(os.str());
}

Branch continue_branch(const Problem& p, const Vector& u0, double lambda0, const ContinuationSettings& s,
                       const Vector* initial_tangent, const Vector* origin) {
    return EquilibriumCurve(p, s, origin).run(u0, lambda0, initial_tangent);
}

}  // namespace f15::engine
