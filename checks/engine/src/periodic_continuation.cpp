// Continuation of periodic orbits. The unknowns are the orbit's nodes (column-major, n per node),
// the period T and the parameter lambda; the equations are the collocation equations
//   sum_k L_k'(zeta_i) u_{j,k} - h_j T f(u(z_{j,i}), lambda) = 0,
// periodicity u(1) = u(0), the integral phase condition int <u, u_ref'> dt = 0 (u_ref the previous
// orbit) and the pseudo-arclength condition <t, x - x_pred> = 0 with the integral inner product.
// Newton uses the exact Jacobian of that system, solved by condensation of parameters
// (condensed_solver.hpp); the converged point's factorisation gives the next tangent, and its
// collocation blocks the Floquet multipliers.
#include "f15/engine/periodic_continuation.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

#include "f15/engine/condensed_solver.hpp"
#include "f15/engine/continuation.hpp"
#include "f15/engine/hopf.hpp"
#include "f15/engine/driver.hpp"

namespace f15::engine {

const char* to_string(CyclePointType t) {
    switch (t) {
        case CyclePointType::LPC: return "LPC";
        case CyclePointType::PD: return "PD";
        case CyclePointType::TR: return "TR";
        case CyclePointType::BPC: return "BPC";
        case CyclePointType::EP: return "EP";
    }
    return "?";
}

double orbit_size(const Profile& orbit, const CollocationScheme& s) {
    const Matrix g = values_at_gauss(orbit, s);
    const int N = orbit.intervals(), m = s.ncol();
    Vector mean = Vector::Zero(g.rows());
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < m; ++i) mean += orbit.h(j) * s.gauss_weight(i) * g.col(j * m + i);
    double sum = 0.0;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < m; ++i) sum += orbit.h(j) * s.gauss_weight(i) * (g.col(j * m + i) - mean).squaredNorm();
    return std::sqrt(sum);
}

namespace {

// One point of the family with what the tests need.
struct CyclePoint {
    Vector x;  // nodes, T, lambda
    Vector t;  // unit tangent in the integral inner product
    int det_sign = 0;  // of the extended Jacobian: changes at a BPC, not at an LPC
    double log_det = 0.0;  // log |det| of the extended Jacobian
    CycleStability stab;
    // The extended Jacobian's factorisation at this point and the mesh it is on: the corrector
    // of every step from here starts its chord iterations with it.
    std::shared_ptr<const CondensedSolver> lu;
    int mesh_version = -1;
};

// The periodic-orbit problem for the driver: unknowns x = (nodes, T, lambda), the collocation
// system, the integral inner product; its test functions are the fold (d lambda/ds), the branch
// point (the sign of the extended Jacobian's determinant), period doubling and torus (the
// multipliers) and the family's return to an equilibrium at a Hopf point.
class CycleFamilyProblem : public DriverDefaults<CyclePoint> {
public:
    using Point = CyclePoint;
    using D = Driver<CycleFamilyProblem>;
    static constexpr const char* kPointNoun = "orbits";
    static constexpr const char* kDomainNote = "an orbit left the domain: ";

    CycleFamilyProblem(const Problem& p, const CycleSettings& s)
        : p_(p), s_(s), cs_(s.ncol), n_(p.dimension()), N_(s.ntst), m_(s.ncol), nodes_(s.ntst * s.ncol + 1) {
        for (int j = 0; j <= N_; ++j) mesh_.push_back(double(j) / N_);
    }

    CycleFamily run(const HopfStart& start);
    CycleFamily run(const Orbit& period_doubling);
    CycleFamily run(const CycleFamily& family, const CycleSpecialPoint& bpc, int side);
    CycleFamily run(const std::vector<Vector>& samples, double period, double lambda);
    // Every start ends here: the first orbit corrected from the predictor on the hyperplane
    // orthogonal to t (phase relative to ref), the mesh adapted to it, then the driver.
    // born: the family starts at a Hopf point, its first orbit just born; other starts (PD, BPC,
    // a given orbit) begin at full size.
    CycleFamily continue_from(const Vector& predictor, const Vector& t, const Vector& ref, double start_lambda,
                              const char* failure, bool born = false) {
        const auto c0 = correct(predictor, t, ref);
        if (!c0) throw ConvergenceError(failure);
        family_.newton_iterations += c0->iterations;
        CyclePoint a = evaluate(*c0, t);
        family_.first_shift = a.x[iL()] - start_lambda;
        remesh(a);
        // The size below which an orbit counts as shrinking back to an equilibrium: a family born
        // at a Hopf point returning below its first orbit's size; from a full-size start, below a
        // twentieth of it (the wing-rock orbits a simulation settles on shrink to a Hopf point of
        // their own, where they end: measured on examples/wing_rock_from_simulation.json).
        size0_ = (born ? 1.0 : 0.05) * orbit_size(profile_of(a.x), cs_);
        // A chord corrector takes about two iterations more than Newton from the same predictor
        // (it converges linearly, at the rate its seed's distance sets): the driver's "converged
        // fast" (grow the step) allows that many more.
        ContinuationSettings ds = s_;
        ds.fast_iterations += kChordExtraIterations;
        D(*this, ds).run(std::move(a));
        family_.factorizations = factorizations_;
        family_.corrected_orbits = corrected_;
        return std::move(family_);
    }

    // The driver's hooks (driver.hpp).
    std::optional<Point> step(const Point& base, double sigma, int* iterations) const {
        const auto c = correct(base.x + sigma * base.t, base.t, base.x, base.mesh_version == mesh_version_ ? base.lu : nullptr);
        if (!c) return std::nullopt;
        *iterations = c->iterations;
        return evaluate(*c, base.t);
    }
    double inner(const Vector& a, const Vector& b) const {
        return integral_inner(profile_of(a), profile_of(b), cs_) + a[iT()] * b[iT()] + a[iL()] * b[iL()];
    }
    double parameter_distance(const Point& a, const Point& b) const { return std::abs(b.x[iL()] - a.x[iL()]); }
    double parameter_rate(const Point& a) const { return a.t[iL()]; }
    std::optional<std::string> outside_domain(const Point& q) const {
        for (int k = 0; k < nodes_; ++k)
            if (auto w = p_.outside_domain(q.x.segment(k * n_, n_), q.x[iL()])) return w;
        return std::nullopt;
    }
    std::optional<Bound> crossed_bound(const Point& q) const {
        const double lam = q.x[iL()];
        if (!(lam > s_.lambda_max || lam < s_.lambda_min)) return std::nullopt;
        return Bound{iL(), lam > s_.lambda_max ? s_.lambda_max : s_.lambda_min, "parameter bound reached"};
    }
    bool tangent_may_jump(const Point&, const Point&, double ds) const { return ds <= 4.0 * s_.ds_min; }
    bool scan(const D& d, const Point& a, const Point& b, double h);
    void accept(const Point& e) { push(e); }
    int accepted() const { return static_cast<int>(family_.orbits.size()); }
    std::optional<std::string> stop_after(const Point&, const Point& b, double) const {
        std::ostringstream os;
        if (b.x[iT()] > s_.period_max) {
            os << "the period " << b.x[iT()] << " exceeds the bound " << s_.period_max << " (approach to a homoclinic orbit)";
            return os.str();
        }
        if (family_.orbits.size() > 5 && orbit_size(profile_of(b.x), cs_) < 0.5 * size0_) {
            os.precision(8);
            os << "the orbits shrank back to an equilibrium (a Hopf point) near lambda = " << b.x[iL()];
            return os.str();
        }
        return std::nullopt;
    }
    void stepped(int iterations) { family_.newton_iterations += iterations; }
    void after_step(Point& a) {
        if (++since_remesh_ >= s_.adapt_every) {
            remesh(a, false);
            since_remesh_ = 0;
        }
    }
    std::string where(const Point& a) const {
        std::ostringstream os;
        os.precision(10);
        os << " at lambda = " << a.x[iL()] << ", period " << a.x[iT()];
        return os.str();
    }

private:
    const Problem& p_;
    const CycleSettings& s_;
    const CollocationScheme cs_;
    const int n_, N_, m_, nodes_;
    std::vector<double> mesh_;
    CycleFamily family_;

    int size() const { return n_ * nodes_ + 2; }
    int iT() const { return n_ * nodes_; }
    int iL() const { return n_ * nodes_ + 1; }
    Profile profile_of(const Vector& x) const {
        Profile pr;
        pr.mesh = mesh_;
        pr.nodes = Eigen::Map<const Matrix>(x.data(), n_, nodes_);
        return pr;
    }
    Vector pack(const Profile& pr, double T, double lambda) const {
        Vector x(size());
        Eigen::Map<Matrix>(x.data(), n_, nodes_) = pr.nodes;
        x[iT()] = T;
        x[iL()] = lambda;
        return x;
    }
    Vector normalized(const Vector& v) const { return v / std::sqrt(inner(v, v)); }

    // The linear functional x -> <t, x> as a row (the arclength row).
    Vector inner_row(const Vector& t) const {
        const Matrix W = integral_weights(mesh_, values_at_gauss(profile_of(t), cs_), cs_);
        Vector row(size());
        row.head(n_ * nodes_) = Eigen::Map<const Vector>(W.data(), n_ * nodes_);
        row[iT()] = t[iT()];
        row[iL()] = t[iL()];
        return row;
    }

    struct System {
        CollocationSystem col;  // r: the collocation and periodicity rows, then the phase and arclength rows
        Matrix border;          // the phase and arclength rows
        bool finite = true;
    };

    // Residual and Jacobian at x; phase_row and arc_row are the last two rows' coefficients.
    void assemble(const Vector& x, const Vector& phase_row, const Vector& arc_row, const Vector& x_pred,
                  System& sys) const {
        if (sys.col.r.size() != size()) sys.col.r.resize(size());
        assemble_collocation(p_, profile_of(x), x[iT()], x[iL()], cs_, sys.col);
        sys.col.r[iT()] = phase_row.dot(x);
        sys.col.r[iL()] = arc_row.dot(x - x_pred);
        sys.border.resize(2, size());
        sys.border.row(0) = phase_row.transpose();
        sys.border.row(1) = arc_row.transpose();
        sys.finite = sys.col.finite && std::isfinite(sys.col.r[iT()]) && std::isfinite(sys.col.r[iL()]);
    }

    struct Corrected {
        Vector x;
        int iterations = 0;
        System sys;
        std::shared_ptr<const CondensedSolver> lu;
    };

    // A chord step that shrank the residual (inf norm) to more than this of the one it was
    // computed from has the matrix refactorised at the iterate it led to.
    static constexpr double kChordContraction = 0.25;
    static constexpr int kChordExtraIterations = 2;

    // Newton on the collocation system in the hyperplane through x_pred orthogonal to t, with the
    // phase condition relative to the orbit ref (its time derivative at the Gauss points), as a
    // chord iteration: the steps are solved with the factorisation seed (the base point's, on
    // the same mesh) while every step shrinks the residual to at most kChordContraction of what
    // it was; where one does not (or with no seed) the matrix is factorised at the current
    // iterate. The converged point is factorised afresh, for its tangent and determinant sign
    // and as the next step's seed. A factorisation costs about three assemblies of the system.
    std::optional<Corrected> correct(const Vector& x_pred, const Vector& t, const Vector& ref,
                                     std::shared_ptr<const CondensedSolver> seed = nullptr) const {
        Corrected c;
        c.x = x_pred;
        const Matrix ref_deriv = derivatives_at_gauss(profile_of(ref), cs_);
        const Matrix W = integral_weights(mesh_, ref_deriv, cs_);
        Vector phase_row = Vector::Zero(size());
        phase_row.head(n_ * nodes_) = Eigen::Map<const Vector>(W.data(), n_ * nodes_);
        const Vector arc_row = inner_row(t);
        double last_step = INFINITY, residual = INFINITY, previous_residual = INFINITY;
        std::shared_ptr<const CondensedSolver> lu = std::move(seed);
        int steps_with_lu = 0;  // steps solved with lu so far
        bool seeded_last = lu != nullptr;  // lu is the seed (not factorised at an iterate here)
        ++corrected_;
        auto factorize = [&]() {
            ++factorizations_;
            std::shared_ptr<CondensedSolver> fresh = spare_solver();
            if (!fresh->factorize(c.sys.col.blocks, c.sys.col.globals, c.sys.border)) return false;
            lu = std::move(fresh);
            steps_with_lu = 0;
            seeded_last = false;
            return true;
        };
        Vector dx(size()), minus_r(size());
        for (int k = 0; k <= s_.newton_max_iterations; ++k) {
            assemble(c.x, phase_row, arc_row, x_pred, c.sys);
            if (!c.sys.finite) return std::nullopt;
            const bool converged = last_step <= s_.newton_tolerance * (1.0 + c.x.lpNorm<Eigen::Infinity>()) &&
                                   c.sys.col.collocation_residual <= s_.residual_tolerance;
            if (converged) {
                // While locating on the multipliers alone, the iterate's tangent and
                // determinant are not read: the last factorisation serves.
                if (multipliers_only_ && lu) {
                    c.iterations = k;
                    c.lu = lu;
                    return c;
                }
                // The last step was a chord step (its matrix not the previous iterate's own):
                // it converged linearly, so the iterate is only good to about the tolerance.
                // One Newton step with the converged point's factorisation squares that error
                // (as Newton's own last iterate), and the system is assembled there again (its
                // Jacobians at the Gauss points give the Floquet multipliers).
                const bool chord_last = steps_with_lu > 1 || seeded_last;
                if (!factorize()) return std::nullopt;
                if (chord_last) {
                    minus_r = -c.sys.col.r;
                    lu->solve_into(minus_r, dx);
                    if (!dx.allFinite()) return std::nullopt;
                    c.x += dx;
                    assemble(c.x, phase_row, arc_row, x_pred, c.sys);
                    if (!c.sys.finite) return std::nullopt;
                }
                c.iterations = k;
                c.lu = lu;
                return c;
            }
            if (k == s_.newton_max_iterations) break;
            // The last step (solved with lu) shrank the residual too little: refactorise here.
            previous_residual = residual;
            residual = c.sys.col.r.lpNorm<Eigen::Infinity>();
            const bool poor = steps_with_lu >= 1 && !(residual <= kChordContraction * previous_residual);
            if (!lu || poor) {
                if (!factorize()) return std::nullopt;
            }
            minus_r = -c.sys.col.r;
            lu->solve_into(minus_r, dx);
            if (!dx.allFinite()) return std::nullopt;
            c.x += dx;
            if (!(c.x[iT()] > 0.0)) return std::nullopt;
            ++steps_with_lu;
            last_step = dx.lpNorm<Eigen::Infinity>();
        }
        return std::nullopt;
    }

    CyclePoint evaluate(const Corrected& c, const Vector& t_ref) const {
        CyclePoint e;
        e.x = c.x;
        Vector rhs = Vector::Zero(size());
        rhs[iL()] = 1.0;
        e.t = normalized(c.lu->solve(rhs));
        if (inner(e.t, t_ref) < 0.0) e.t = -e.t;
        e.det_sign = c.lu->determinant_sign();
        e.log_det = c.lu->log_abs_determinant();
        e.stab = cycle_stability(monodromy_from_collocation(mesh_, c.sys.col.fu, c.x[iT()], cs_));
        e.lu = c.lu;
        e.mesh_version = mesh_version_;
        return e;
    }

    Orbit orbit_of(const CyclePoint& e) const {
        Orbit o;
        o.profile = profile_of(e.x);
        o.period = e.x[iT()];
        o.lambda = e.x[iL()];
        o.stability = e.stab;
        o.error_estimate = collocation_error_estimate(o.profile, cs_);
        return o;
    }

    void push(const CyclePoint& e) {
        Orbit o = orbit_of(e);
        if (!family_.orbits.empty()) {
            const Orbit& prev = family_.orbits.back();
            const Vector xp = pack(prev.profile.mesh == mesh_ ? prev.profile : interpolate(prev.profile, cs_, mesh_),
                                   prev.period, prev.lambda);
            const Vector d = e.x - xp;
            o.arclength = prev.arclength + std::sqrt(std::max(0.0, inner(d, d)));
        }
        family_.orbits.push_back(std::move(o));
    }

    CycleSpecialPoint special(CyclePointType type, const CyclePoint& e, const CyclePoint& A, const CyclePoint& B) const {
        CycleSpecialPoint sp;
        sp.type = type;
        sp.orbit = orbit_of(e);
        sp.after_point = static_cast<int>(family_.orbits.size()) - 1;
        sp.unstable_before = A.stab.unstable;
        sp.unstable_after = B.stab.unstable;
        return sp;
    }

    // The nontrivial multiplier that decides a test, by what it is near.
    static double pd_test(const CyclePoint& e) {
        double best = INFINITY, v = 0.0;
        for (int i = 0; i < static_cast<int>(e.stab.multipliers.size()); ++i) {
            const auto& mu = e.stab.multipliers[i];
            if (i == e.stab.trivial || mu.imag() != 0.0) continue;
            if (std::abs(mu.real() + 1.0) < best) { best = std::abs(mu.real() + 1.0); v = mu.real() + 1.0; }
        }
        return -v;  // > 0 once a real multiplier is below -1
    }
    static double tr_test(const CyclePoint& e) {
        double best = INFINITY, v = 0.0;
        for (int i = 0; i < static_cast<int>(e.stab.multipliers.size()); ++i) {
            const auto& mu = e.stab.multipliers[i];
            if (i == e.stab.trivial || mu.imag() == 0.0) continue;
            if (std::abs(std::abs(mu) - 1.0) < best) { best = std::abs(std::abs(mu) - 1.0); v = std::abs(mu) - 1.0; }
        }
        return v;
    }

    // The nontrivial real multiplier nearest +1, minus 1 (it passes 0 at an LPC and a BPC).
    static double one_test(const CyclePoint& e) {
        double best = INFINITY, v = 0.0;
        for (int i = 0; i < static_cast<int>(e.stab.multipliers.size()); ++i) {
            const auto& mu = e.stab.multipliers[i];
            if (i == e.stab.trivial || mu.imag() != 0.0) continue;
            if (std::abs(mu.real() - 1.0) < best) { best = std::abs(mu.real() - 1.0); v = mu.real() - 1.0; }
        }
        return v;
    }

    // The discretisation error of a special point's parameter between A and B, estimated from
    // the family's own measure of it, the trivial multiplier's distance from 1 (exactly 1 for
    // the exact orbit): the multiplier whose crossing makes the point (m, 0 there) is as far
    // off, which moves the crossing by that over |dm/dlambda| (from A to B).
    static double parameter_error(const CyclePoint& A, const CyclePoint& B, double mA, double mB) {
        const double eps = std::max(A.stab.trivial_error, B.stab.trivial_error);
        const double dl = std::abs(B.x[iL_of(B)] - A.x[iL_of(A)]), dm = std::abs(mB - mA);
        return dm > 0.0 ? eps * dl / dm : INFINITY;
    }
    static int iL_of(const CyclePoint& e) { return static_cast<int>(e.x.size()) - 1; }
    // The location tolerance in the parameter: a hundredth of that error, no finer than the
    // settings' locate_tolerance, and no coarser than kLocateToleranceMax (the drift check's
    // reproducibility of a located point, 1e-5, keeps its tenfold margin).
    static constexpr double kLocateToleranceMax = 1e-6;
    double location_tolerance(double error) const {
        return std::clamp(1e-2 * error, s_.locate_tolerance, std::max(s_.locate_tolerance, kLocateToleranceMax));
    }
    // The location's tolerance in arclength: a tenth of the drift check's floor on an orbit's
    // shape (period, extremes: 1e-3 relative), the tenfold margin the parameter keeps. It does
    // not shrink with the parameter's tolerance: at a fold the parameter is second order in the
    // arclength, and 1e2 times a 1e-7 parameter tolerance cost an orbit more at about half the
    // folds for an orbit's shape ten times finer than anything compares it.
    static constexpr double kLocateArclength = 1e-4;
    // The driver's location with that tolerance; first: an estimate of the zero to try first.
    template <class Psi>
    CyclePoint locate_to(const CyclePoint& A, const CyclePoint& B, double h, double tol, const Psi& psi,
                         double first = std::numeric_limits<double>::quiet_NaN()) {
        ContinuationSettings ls = s_;
        ls.locate_tolerance = tol;
        ls.locate_step_factor = kLocateArclength / tol;
        return D(*this, ls).locate(A, B, h, psi, first);
    }
    CycleSpecialPoint located(CyclePointType type, const CyclePoint& e, const CyclePoint& A, const CyclePoint& B, double tol,
                              double error) const {
        CycleSpecialPoint sp = special(type, e, A, B);
        sp.location_tolerance = tol;
        sp.parameter_error = error;
        return sp;
    }

    // A torus bifurcation may lie between A and B: the pairs outside the unit circle differ and so
    // does the number of multipliers outside it. Where only the pairs differ, two real
    // multipliers outside the circle met and left the real axis (or the reverse): no multiplier
    // crossed the circle there.
    static bool torus_possible(const CyclePoint& A, const CyclePoint& B) {
        return A.stab.complex_pairs_outside != B.stab.complex_pairs_outside && A.stab.unstable != B.stab.unstable;
    }

    static int real_nontrivial(const CyclePoint& e) {
        int count = 0;
        for (int i = 0; i < static_cast<int>(e.stab.multipliers.size()); ++i)
            if (i != e.stab.trivial && e.stab.multipliers[i].imag() == 0.0) ++count;
        return count;
    }

    // The integral of <u_a - mean u_a, u_b - mean u_b>: negative when the orbit's shape flipped
    // sign between a and b, which (the phase condition keeps the phase continuous) means the
    // amplitude went through zero: the step passed through an equilibrium, a Hopf point.
    double shape_correlation(const Vector& a, const Vector& b) const {
        Profile pa = profile_of(a), pb = profile_of(b);
        const Vector ma = pa.nodes.rowwise().mean(), mb = pb.nodes.rowwise().mean();
        pa.nodes.colwise() -= ma;
        pb.nodes.colwise() -= mb;
        return integral_inner(pa, pb, cs_);
    }

    // Set by scan when the family runs into a Hopf point (an orbit of zero amplitude).
    std::optional<CyclePoint> hopf_end_;
    double size0_ = 0.0;  // the size of an orbit just born at a Hopf point (continue_from)
    mutable int factorizations_ = 0, corrected_ = 0;  // the work, for CycleFamily
    int since_remesh_ = 0;
    int mesh_version_ = 0;  // incremented at every change of mesh_
    // Set while a location reads only the iterates' multipliers (PD, TR): their converged
    // orbits are not factorised again (their tangents and determinants, from the last
    // factorisation, are approximate and unused: the located orbit is recorded, not continued).
    mutable bool multipliers_only_ = false;
    // Solvers (their workspaces allocated once): one no point holds any more is reused.
    mutable std::vector<std::shared_ptr<CondensedSolver>> solvers_;
    std::shared_ptr<CondensedSolver> spare_solver() const {
        for (const auto& q : solvers_)
            if (q.use_count() == 1) return q;
        solvers_.push_back(std::make_shared<CondensedSolver>(n_, N_, m_));
        return solvers_.back();
    }

    // A branch point of cycles between A and B (their determinant signs differ). The test
    // function is the bordered one, g = -1 / <z, J^-1 z> with J the extended Jacobian and z its
    // near-null vector at B (inverse iteration on B's factorisation): g = det J / det [J z; z^T 0]
    // up to a constant sign, so it vanishes where det J does, linearly, and it is free of det J's
    // scale (the product of thousands of pivots, e^2069 on the F-15). Sampled at 41 orbits
    // across the F-15's BPC brackets, both g and det J (scaled by its value at A) are nearly
    // linear with one simple zero; their slopes change by a few per cent where a Gauss point
    // crosses one of the model's breakpoints (|beta| kinks). Located by the driver's regula
    // falsi. Where |g| is not small at the located point (a pole of g, where the bordered
    // determinant vanishes in the bracket instead), sign bisection of det J, as before, to the
    // same tolerance.
    CycleSpecialPoint locate_bpc(const D& d, const CyclePoint& A, const CyclePoint& B, double h) {
        const double err = parameter_error(A, B, one_test(A), one_test(B)), tol = location_tolerance(err);
        Vector z(size());
        for (int k = 0; k < size(); ++k) z[k] = 1.0 + 0.5 * std::sin(1.0 + k);
        for (int it = 0; it < 3; ++it) {
            z = B.lu->solve(z);
            z /= z.norm();
        }
        Vector y(size());
        const auto g = [&](const CyclePoint& q) {
            q.lu->solve_into(z, y);
            return -1.0 / z.dot(y);
        };
        // A whose mesh was re-distributed after it was accepted has no factorisation on this
        // mesh: corrected here once (the same orbit on the new mesh).
        std::optional<CyclePoint> A_here;
        if (!A.lu && z.allFinite()) A_here = d.point_at(A, 0.0);
        const CyclePoint& base = A_here ? *A_here : A;
        if (z.allFinite() && base.lu) {
            const double gA = g(base), gB = g(B);
            if (std::isfinite(gA) && std::isfinite(gB) && (gA > 0) != (gB > 0)) {
                const CyclePoint e = locate_to(base, B, h, tol, g);
                if (std::abs(g(e)) <= 1e-2 * std::min(std::abs(gA), std::abs(gB))) return located(CyclePointType::BPC, e, A, B, tol, err);
            }
        }
        const auto br = d.bisect(
            A, B, h, [&](const CyclePoint& q) { return q.det_sign == A.det_sign; },
            [&](const D::Bracket& x) { return !(std::abs(x.far.x[iL()] - x.near.x[iL()]) > tol); }, 50);
        return located(CyclePointType::BPC, br.far, A, B, tol, err);
    }

    // The fold's first estimate in a step A -> B (length h along A's tangent, d lambda/ds of
    // opposite signs at its ends): the extremum of the cubic Hermite interpolant of lambda(c),
    // c the distance along A's tangent, from the ends' parameters and their rates d lambda/dc
    // (t_lambda / <t, t_A>). It uses the parameters the secant of d lambda/ds ignores; measured
    // on the 13 families, it saves about one orbit a fold. Its derivative, a quadratic, has
    // one zero in (0, h) (its values at the ends have opposite signs), found by bisection; NaN
    // where they do not (B's tangent turned against A's: a step the tangent rule let through).
    double fold_estimate(const CyclePoint& A, const CyclePoint& B, double h) const {
        const double m0 = A.t[iL()], m1 = B.t[iL()] / inner(B.t, A.t), dy = (A.x[iL()] - B.x[iL()]) / h;
        if (!((m0 > 0.0) != (m1 > 0.0))) return std::numeric_limits<double>::quiet_NaN();
        // d lambda/dc at u = c/h: q2 u^2 + q1 u + m0, which is m0 at u = 0 and m1 at u = 1.
        const double q2 = 6.0 * dy + 3.0 * m0 + 3.0 * m1, q1 = -6.0 * dy - 4.0 * m0 - 2.0 * m1;
        double lo = 0.0, hi = 1.0;
        for (int i = 0; i < 60; ++i) {
            const double u = 0.5 * (lo + hi);
            (((q2 * u + q1) * u + m0 > 0.0) == (m0 > 0.0) ? lo : hi) = u;
        }
        return 0.5 * (lo + hi) * h;
    }

    void scan_step(const D& d, const CyclePoint& A, const CyclePoint& B, double h, int depth = 0) {
        // When a complex pair turns real (or back) inside a step that also has a PD or TR, the
        // test functions are not continuous across it: split the step until the two are apart.
        const bool pd = (A.stab.real_below_minus_one % 2) != (B.stab.real_below_minus_one % 2);
        const bool tr = torus_possible(A, B);
        if ((pd || tr) && real_nontrivial(A) != real_nontrivial(B) && depth < 10) {
            if (const auto M = d.point_at(A, 0.5 * h)) {
                scan_step(d, A, *M, 0.5 * h, depth + 1);
                scan_step(d, *M, B, inner(B.x - M->x, M->t), depth + 1);
                return;
            }
        }
        if ((A.t[iL()] > 0) != (B.t[iL()] > 0)) {
            const double err = parameter_error(A, B, one_test(A), one_test(B)), tol = location_tolerance(err);
            const CyclePoint e = locate_to(A, B, h, tol, [this](const CyclePoint& q) { return q.t[iL()]; }, fold_estimate(A, B, h));
            // Through a Hopf point the amplitude changes sign and lambda ~ amplitude^2 turns: the
            // family has returned to an equilibrium there. That is its end, not a fold of cycles.
            if (orbit_size(profile_of(e.x), cs_) < 0.5 * size0_) {
                hopf_end_ = e;
                return;
            }
            family_.special.push_back(located(CyclePointType::LPC, e, A, B, tol, err));
        }
        // A branch point of cycles (a symmetry-breaking pitchfork of the wing-rock orbits, say):
        // the extended Jacobian's determinant changes sign (as for equilibria, not at a fold; a
        // multiplier test would also fire near folds, within the discretisation error).
        if (A.det_sign != B.det_sign) {
            family_.special.push_back(locate_bpc(d, A, B, h));
        }
        if (pd && real_nontrivial(A) > 0 && real_nontrivial(B) > 0) {
            const double err = parameter_error(A, B, pd_test(A), pd_test(B)), tol = location_tolerance(err);
            multipliers_only_ = true;
            const CyclePoint e = locate_to(A, B, h, tol, pd_test);
            multipliers_only_ = false;
            family_.special.push_back(located(CyclePointType::PD, e, A, B, tol, err));
        }
        if (tr && real_nontrivial(A) == real_nontrivial(B)) {
            const double err = parameter_error(A, B, tr_test(A), tr_test(B)), tol = location_tolerance(err);
            multipliers_only_ = true;
            const CyclePoint e = locate_to(A, B, h, tol, tr_test);
            multipliers_only_ = false;
            family_.special.push_back(located(CyclePointType::TR, e, A, B, tol, err));
        }
    }

public:
    void end(const CyclePoint& e, const std::string& why, bool failed) {
        CycleSpecialPoint sp = special(CyclePointType::EP, e, e, e);
        sp.note = why;
        family_.special.push_back(sp);
        family_.stop_reason = why;
        family_.failed = failed;
    }

private:

    // Re-distributes the mesh for the point e. corrected: e is corrected on the new mesh (and is
    // unchanged on failure), as the family's first orbit is; otherwise (every adapt_every orbits,
    // as AUTO does) e and its tangent are interpolated onto it and the next step's corrector
    // puts the next orbit on the new mesh (e keeps its tests' values, computed on the old mesh).
    void remesh(CyclePoint& e, bool corrected = true) {
        const std::vector<double> old_mesh = mesh_;
        const Profile pr = profile_of(e.x), tp = profile_of(e.t);
        const std::vector<double> new_mesh = adapted_mesh(pr, cs_);
        mesh_ = new_mesh;
        ++mesh_version_;
        const Vector x = pack(interpolate(pr, cs_, new_mesh), e.x[iT()], e.x[iL()]);
        const Vector t = normalized(pack(interpolate(tp, cs_, new_mesh), e.t[iT()], e.t[iL()]));
        if (!corrected) {
            e.x = x;
            e.t = t;
            e.lu = nullptr;
            return;
        }
        if (const auto c = correct(x, t, x)) {
            e = evaluate(*c, t);
        } else {
            mesh_ = old_mesh;
            --mesh_version_;
        }
    }
};

// Between two accepted orbits. Where the orbit's shape flips sign the step went through an
// equilibrium, a Hopf point: bisect for where it flips (the amplitude is ~0 there), look for
// special points up to it, and end the family on it.
bool CycleFamilyProblem::scan(const D& d, const Point& a, const Point& b, double h) {
    if (family_.orbits.size() > 2 && shape_correlation(a.x, b.x) < 0.0) {
        // Near zero amplitude Newton may fail, or slide onto the equilibrium itself (a constant
        // function solves the collocation equations for any period): both count as past the
        // flip, so the bisection closes in on the smallest true orbit.
        // Where the orbit's size, signed by its correlation with a's shape, falls through a quarter
        // of the first orbit's (nearly linear in the arclength: it measures the amplitude): by
        // regula falsi to the location tolerance, the midpoint tried where the corrector fails.
        // Where that does not get there, by bisection as before.
        const auto signed_size = [&](const Point& e) {
            const double size = orbit_size(profile_of(e.x), cs_);
            return (shape_correlation(a.x, e.x) > 0.0 ? size : -size) - 0.25 * size0_;
        };
        ContinuationSettings ls = s_;
        ls.locate_bisect_on_failure = true;
        const Point e = D(*this, ls).locate(a, b, h, signed_size);
        if (std::abs(signed_size(e)) <= 1e-2 * size0_ && signed_size(e) != signed_size(b)) {
            scan_step(d, a, e, inner(e.x - a.x, a.t));
            if (!hopf_end_) hopf_end_ = e;
        } else {
            const auto br = d.bisect(
                a, b, h,
                [&](const Point& q) { return orbit_size(profile_of(q.x), cs_) >= 0.25 * size0_ && shape_correlation(a.x, q.x) > 0.0; },
                [](const D::Bracket&) { return false; }, 24, true);
            scan_step(d, a, br.near, br.s_near);
            if (!hopf_end_) hopf_end_ = br.near;
        }
    } else {
        scan_step(d, a, b, h);
    }
    if (!hopf_end_) return false;
    push(*hopf_end_);
    std::ostringstream os;
    os.precision(8);
    os << "the orbits shrank back to an equilibrium at the Hopf point at lambda = " << hopf_end_->x[iL()];
    end(*hopf_end_, os.str(), false);
    return true;
}

// Transversality d Re(mu)/d lambda at a Hopf point, from the eigenvalue's derivative along the
// equilibrium branch: with the branch's unit tangent (du, dl) (the null vector of [fu fl]), the
// right and left eigenvectors q, p of the pair, d mu/ds = p^H (dA/ds) q / (p^H q), and dA/ds a
// central difference of the Jacobian along the tangent. No equilibrium is solved (such solves at
// lambda +- d fail beside a fold). Beside a fold dl -> 0 and the value grows without bound: a
// zero-Hopf point, where the start is refused with its reason.
double transversality(const Problem& p, const HopfStart& hb, const Matrix& A, const Eigen::VectorXcd& q) {
    const int n = p.dimension();
    Vector f, fl;
    Matrix fu;
    p.jacobians(hb.u, hb.lambda, f, fu, fl);
    Matrix J(n, n + 1);
    J << fu, fl;
    const Vector tangent = Eigen::JacobiSVD<Matrix>(J, Eigen::ComputeFullV).matrixV().col(n);
    const double h = 1e-6 * (1.0 + hb.u.norm() + std::abs(hb.lambda));
    auto jac_at = [&](double s) {
        Vector ff, ffl;
        Matrix m;
        p.jacobians(hb.u + s * tangent.head(n), hb.lambda + s * tangent[n], ff, m, ffl);
        return m;
    };
    // Across a breakpoint of the right-hand side (the F-15's |beta| kink, on which its symmetric
    // Hopf points lie) the central difference would measure the jump: one-sided on the Hopf
    // point's own piece instead.
    const auto piece_at = [&](double s) { return p.smooth_piece(hb.u + s * tangent.head(n), hb.lambda + s * tangent[n]); };
    const std::uint64_t own = piece_at(0.0);
    const bool ahead = piece_at(h) == own, behind = piece_at(-h) == own;
    const Matrix dA_real = ahead == behind ? Matrix((jac_at(h) - jac_at(-h)) / (2.0 * h))
                                           : Matrix(ahead ? (jac_at(h) - fu) / h : (fu - jac_at(-h)) / h);
    const Eigen::MatrixXcd dA = dA_real.cast<std::complex<double>>();
    Eigen::EigenSolver<Matrix> left(A.transpose());
    const std::complex<double> iw(0.0, hb.omega);
    int best = 0;
    for (int i = 1; i < n; ++i)
        if (std::abs(left.eigenvalues()[i] + iw) < std::abs(left.eigenvalues()[best] + iw)) best = i;
    // p^H A = mu p^H  <=>  A^T p = conj(mu) p (A real): p is A^T's eigenvector for -iw.
    const Eigen::VectorXcd pl = left.eigenvectors().col(best);
    const std::complex<double> dmu_ds = pl.dot(dA * q) / pl.dot(q);
    const double dl_ds = tangent[n];
    const double ratio = zero_hopf_ratio(A, hb.omega);
    if (ratio < kZeroHopfConditioning || std::abs(dl_ds) <= 1e-12) {
        std::ostringstream os;
        os.precision(10);
        os << "cycles are not started at the Hopf point at lambda = " << hb.lambda << " (frequency " << hb.omega
           << "): it is a zero-Hopf point, a fold of the equilibria at the same point (an eigenvalue of "
           << ratio << " times the frequency beside the pair, d lambda/ds = " << dl_ds
           << "), where no single family of cycles is born";
        throw ConvergenceError(os.str());
    }
    return dmu_ds.real() / dl_ds;
}

CycleFamily CycleFamilyProblem::run(const HopfStart& hb) {
    const double two_pi = 2.0 * std::numbers::pi;
    if (!(hb.omega > 0.0)) throw ConvergenceError("the Hopf point has no positive frequency");
    // The critical eigenvector, <q, q> = 1 as in first_lyapunov_coefficient.
    Vector f, fl;
    Matrix A;
    p_.jacobians(hb.u, hb.lambda, f, A, fl);
    Eigen::EigenSolver<Matrix> es(A);
    const std::complex<double> iw(0.0, hb.omega);
    int best = 0;
    for (int i = 1; i < n_; ++i)
        if (std::abs(es.eigenvalues()[i] - iw) < std::abs(es.eigenvalues()[best] - iw)) best = i;
    const Eigen::VectorXcd q = es.eigenvectors().col(best).normalized();
    family_.dRe_dlambda = transversality(p_, hb, A, q);
    // The first orbit: u* + ds v(t), v = sqrt(2) Re(q e^{2 pi i t}) of unit integral norm, at the
    // parameter shift the normal form predicts: with u - u* = 2 Re(z q), |z|^2 = -dRe dl / (w l1).
    Profile v = constant_profile(Vector::Zero(n_), N_, m_);
    for (int j = 0; j < N_; ++j)
        for (int k = 0; k <= m_; ++k) {
            const int c = j * m_ + k;
            if (c >= nodes_) continue;
            const double t = v.node_time(j, k, m_);
            v.nodes.col(c) = std::sqrt(2.0) * (q * std::exp(std::complex<double>(0.0, two_pi * t))).real();
        }
    v.nodes.col(nodes_ - 1) = v.nodes.col(0);
    const Vector x0 = pack(constant_profile(hb.u, N_, m_), two_pi / hb.omega, hb.lambda);
    const Vector t0 = normalized(pack(v, 0.0, 0.0));
    const double ds0 = s_.ds;
    const double zz = 0.5 * ds0 * ds0;  // |z|^2 for u - u* = ds v
    // Where l1 is not defined (NaN: the Jacobian is not smooth at the Hopf point) the first orbit
    // is predicted at the Hopf point's parameter and the corrector finds its shift.
    if (std::isfinite(hb.lyapunov1) && hb.lyapunov1 != 0.0 && std::abs(family_.dRe_dlambda) > 1e-12)
        family_.predicted_shift = -zz * hb.omega * hb.lyapunov1 / family_.dRe_dlambda;
    Vector x_pred = x0 + ds0 * t0;
    x_pred[iL()] += family_.predicted_shift;
    return continue_from(x_pred, t0, x_pred, hb.lambda, "the first periodic orbit from the Hopf point did not converge", true);
}

CycleFamily CycleFamilyProblem::run(const Orbit& pd) {
    const Profile& orbit = pd.profile;
    const int N = orbit.intervals();
    if (orbit.nodes.rows() != n_ || orbit.nodes.cols() != N * m_ + 1)
        throw std::invalid_argument("the period-doubling orbit is not on the settings' ncol");
    // The Floquet mode of the multiplier nearest -1, at every node.
    const Matrix g = values_at_gauss(orbit, cs_);
    std::vector<Matrix> fu(g.cols());
    Vector f, fl;
    for (int c = 0; c < g.cols(); ++c) p_.jacobians(g.col(c), pd.lambda, f, fu[c], fl);
    Eigen::EigenSolver<Matrix> es(monodromy_from_collocation(orbit.mesh, fu, pd.period, cs_));
    int k = 0;
    for (int i = 1; i < n_; ++i)
        if (std::abs(es.eigenvalues()[i] + 1.0) < std::abs(es.eigenvalues()[k] + 1.0)) k = i;
    const std::complex<double> mu = es.eigenvalues()[k];
    if (!(mu.imag() == 0.0 && mu.real() < 0.0)) {
        std::ostringstream os;
        os << "no period-doubling start: the multiplier nearest -1 is " << mu.real() << " + " << mu.imag() << "i";
        throw ConvergenceError(os.str());
    }
    const Profile mode = variational_solution(orbit.mesh, fu, pd.period, cs_, es.eigenvectors().col(k).real());
    // Over two periods on [0, 1]: the orbit twice; the mode, then its negative (mode(1) = mu
    // mode(0) with mu ~ -1, so the two halves join and the whole is periodic).
    Profile twice, tangent;
    twice.mesh.resize(2 * N + 1);
    for (int j = 0; j <= N; ++j) {
        twice.mesh[j] = 0.5 * orbit.mesh[j];
        twice.mesh[N + j] = 0.5 + 0.5 * orbit.mesh[j];
    }
    tangent.mesh = twice.mesh;
    const int cols = N * m_;
    twice.nodes.resize(n_, 2 * cols + 1);
    tangent.nodes.resize(n_, 2 * cols + 1);
    twice.nodes.leftCols(cols + 1) = orbit.nodes;
    twice.nodes.rightCols(cols) = orbit.nodes.rightCols(cols);
    tangent.nodes.leftCols(cols + 1) = mode.nodes;
    tangent.nodes.rightCols(cols) = -mode.nodes.rightCols(cols);
    const Vector x0 = pack(interpolate(twice, cs_, mesh_), 2.0 * pd.period, pd.lambda);
    const Vector t0 = normalized(pack(interpolate(tangent, cs_, mesh_), 0.0, 0.0));
    return continue_from(x0 + s_.ds * t0, t0, x0, pd.lambda, "the first orbit of twice the period did not converge");
}

CycleFamily CycleFamilyProblem::run(const CycleFamily& family, const CycleSpecialPoint& bpc, int side) {
    const int after = std::clamp(bpc.after_point, 0, static_cast<int>(family.orbits.size()) - 1);
    const Orbit& o = bpc.orbit;
    const Orbit& neighbour = family.orbits[after];
    const auto on_mesh = [&](const Orbit& orbit) { return pack(interpolate(orbit.profile, cs_, mesh_), orbit.period, orbit.lambda); };
    const Vector x_bpc = on_mesh(o);
    // The family's own tangent at the BPC, from the accepted orbit before it (the direction
    // only steers the bordering; the corrector puts the point back on the branch point).
    const Vector tau = normalized(x_bpc - on_mesh(neighbour));
    const auto c = correct(x_bpc, tau, x_bpc);
    if (!c) throw ConvergenceError("the orbit at the branch point of cycles did not converge");
    // Inverse iteration on [G_x; tau^T] (nearly singular at the located BPC): its near-null
    // vector is the other family's direction. A fixed start keeps the result reproducible.
    Vector z(size());
    for (int k = 0; k < size(); ++k) z[k] = 1.0 + 0.5 * std::sin(1.0 + k);
    for (int it = 0; it < 4; ++it) {
        z = c->lu->solve(z);
        if (!z.allFinite()) throw ConvergenceError("the bordered collocation Jacobian at the branch point of cycles is singular");
        z /= z.lpNorm<Eigen::Infinity>();
    }
    Vector phi = z - inner(z, tau) * tau;
    phi = normalized(phi);
    Eigen::Index largest = 0;
    phi.cwiseAbs().maxCoeff(&largest);
    if ((phi[largest] < 0.0) == (side > 0)) phi = -phi;
    return continue_from(c->x + s_.ds * phi, phi, c->x, o.lambda, "the first orbit of the other family at the branch point of cycles did not converge");
}

CycleFamily CycleFamilyProblem::run(const std::vector<Vector>& samples, double period, double lambda) {
    const int K = static_cast<int>(samples.size());
    // Periodic Catmull-Rom interpolation of the samples at the mesh's nodes (a guess only: the
    // corrector makes it a solution of the collocation equations).
    Profile guess = constant_profile(Vector::Zero(n_), N_, m_);
    for (int j = 0; j < N_; ++j)
        for (int k = 0; k <= m_; ++k) {
            const double x = guess.node_time(j, k, m_) * K;
            const int i = static_cast<int>(std::floor(x));
            const double u = x - i;
            const auto at = [&](int q) -> const Vector& { return samples[((q % K) + K) % K]; };
            guess.nodes.col(j * m_ + k) = 0.5 * ((2.0 * at(i)) + (-at(i - 1) + at(i + 1)) * u +
                                                 (2.0 * at(i - 1) - 5.0 * at(i) + 4.0 * at(i + 1) - at(i + 2)) * u * u +
                                                 (-at(i - 1) + 3.0 * at(i) - 3.0 * at(i + 1) + at(i + 2)) * u * u * u);
        }
    guess.nodes.col(nodes_ - 1) = guess.nodes.col(0);
    const Vector x0 = pack(guess, period, lambda);
    // Corrected at the given parameter: the hyperplane orthogonal to d lambda through the guess.
    Vector along_lambda = Vector::Zero(size());
    along_lambda[iL()] = s_.direction >= 0 ? 1.0 : -1.0;
    return continue_from(x0, along_lambda, x0, lambda, "the given orbit did not converge to a periodic orbit");
}

}  // namespace

CycleFamily continue_cycles_from_orbit(const Problem& p, const std::vector<Vector>& samples, double period, double lambda,
                                       const CycleSettings& s) {
    if (s.ntst < 4 || s.ntst > 1000) throw std::invalid_argument("ntst must be 4..1000");
    if (samples.size() < 4) throw std::invalid_argument("an orbit needs at least 4 samples over its period");
    for (const auto& v : samples)
        if (v.size() != p.dimension() || !v.allFinite())
            throw std::invalid_argument("every sample must have the problem's dimension and finite entries");
    if (!(period > 0.0) || !std::isfinite(period)) throw std::invalid_argument("the period must be positive and finite");
    return CycleFamilyProblem(p, s).run(samples, period, lambda);
}

CycleFamily continue_cycles_from_branch_point(const Problem& p, const CycleFamily& family, const CycleSpecialPoint& bpc,
                                              const CycleSettings& s, int side) {
    if (s.ntst < 4 || s.ntst > 1000) throw std::invalid_argument("ntst must be 4..1000");
    if (family.orbits.empty()) throw std::invalid_argument("the family has no orbits");
    return CycleFamilyProblem(p, s).run(family, bpc, side);
}

CycleFamily continue_cycles_from_period_doubling(const Problem& p, const Orbit& pd, const CycleSettings& s) {
    if (s.ntst < 4 || s.ntst > 1000) throw std::invalid_argument("ntst must be 4..1000");
    return CycleFamilyProblem(p, s).run(pd);
}

CycleFamily continue_cycles_from_hopf(const Problem& p, const HopfStart& start, const CycleSettings& s) {
    if (s.ntst < 4 || s.ntst > 1000) throw std::invalid_argument("ntst must be 4..1000");
    return CycleFamilyProblem(p, s).run(start);
}

}  // namespace f15::engine
