#include "f15/golden/claim_measurements.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "f15/aircraft/equilibrium_problem.hpp"
#include "f15/engine/two_parameter.hpp"
#include "f15/reference/model.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "kinds/thesis_cache.hpp"

namespace f15::golden {
namespace {

using engine::PointType;
using engine::SpecialPoint;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
double finite_or_nan(double t) { return std::isfinite(t) ? t : kNaN; }

double alpha(const SpecialPoint& s) { return s.u[model::kAlphaDeg]; }
bool stable_side(const SpecialPoint& s) { return s.unstable_before == 0 || s.unstable_after == 0; }
bool is_bifurcation(const SpecialPoint& s) { return s.type != PointType::EP && s.type != PointType::BP; }

// The parameter extent [lo, hi] of the stable stretches of a run whose bounding points have
// alpha within [alpha_lo, alpha_hi], and the alphas at its ends.
struct Stretch {
    double lo = kNaN, hi = kNaN, alpha_at_lo = kNaN, alpha_at_hi = kNaN;
    double width() const { return hi - lo; }
};
Stretch stable_stretch(const std::string& run, double alpha_lo, double alpha_hi) {
    Stretch st;
    for (const auto& b : thesis_run(run).branches)
        for (const auto& s : b.branch.special) {
            if (!is_bifurcation(s) || !stable_side(s) || alpha(s) < alpha_lo || alpha(s) > alpha_hi) continue;
            if (std::isnan(st.lo) || s.lambda < st.lo) { st.lo = s.lambda; st.alpha_at_lo = alpha(s); }
            if (std::isnan(st.hi) || s.lambda > st.hi) { st.hi = s.lambda; st.alpha_at_hi = alpha(s); }
        }
    return st;
}

// The first Hopf point of a run (alpha in a window) that changes stability.
SpecialPoint hopf(const std::string& run, double alpha_lo, double alpha_hi) {
    const auto h = specials(thesis_run(run), PointType::HB,
                            [&](const SpecialPoint& s) { return stable_side(s) && alpha(s) >= alpha_lo && alpha(s) <= alpha_hi; });
    if (h.empty()) {
        SpecialPoint none{};
        none.lambda = kNaN;
        none.lyapunov1 = kNaN;
        none.u = engine::Vector::Constant(8, kNaN);
        return none;
    }
    return h.front();
}
double sign(double x) { return std::isnan(x) ? kNaN : (x < 0 ? -1.0 : 1.0); }

double alpha_extent(const std::string& run, bool want_max) {
    double lo = 1e9, hi = -1e9;
    for (const auto& p : all_points(thesis_run(run))) {
        lo = std::min(lo, p.u[0]);
        hi = std::max(hi, p.u[0]);
    }
    return want_max ? hi : lo;
}
double stable_points(const std::string& run) {
    double n = 0;
    for (const auto& p : all_points(thesis_run(run))) n += p.stability.unstable == 0;
    return n;
}

// The spin equilibrium at elevator lambda on spin_elevator (optionally in another variant).
model::StateVector spin_at(double lambda, const model::ModelVariant* v = nullptr) {
    return equilibrium_at(thesis_run("spin_elevator"), lambda,
                          [](const engine::BranchPoint& p) { return p.u[0] > 60; }, v);
}
// The Table I spin (MODEL-SPEC.md 14(c)): the stable spin at elevator -19.14 deg, as the spin run
// finds it (alpha 72.44 deg, r 1.932 rad/s). The simulations from it (S1, S3, V3) are judged
// against its alpha and yaw rate, computed here so that they follow the model.
double table_one_alpha() { return spin_at(-19.14)[model::kAlphaDeg]; }
double table_one_yaw_rate() { return spin_at(-19.14)[model::kYawRate]; }
// The eigenvalue with the largest real part (Im >= 0) at the spin at elevator 0 (claim E5), or
// at another elevator (E5's alternative readings).
std::complex<double> e5_eigenvalue(const model::ModelVariant* v, double elevator = 0.0) {
    const auto u = spin_at(elevator, v);
    // The model the equilibrium was solved in: the run's variant (with the model edit in force).
    const auto& run = thesis_run("spin_elevator");
    const model::FastModel m(v ? *v : run.spec.variant);
    model::Jacobians jac;
    model::ParamVector p = run.start_params;
    p[model::kElevatorDeg] = elevator;
    m.rhs_and_jacobians(u, p, jac);
    const auto ev = engine::stability_of(jac.states).eigenvalues;
    for (const auto& l : ev)
        if (l.imag() >= 0) return l;
    return ev.front();
}
// E5's alternative readings: the elevator near 0 where the real part equals the printed 0.10683
// (bisection on [-1, 1], where it rises with the elevator), and the largest real part along the
// unstable spin branch above the Hopf point at -15.78 deg (0.02 deg grid to +15 deg, the
// elevator limit) with the elevator where it is found.
double e5_elevator_at_real(double re) {
    double lo = -1.0, hi = 1.0;
    if (!(e5_eigenvalue(nullptr, lo).real() < re && e5_eigenvalue(nullptr, hi).real() > re)) return kNaN;
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        (e5_eigenvalue(nullptr, mid).real() < re ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
// Two checks read it: computed once per model edit (kept with the edit's runs).
std::pair<double, double> e5_max_real_on_branch() {
    return thesis_cache<std::pair<double, double>>("claim measurements").get("e5_max_real_on_branch", [] {
        double best = -1e9, at = kNaN;
        for (double e = -15.7; e <= 15.0 + 1e-9; e += 0.02) {
            const double re = e5_eigenvalue(nullptr, e).real();
            if (re > best) { best = re; at = e; }
        }
        return std::make_pair(best, at);
    });
}
const model::ModelVariant& real_literals() {
    static const model::ModelVariant v = model::variant_by_name("mcdonnell_1990_real_literals");
    return v;
}

// Along a one-parameter run, the state component k at parameter value lambda on the start
// branches (the two halves from the start point).
double component_at(const std::string& run, double lambda, int k) {
    const auto& r = thesis_run(run);
    const int start_branches = r.spec.direction == aircraft::Direction::both ? 2 : 1;
    const engine::BranchPoint* best = nullptr;
    for (int b = 0; b < start_branches && b < static_cast<int>(r.branches.size()); ++b)
        for (const auto& p : r.branches[b].branch.points)
            if (!best || std::abs(p.lambda - lambda) < std::abs(best->lambda - lambda)) best = &p;
    return best ? best->u[k] : kNaN;
}

bool all_stable_no_fold(const std::string& run) {
    return stable_points(run) == all_points(thesis_run(run)).size() &&
           specials(thesis_run(run), PointType::LP).empty();
}

// Pitch damping at alpha (deg) from the reference form: the new (McDonnell) or the old fit.
double cmmq(double alpha_deg, bool new_fit) {
    const long double ral = alpha_deg / 57.29577951L;
    return double(new_fit ? reference::CMMQ_NEW<long double>(ral * 57.29577951L) : reference::CMMQ_OLD<long double>(ral));
}

// Hopf points below alpha 18 deg on the branch from the trim (the two halves from the start
// point; not the branches switched onto at its branch points).
double low_alpha_hopf_count(const std::string& run) {
    const auto& r = thesis_run(run);
    double n = 0;
    for (int b = 0; b < 2 && b < static_cast<int>(r.branches.size()); ++b)
        for (const auto& s : r.branches[b].branch.special)
            n += s.type == PointType::HB && alpha(s) < 18 && stable_side(s);
    return n;
}

// A quantity measured with the Cn-delta-r correction added to whatever model edit is in force,
// minus the same quantity without it (claim M1). The edit in force, with its results, is in
// force again afterwards.
double change_under_cndr_correction(const std::function<double()>& quantity) {
    const double base = quantity();
    const ScopedModelEdit corrected_edit([previous = model_edit()](model::ModelVariant& v) {
        if (previous) previous(v);
        v.cndr_corrected = true;
    }, model_edit_label() + "+cndr_corrected");
    return quantity() - base;
}

// On a cycle family: 1 if it has stable orbits within `window` of its Hopf point (the thesis
// draws cycles at figure resolution) and unstable orbits farther along, else 0.
double stable_near_hopf_then_unstable(const std::string& cycles, double window) {
    const auto& r = thesis_cycles(cycles);
    bool stable_near = false, unstable_later = false;
    for (const auto& o : r.family.orbits) {
        const bool near = std::abs(o.lambda - r.hopf.lambda) <= window;
        if (near && o.stability.stable()) stable_near = true;
        if (!near && !o.stability.stable()) unstable_later = true;
    }
    return double(stable_near && unstable_later);
}
// The criticality of a Hopf point: the sign of its first Lyapunov coefficient (-1 supercritical,
// +1 subcritical); where that is not defined (NaN: the Jacobian is not smooth at the point, as on
// the symmetric branch at beta = 0), from the cycles born there: the first orbit of the family
// stable (-1) or not (+1).
double criticality(const SpecialPoint& hb, const std::string& cycles) {
    if (std::isfinite(hb.lyapunov1) || std::isnan(hb.lambda)) return sign(hb.lyapunov1);
    const auto& r = thesis_cycles(cycles);
    if (r.family.orbits.empty()) return kNaN;
    return r.family.orbits.front().stability.stable() ? -1.0 : 1.0;
}
// 1 if the family has stable orbits on the given side of its Hopf point (+1: larger parameter).
double stable_cycles_beyond_hopf(const std::string& cycles, int side) {
    const auto& r = thesis_cycles(cycles);
    for (const auto& o : r.family.orbits)
        if (o.stability.stable() && side * (o.lambda - r.hopf.lambda) > 0) return 1.0;
    return 0.0;
}

// Along a two-parameter run's curves, the first parameter where the second equals b (linear
// interpolation in the first segment that brackets b, ends included), or NaN when none does.
// Segments are at most ds_max = 0.5 long, so the interpolation is good to ~1e-3 here.
double first_parameter_at(const std::string& curve_run, double b) {
    // A curve ending on a parameter bound ends within the locate tolerance of it (1e-9, as
    // CurveSettings sets it), on either side: such an end point counts as reaching b.
    const double end_tolerance = engine::CurveSettings{}.locate_tolerance;
    for (const auto& cc : thesis_curve(curve_run).curves) {
        const auto& pts = cc.curve.points;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            if (std::abs(pts[i].b - b) <= end_tolerance) return pts[i].a;
            if (i + 1 == pts.size()) break;
            const double b0 = pts[i].b, b1 = pts[i + 1].b;
            if ((b - b0) * (b - b1) > 0.0) continue;
            if (b0 == b1) return pts[i].a;
            return pts[i].a + (b - b0) / (b1 - b0) * (pts[i + 1].a - pts[i].a);
        }
    }
    return kNaN;
}

// Other definitions of "recovered" on a simulation's output grid (claims S2, A6), for the spread
// the thesis's words allow: the last time alpha is above a spin alpha (NaN if it ends there), and
// the time after which alpha stays within `band` deg of the range it keeps over the last
// `tail` seconds (the settled state, wing rock included).
double last_time_alpha_above(const aircraft::SimulationResult& r, double alpha_deg) {
    double last = kNaN;
    for (std::size_t i = 0; i < r.t.size(); ++i)
        if (r.x[i][model::kAlphaDeg] > alpha_deg) last = r.t[i];
    return !r.t.empty() && r.x.back()[model::kAlphaDeg] > alpha_deg ? kNaN : last;
}
double settle_time(const aircraft::SimulationResult& r, double band, double tail) {
    if (r.t.empty()) return kNaN;
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < r.t.size(); ++i)
        if (r.t[i] >= r.t.back() - tail) {
            lo = std::min(lo, r.x[i][model::kAlphaDeg]);
            hi = std::max(hi, r.x[i][model::kAlphaDeg]);
        }
    double last = 0.0;
    for (std::size_t i = 0; i < r.t.size(); ++i)
        if (r.x[i][model::kAlphaDeg] < lo - band || r.x[i][model::kAlphaDeg] > hi + band) last = r.t[i];
    return last;
}

// The same event definition as the simulation's "recovery" (alpha below a_below and |r| below
// r_below, held for hold_s) with other thresholds, on the output grid (resolution output_step).
double recovery_on_grid(const aircraft::SimulationResult& r, double a_below, double r_below, double hold_s) {
    double since = kNaN;
    for (std::size_t i = 0; i < r.t.size(); ++i) {
        const bool ok = r.x[i][model::kAlphaDeg] < a_below && std::abs(r.x[i][model::kYawRate]) < r_below;
        if (!ok) since = kNaN;
        else if (std::isnan(since)) since = r.t[i];
        if (ok && r.t[i] - since >= hold_s) return since;
    }
    return kNaN;
}
// The width of the stable spin (alpha 60-90 deg) on a rudder sweep: 0 when no point of it is
// stable, else the extent between its bounding bifurcations.
double stable_rudder_width(const std::string& run) {
    double stable = 0;
    for (const auto& p : all_points(thesis_run(run))) stable += p.stability.unstable == 0 && p.u[0] >= 60 && p.u[0] <= 90;
    return stable == 0 ? 0.0 : stable_stretch(run, 60, 90).width();
}
double hopf_count(const std::string& run, double alpha_lo, double alpha_hi) {
    return double(specials(thesis_run(run), PointType::HB, [&](const SpecialPoint& s) { return alpha(s) >= alpha_lo && alpha(s) <= alpha_hi; }).size());
}
double hopf_on_side(const std::string& run, int side) {
    return double(!specials(thesis_run(run), PointType::HB, [&](const SpecialPoint& s) { return side * s.lambda > 0; }).empty());
}
double max_q_nose_up(const std::string& run) {
    double q = -1e9;
    for (const auto& p : all_points(thesis_run(run)))
        if (p.lambda > 0) q = std::max(q, p.u[model::kPitchRate]);
    return q;
}

double max_parameter(const std::string& run) {
    double m = -1e9;
    for (const auto& p : all_points(thesis_run(run))) m = std::max(m, p.lambda);
    return m;
}

}  // namespace

bool needs_cycle_families(const std::string& measure) {
    static const std::set<std::string> names = {
        "E1.hopf_lyapunov_sign",               "E1.wing_rock_cycles_stable",
        "E4.lower_cycles_stable_then_unstable",
        "E4.upper_cycles_stable_then_unstable", "E4.stable_spin_upper@cycle_fold",
        "E4.upper_hopf_lyapunov_sign@cycles_at_figure_resolution", "E6.left_spin_cycles_stable",
        "V5.oscillatory_spin_past_hopf_8p3klbf", "V5.oscillatory_spin_past_hopf_29p2klbf"};
    return names.count(measure) > 0;
}

const std::map<std::string, std::function<double()>>& claim_measurements() {
    static const std::map<std::string, std::function<double()>> m = {
        // Baseline elevator sweep.
        {"E1.hopf_elevator", [] { return hopf("low_alpha_elevator", 15, 25).lambda; }},
        {"E1.hopf_lyapunov_sign", [] { return criticality(hopf("low_alpha_elevator", 15, 25), "wing_rock_cycles"); }},
        {"E1.wing_rock_cycles_stable", [] { return stable_near_hopf_then_unstable("wing_rock_cycles", 0.2); }},
        {"E2.mid_branch_alpha", [] { return 0.5 * (alpha_extent("mid_alpha_elevator_32", false) + alpha_extent("mid_alpha_elevator_32", true)); }},
        {"E2.mid_branch_stable_points", [] { return stable_points("mid_alpha_elevator_32"); }},
        {"E2.high_branch_alpha_min", [] { return alpha_extent("mid_alpha_elevator_48", false); }},
        {"E2.high_branch_alpha_max", [] { return alpha_extent("mid_alpha_elevator_48", true); }},
        {"E2.high_branch_stable_points", [] { return stable_points("mid_alpha_elevator_48"); }},
        {"E3.spin_alpha_min", [] { return alpha_extent("spin_elevator", false); }},
        {"E3.spin_alpha_max", [] { return alpha_extent("spin_elevator", true); }},
        {"E4.stable_spin_lower", [] { return stable_stretch("spin_elevator", 60, 90).lo; }},
        {"E4.stable_spin_upper", [] { return stable_stretch("spin_elevator", 60, 90).hi; }},
        {"E4.stable_spin_upper@cycle_fold", [] {
             // The fold of cycles with the largest elevator on the family from the upper Hopf
             // point: where the stable oscillatory spin born there ends.
             double e = kNaN;
             for (const auto& sp : thesis_cycles("spin_cycles_upper").family.special)
                 if (sp.type == engine::CyclePointType::LPC && !(sp.orbit.lambda <= e)) e = sp.orbit.lambda;
             return e;
         }},
        {"E4.upper_hopf_lyapunov_sign@cycles_at_figure_resolution", [] {
             // -1 when the family from the upper Hopf point has stable orbits within 0.2 deg of it
             // (E4's figure-reading tolerance), as a supercritical point would; else +1.
             const auto& r = thesis_cycles("spin_cycles_upper");
             for (const auto& o : r.family.orbits)
                 if (std::abs(o.lambda - r.hopf.lambda) <= 0.2 && o.stability.stable()) return -1.0;
             return 1.0;
         }},
        {"A3.left_spin_stable_left_engine_klbf@fold_end", [] { return stable_stretch("left_spin_thrust_left", 60, 90).hi; }},
        {"A3.left_spin_stable_left_engine_klbf@hopf_end", [] { return stable_stretch("left_spin_thrust_left", 60, 90).lo; }},
        {"E2.mid_branch_alpha@max", [] { return alpha_extent("mid_alpha_elevator_32", true); }},
        {"E2.mid_branch_alpha@elevator_-19.14", [] { return component_at("mid_alpha_elevator_32", -19.14, 0); }},
        {"E4.lower_hopf_lyapunov_sign", [] { return sign(hopf("spin_elevator", 75, 90).lyapunov1); }},
        {"E4.upper_hopf_lyapunov_sign", [] { return sign(hopf("spin_elevator", 60, 72).lyapunov1); }},
        {"E4.lower_cycles_stable_then_unstable", [] { return stable_near_hopf_then_unstable("spin_cycles_lower", 0.2); }},
        {"E4.upper_cycles_stable_then_unstable", [] { return stable_near_hopf_then_unstable("spin_cycles_upper", 0.2); }},
        {"E5.eigenvalue_real", [] { return e5_eigenvalue(nullptr).real(); }},
        {"E5.eigenvalue_real@real_literals", [] { return e5_eigenvalue(&real_literals()).real(); }},
        {"E5.elevator_at_thesis_real", [] { return e5_elevator_at_real(0.10683); }},
        {"E5.max_real_on_unstable_branch", [] { return e5_max_real_on_branch().first; }},
        {"E5.elevator_of_max_real", [] { return e5_max_real_on_branch().second; }},
        {"E5.eigenvalue_real@elevator_0.2", [] { return e5_eigenvalue(nullptr, 0.2).real(); }},
        {"E5.eigenvalue_imag", [] { return e5_eigenvalue(nullptr).imag(); }},
        {"E5.eigenvalue_imag@real_literals", [] { return e5_eigenvalue(&real_literals()).imag(); }},
        {"E6.left_spin_hopf_elevator", [] { return hopf("left_spin_elevator", 60, 90).lambda; }},
        {"E6.left_spin_hopf_lyapunov_sign", [] { return sign(hopf("left_spin_elevator", 60, 90).lyapunov1); }},
        {"E6.left_spin_cycles_stable", [] { return stable_near_hopf_then_unstable("left_spin_cycles", 0.5); }},
        {"E6.left_spin_fold_elevator", [] {
             const auto lp = specials(thesis_run("left_spin_elevator"), PointType::LP, stable_side);
             return lp.empty() ? kNaN : lp.front().lambda;
         }},
        {"E7.p", [] { return spin_at(-19.14)[model::kRollRate]; }},
        {"E7.p@real_literals", [] { return spin_at(-19.14, &real_literals())[model::kRollRate]; }},
        {"E7.q", [] { return spin_at(-19.14)[model::kPitchRate]; }},
        {"E7.q@real_literals", [] { return spin_at(-19.14, &real_literals())[model::kPitchRate]; }},
        {"E7.r", [] { return spin_at(-19.14)[model::kYawRate]; }},
        {"E7.r@real_literals", [] { return spin_at(-19.14, &real_literals())[model::kYawRate]; }},
        {"E8.wing_rock_onset_under_stable_spin", [] {
             const double h = hopf("low_alpha_elevator", 15, 25).lambda;
             const auto st = stable_stretch("spin_elevator", 60, 90);
             return double(h > st.lo && h < st.hi);
         }},
        // Old versus new Cmq.
        {"C1.old_cmq_low_alpha_hopf_count", [] { return low_alpha_hopf_count("low_alpha_elevator_old_cmq"); }},
        {"C1.new_cmq_low_alpha_hopf_count", [] { return low_alpha_hopf_count("low_alpha_elevator"); }},
        {"C2.new_cmq_stable_rudder_width", [] { return stable_rudder_width("spin_rudder_full_elevator"); }},
        {"C2.old_cmq_stable_rudder_width", [] { return stable_rudder_width("spin_rudder_full_elevator_old_cmq"); }},
        {"C2.new_cmq_hopf_points", [] { return hopf_count("spin_rudder_full_elevator", 60, 90); }},
        {"C2.old_cmq_hopf_points", [] { return hopf_count("spin_rudder_full_elevator_old_cmq", 60, 90); }},
        {"C2.new_cmq_stable_rudder_width@elevator_-25", [] { return stable_rudder_width("spin_rudder"); }},
        {"C2.old_cmq_stable_rudder_width@elevator_-25", [] { return stable_rudder_width("spin_rudder_old_cmq"); }},
        {"C2.new_cmq_hopf_points@elevator_-25", [] { return hopf_count("spin_rudder", 60, 90); }},
        {"C3.new_cmq_less_negative_over_stable_spin_alphas", [] {
             const double lo = hopf("spin_elevator", 60, 72).u[0], hi = hopf("spin_elevator", 75, 90).u[0];
             for (double a = lo; a <= hi; a += 0.1) {
                 if (!(cmmq(a, true) > cmmq(a, false))) return 0.0;
             }
             return 1.0;
         }},
        {"C3.crossover_alpha", [] {
             // Bisection on CMMQ_NEW - CMMQ_OLD between 60 deg (old above) and 70 deg (new above),
             // after checking that new > old everywhere from 70 to 89 deg.
             for (double a = 70.0; a <= 89.0; a += 0.1)
                 if (!(cmmq(a, true) > cmmq(a, false))) return kNaN;
             double lo = 60.0, hi = 70.0;
             for (int i = 0; i < 60; ++i) {
                 const double mid = 0.5 * (lo + hi);
                 (cmmq(mid, true) > cmmq(mid, false) ? hi : lo) = mid;
             }
             return hi;
         }},
        // Thrust level.
        {"T1.alpha_change_0_to_30klbf", [] {
             return component_at("low_alpha_thrust", 30.0, 0) - component_at("low_alpha_thrust", 0.0, 0);
         }},
        {"T1.max_total_thrust_klbf", [] { return max_parameter("low_alpha_thrust"); }},
        {"T1.reaches_alpha_90", [] { return double(alpha_extent("low_alpha_thrust", true) >= 89.99); }},
        {"T2.stable_spin_shrinks_with_thrust", [] {
             const double w0 = stable_stretch("spin_elevator_thrust_0", 60, 90).width();
             const double w1 = stable_stretch("spin_elevator", 60, 90).width();
             const double w2 = stable_stretch("spin_elevator_thrust_29p2", 60, 90).width();
             return double(w0 > w1 && w1 > w2);
         }},
        {"T2.hopf_curves_width_decreases", [] {
             // The stable spin lies between the two Hopf curves; its elevator width on a 0.25 klbf grid.
             double last = std::numeric_limits<double>::infinity();
             for (double t = 0.0; t <= 30.0 + 1e-9; t += 0.25) {
                 const double w = first_parameter_at("curve_spin_hopf_upper_total_thrust", t) -
                                  first_parameter_at("curve_spin_hopf_lower_total_thrust", t);
                 if (!(w < last)) return 0.0;
                 last = w;
             }
             return 1.0;
         }},
        {"T3.spin_alpha_falls_with_thrust", [] {
             return double(component_at("spin_thrust", 0.0, 0) > component_at("spin_thrust", 8.3, 0) &&
                           component_at("spin_thrust", 8.3, 0) > component_at("spin_thrust", 60.0, 0));
         }},
        {"T3.hopf_at_high_thrust", [] { return double(!std::isnan(hopf("spin_thrust", 60, 90).lambda) && hopf("spin_thrust", 60, 90).lambda > 8.3); }},
        // Asymmetric thrust.
        {"A1.low_alpha_stable_without_fold", [] {
             return double(all_stable_no_fold("low_alpha_thrust_left") && all_stable_no_fold("low_alpha_thrust_right"));
         }},
        {"A2.stable_alpha_min", [] { const auto s = stable_stretch("spin_thrust_left", 60, 90); return std::min(s.alpha_at_lo, s.alpha_at_hi); }},
        {"A2.stable_alpha_max", [] { const auto s = stable_stretch("spin_thrust_left", 60, 90); return std::max(s.alpha_at_lo, s.alpha_at_hi); }},
        {"A3.left_spin_stable_region_exists", [] {
             const auto s = stable_stretch("left_spin_thrust_left", 60, 90);
             return double(std::isfinite(s.lo) && s.alpha_at_lo > 60);
         }},
        {"A3.left_spin_stable_left_engine_klbf", [] {
             const auto s = stable_stretch("left_spin_thrust_left", 60, 90);
             return 0.5 * (s.lo + s.hi);
         }},
        {"A4.stable_alpha_min", [] { const auto s = stable_stretch("spin_thrust_right", 50, 60); return std::min(s.alpha_at_lo, s.alpha_at_hi); }},
        {"A4.stable_alpha_max", [] { const auto s = stable_stretch("spin_thrust_right", 50, 60); return std::max(s.alpha_at_lo, s.alpha_at_hi); }},
        {"A5.fold_right_engine_klbf", [] {
             const auto lp = specials(thesis_run("spin_thrust_right"), PointType::LP, [](const SpecialPoint& s) { return alpha(s) > 45; });
             return lp.empty() ? kNaN : lp.front().lambda;
         }},
        {"A5.fold_curve_right_engine_klbf", [] { return first_parameter_at("curve_spin_fold_right_engine_elevator", -19.14); }},
        {"A7.hopf_curve_onset_delayed_by_flameout", [] {
             // Either flameout (difference +-4.15 klbf at total 4.15) against both engines at 4.15 (8.3 total).
             const double both = first_parameter_at("curve_wing_rock_hopf_total_thrust", 8.3);
             const double right_out = first_parameter_at("curve_wing_rock_hopf_thrust_difference", 4.15);
             const double left_out = first_parameter_at("curve_wing_rock_hopf_thrust_difference", -4.15);
             return double(right_out < both && left_out < both);
         }},
        {"A7.stable_spin_lower", [] { return stable_stretch("spin_elevator_right_flameout", 60, 90).lo; }},
        {"A7.stable_spin_upper", [] { return stable_stretch("spin_elevator_right_flameout", 60, 90).hi; }},
        {"A7.wing_rock_onset_delayed", [] {
             return double(hopf("low_alpha_elevator_right_flameout", 15, 25).lambda < hopf("low_alpha_elevator", 15, 25).lambda);
         }},
        {"A8.stable_spin_lower", [] { return stable_stretch("spin_elevator_left_flameout", 60, 90).lo; }},
        {"A8.stable_spin_upper", [] { return stable_stretch("spin_elevator_left_flameout", 60, 90).hi; }},
        // Thrust vectoring.
        {"V1.alpha_change_nose_down_20deg", [] { return component_at("spin_pitch_vector_8p3", -20, 0) - component_at("spin_pitch_vector_8p3", 0, 0); }},
        {"V1.alpha_rises_nose_up", [] { return double(component_at("spin_pitch_vector_8p3", 20, 0) > component_at("spin_pitch_vector_8p3", 0, 0)); }},
        // Pitch vectoring over +-45 deg (the _wide runs; the thesis's range is not printed), and
        // within the F-15 S/MTD nozzles' +-20 deg travel (@travel_20) as the alternative reading.
        {"V1.nose_down_hopf_at_8p3klbf", [] { return hopf_on_side("spin_pitch_vector_8p3_wide", -1); }},
        {"V1.nose_down_hopf_at_8p3klbf@travel_20", [] { return hopf_on_side("spin_pitch_vector_8p3", -1); }},
        {"V1.nose_down_hopf_vector_8p3klbf", [] {
             const auto h = specials(thesis_run("spin_pitch_vector_8p3_wide"), PointType::HB, [](const SpecialPoint& s) { return s.lambda < 0; });
             return h.empty() ? kNaN : h.front().lambda;
         }},
        {"V1.nose_down_hopf_vector_29p2klbf", [] {
             const auto h = specials(thesis_run("spin_pitch_vector_29p2_wide"), PointType::HB, [](const SpecialPoint& s) { return s.lambda < 0; });
             return h.empty() ? kNaN : h.front().lambda;
         }},
        {"V1.nose_up_hopf_at_29p2klbf@travel_20", [] { return hopf_on_side("spin_pitch_vector_29p2", +1); }},
        {"V1.nose_down_hopf_at_29p2klbf", [] {
             return double(!specials(thesis_run("spin_pitch_vector_29p2"), PointType::HB, [](const SpecialPoint& s) { return s.lambda < 0; }).empty());
         }},
        {"V1.nose_up_hopf_at_29p2klbf", [] { return hopf_on_side("spin_pitch_vector_29p2_wide", +1); }},
        {"V2.p_positive_q_negative", [] {
             for (const char* run : {"spin_pitch_vector_8p3", "spin_pitch_vector_29p2"})
                 for (const auto& p : all_points(thesis_run(run)))
                     if (!(p.u[model::kRollRate] > 0 && p.u[model::kPitchRate] < 0)) return 0.0;
             return 1.0;
         }},
        {"V2.nose_down_q_more_negative", [] {
             return double(component_at("spin_pitch_vector_8p3", -20, 3) < component_at("spin_pitch_vector_8p3", 0, 3));
         }},
        {"V2.max_q_nose_up_29p2klbf", [] { return max_q_nose_up("spin_pitch_vector_29p2_wide"); }},
        {"V2.max_q_nose_up_29p2klbf@travel_20", [] { return max_q_nose_up("spin_pitch_vector_29p2"); }},
        {"V2.q_positive_nose_up_29p2klbf", [] { return double(max_q_nose_up("spin_pitch_vector_29p2_wide") > 0); }},
        {"V2.q_positive_nose_up_29p2klbf@travel_20", [] { return double(max_q_nose_up("spin_pitch_vector_29p2") > 0); }},
        {"V4.low_alpha_fold_yaw_vector", [] {
             const auto lp = specials(thesis_run("low_alpha_yaw_vector"), PointType::LP,
                                      [](const SpecialPoint& s) { return alpha(s) < 25 && s.lambda > 0; });
             return lp.empty() ? kNaN : lp.front().lambda;
         }},
        {"V5.first_hopf_yaw_vector", [] { return hopf("spin_yaw_vector_8p3", 60, 75).lambda; }},
        {"V5.oscillatory_spin_past_hopf_8p3klbf", [] { return stable_cycles_beyond_hopf("yaw_vector_cycles_8p3", +1); }},
        {"V5.oscillatory_spin_past_hopf_29p2klbf", [] { return stable_cycles_beyond_hopf("yaw_vector_cycles_29p2", +1); }},
        {"V5.stable_branch_alpha_mid", [] {
             const auto s = stable_stretch("spin_yaw_vector_8p3", 50, 60);
             return 0.5 * (s.alpha_at_lo + s.alpha_at_hi);
         }},
        {"V5.less_vectoring_at_29p2klbf", [] {
             return double(hopf("spin_yaw_vector_29p2", 60, 75).lambda < hopf("spin_yaw_vector_8p3", 60, 75).lambda);
         }},
        // Time histories from the stable spin at elevator -19.14 deg (checks/f15/simulations).
        {"S1.elevator_neutral_spins_lower", [] { return double(mean_over(thesis_simulation("spin_elevator_neutral"), 0, 10, 40) < table_one_alpha()); }},
        {"S1.elevator_full_negative_spins_higher", [] { return double(mean_over(thesis_simulation("spin_elevator_full_negative"), 0, 5, 25) > table_one_alpha()); }},
        {"S1.no_recovery_within_60s", [] {
             return double(event_time(thesis_simulation("spin_elevator_neutral"), "recovery") > 60 &&
                           event_time(thesis_simulation("spin_elevator_full_negative"), "recovery") > 60);
         }},
        {"S2.antispin_rudder_recovery_s", [] { return finite_or_nan(event_time(thesis_simulation("spin_rudder_antispin"), "recovery")); }},
        {"S2.prospin_rudder_recovers", [] { return double(std::isfinite(event_time(thesis_simulation("spin_rudder_prospin"), "recovery"))); }},
        {"S2.prospin_rudder_recovery_s", [] { return finite_or_nan(event_time(thesis_simulation("spin_rudder_prospin"), "recovery")); }},
        {"S2.prospin_rudder_recovers@alpha_stop_90", [] {
             // The run as it was before: stopped where alpha first reaches 90 deg (domain_exit).
             const auto& r = thesis_simulation("spin_rudder_prospin");
             const double t90 = event_time(r, "extrapolation_start");
             return double(std::isfinite(event_time(r, "recovery")) && !(t90 < event_time(r, "recovery")));
         }},
        {"S2.prospin_rudder_extrapolated_s", [] {
             const auto& r = thesis_simulation("spin_rudder_prospin");
             return r.extrapolated_time;
         }},
        {"S2.prospin_rudder_recovery_s@last_alpha_above_60", [] { return last_time_alpha_above(thesis_simulation("spin_rudder_prospin"), 60); }},
        {"S2.prospin_rudder_recovery_s@settled_2deg", [] { return settle_time(thesis_simulation("spin_rudder_prospin"), 2.0, 10.0); }},
        {"S2.antispin_recovery_s@r_below_0.3", [] { return recovery_on_grid(thesis_simulation("spin_rudder_antispin"), 30, 0.3, 2); }},
        {"S2.antispin_recovery_s@alpha_below_35_hold_5", [] { return recovery_on_grid(thesis_simulation("spin_rudder_antispin"), 35, 0.5, 5); }},
        {"A6.right_engine_25klbf_recovery_s@r_below_0.3", [] { return recovery_on_grid(thesis_simulation("spin_right_engine_25"), 30, 0.3, 2); }},
        {"A6.right_engine_25klbf_recovery_s@alpha_below_35_hold_5", [] { return recovery_on_grid(thesis_simulation("spin_right_engine_25"), 35, 0.5, 5); }},
        // Other definitions of "recovers to wing rock" (S2, A6): alpha's last excursion above a
        // spin alpha (60 deg: the spin branch lies at 64-84 deg; 45 deg: the event's spin test),
        // and the settled state (alpha within 1 or 2 deg of the range it keeps over the last 10 s).
        {"S2.antispin_recovery_s@last_alpha_above_60", [] { return last_time_alpha_above(thesis_simulation("spin_rudder_antispin"), 60); }},
        {"S2.antispin_recovery_s@last_alpha_above_45", [] { return last_time_alpha_above(thesis_simulation("spin_rudder_antispin"), 45); }},
        {"S2.antispin_recovery_s@settled_1deg", [] { return settle_time(thesis_simulation("spin_rudder_antispin"), 1.0, 10.0); }},
        {"S2.antispin_recovery_s@settled_2deg", [] { return settle_time(thesis_simulation("spin_rudder_antispin"), 2.0, 10.0); }},
        {"A6.right_engine_25klbf_recovery_s@last_alpha_above_60", [] { return last_time_alpha_above(thesis_simulation("spin_right_engine_25"), 60); }},
        {"A6.right_engine_25klbf_recovery_s@last_alpha_above_45", [] { return last_time_alpha_above(thesis_simulation("spin_right_engine_25"), 45); }},
        {"A6.right_engine_25klbf_recovery_s@settled_1deg", [] { return settle_time(thesis_simulation("spin_right_engine_25"), 1.0, 10.0); }},
        {"A6.right_engine_25klbf_recovery_s@settled_2deg", [] { return settle_time(thesis_simulation("spin_right_engine_25"), 2.0, 10.0); }},
        {"S3.aileron_with_spin_raises_alpha", [] { return double(mean_over(thesis_simulation("spin_aileron_with"), 0, 20, 40) > table_one_alpha()); }},
        {"S3.aileron_against_spin_lowers_alpha", [] { return double(mean_over(thesis_simulation("spin_aileron_against"), 0, 20, 40) < table_one_alpha()); }},
        // The opposite sign reading: the thesis's "with the spin" run is the model's -20 deg.
        {"S3.aileron_with_spin_raises_alpha@opposite_sign", [] { return double(mean_over(thesis_simulation("spin_aileron_against"), 0, 20, 40) > table_one_alpha()); }},
        {"S3.aileron_against_spin_lowers_alpha@opposite_sign", [] { return double(mean_over(thesis_simulation("spin_aileron_with"), 0, 20, 40) < table_one_alpha()); }},
        {"S3.mean_alpha_20_40s_aileron_plus_20", [] { return mean_over(thesis_simulation("spin_aileron_with"), 0, 20, 40); }},
        {"S3.mean_alpha_20_40s_aileron_minus_20", [] { return mean_over(thesis_simulation("spin_aileron_against"), 0, 20, 40); }},
        {"S3.mean_p_20_40s_aileron_plus_20", [] { return mean_over(thesis_simulation("spin_aileron_with"), model::kRollRate, 20, 40); }},
        {"S3.mean_p_20_40s_aileron_minus_20", [] { return mean_over(thesis_simulation("spin_aileron_against"), model::kRollRate, 20, 40); }},
        {"S3.no_recovery_with_ailerons", [] {
             return double(!std::isfinite(event_time(thesis_simulation("spin_aileron_with"), "recovery")) &&
                           !std::isfinite(event_time(thesis_simulation("spin_aileron_against"), "recovery")));
         }},
        {"T3.thrust_alone_stays_in_spin", [] { return double(!std::isfinite(event_time(thesis_simulation("spin_thrust_max"), "recovery"))); }},
        {"A6.right_engine_12klbf_no_recovery_within_60s", [] { return double(event_time(thesis_simulation("spin_right_engine_12"), "recovery") > 60); }},
        {"A6.right_engine_25klbf_recovery_s", [] { return finite_or_nan(event_time(thesis_simulation("spin_right_engine_25"), "recovery")); }},
        // Nose-up: the settled state (the last 100 s of 600; alpha moves by less than 0.01 deg
        // there), and the 60-120 s window the thesis's 60 s figure suggests as the alternative.
        {"V3.nose_up_alpha_near_90", [] { return mean_over(thesis_simulation("spin_pitch_vector_nose_up"), 0, 500, 600); }},
        {"V3.nose_up_yaw_rate_stops", [] { return std::abs(mean_over(thesis_simulation("spin_pitch_vector_nose_up"), model::kYawRate, 500, 600)); }},
        {"V3.nose_up_alpha_near_90@60_120s", [] { return mean_over(thesis_simulation("spin_pitch_vector_nose_up"), 0, 60, 120); }},
        {"V3.nose_up_yaw_rate_stops@60_120s", [] { return std::abs(mean_over(thesis_simulation("spin_pitch_vector_nose_up"), model::kYawRate, 60, 120)); }},
        {"V3.nose_up_alpha_max", [] {
             double a = -1e9;
             for (const auto& x : thesis_simulation("spin_pitch_vector_nose_up").x) a = std::max(a, x[model::kAlphaDeg]);
             return a;
         }},
        {"V3.nose_down_yaw_rate_rises", [] {
             return double(mean_over(thesis_simulation("spin_pitch_vector_nose_down"), model::kYawRate, 20, 60) > table_one_yaw_rate());
         }},
        {"V6.yaw_vector_5_recovers", [] { return double(std::isfinite(event_time(thesis_simulation("spin_yaw_vector_5"), "recovery"))); }},
        {"V6.yaw_vector_10_faster_than_5", [] {
             return double(event_time(thesis_simulation("spin_yaw_vector_10"), "recovery") < event_time(thesis_simulation("spin_yaw_vector_5"), "recovery"));
         }},
        {"V6.yaw_vector_20_faster_than_10", [] {
             return double(event_time(thesis_simulation("spin_yaw_vector_20"), "recovery") < event_time(thesis_simulation("spin_yaw_vector_10"), "recovery"));
         }},
        {"V6.yaw_vector_20_spins_the_other_way", [] { return double(std::isfinite(event_time(thesis_simulation("spin_yaw_vector_20"), "spin_direction_change"))); }},
        // Model notes.
        {"M1.cndr_correction_moves_antispin_recovery", [] {
             const double d = change_under_cndr_correction([] { return event_time(thesis_simulation("spin_rudder_antispin"), "recovery"); });
             return double(std::abs(d) > 1e-4);  // the event tolerance of the drift check
         }},
        {"M1.cndr_correction_moves_rudder_sweep", [] {
             const double d = change_under_cndr_correction([] { return stable_stretch("spin_rudder", 60, 90).width(); });
             return double(std::abs(d) > 1e-7);  // the parameter tolerance of the drift check
         }},
        {"M3.max_thrust_to_weight", [] { return max_parameter("low_alpha_thrust") / 37.0; }},
    };
    return m;
}

}  // namespace f15::golden
