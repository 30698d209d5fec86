// Time-history simulation: Dormand-Prince 5(4) with dense output (Boost.Odeint), integrated
// segment by segment between control steps (the right-hand side jumps there), events located by
// bisection on the dense output rather than at step ends.
#include "f15/aircraft/simulation.hpp"

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "f15/aircraft/equilibrium_problem.hpp"
#include "f15/engine/continuation.hpp"
#include "f15/io/atomic_file.hpp"
#include "f15/model/domain.hpp"
#include "json_reader.hpp"

namespace f15::aircraft {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 8>;

model::StateVector to_vector(const State& s) { return model::StateVector(s.data()); }

// Outside the simulation's domain: the reason, else empty. Alpha may go alpha_extra above the fits'
// 90 deg (extrapolated; the caller flags that).
std::string domain_violation(const State& s, double alpha_extra) {
    if (!(s[model::kAlphaDeg] >= model::kAlphaMinDeg && s[model::kAlphaDeg] <= model::kAlphaMaxDeg + alpha_extra)) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "alpha left [-20, %g] deg", model::kAlphaMaxDeg + alpha_extra);
        return buf;
    }
    if (!(std::abs(s[model::kThetaDeg]) < model::kThetaLimitDeg)) return "|theta| reached 89.999 deg";
    if (!(s[model::kSpeedKfps] >= model::kSpeedMinKfps && s[model::kSpeedKfps] <= model::kSpeedMaxKfps)) return "V left [1, 10,000] ft/s";
    for (double v : s)
        if (!std::isfinite(v)) return "the state is not finite";
    return {};
}

// Bisection of [a, b] for where `pred` switches from false (at a) to true (at b), on the dense
// output; 50 halvings resolve any step to well below 1e-12 s.
template <class Dense, class Pred>
double locate(const Dense& dense, double a, double b, Pred pred) {
    State x;
    for (int i = 0; i < 50; ++i) {
        const double m = 0.5 * (a + b);
        dense.calc_state(m, x);
        (pred(x) ? b : a) = m;
    }
    return b;
}

}  // namespace

SimulationSpec parse_simulation(const json& doc, const std::string& source) {
    check_run_file_schema(doc, source);
    const JsonReader r(source, allows_outside_physical_range(doc));
    if (!doc.is_object()) r.fail("(top level)", "must be a JSON object");
    SimulationSpec s;
    s.source = source;
    if (r.string(r.need(doc, "schema", ""), "schema") != "f15check-run/1") r.fail("schema", "must be \"f15check-run/1\"");
    if (r.string(r.need(doc, "kind", ""), "kind") != "simulation") r.fail("kind", "must be \"simulation\" for f15check simulate");
    r.only(doc, {"schema", "name", "description", "claims", "kind", "variant", "start", "perturbation", "controls",
                 "duration", "output_step", "tolerance", "recovery", "alpha_extrapolation_deg", kAllowOutsidePhysicalRange}, "");
    s.name = r.string(r.need(doc, "name", ""), "name");
    if (doc.contains("description")) s.description = r.string(doc["description"], "description");
    if (doc.contains("claims")) {
        if (!doc["claims"].is_array()) r.fail("claims", "must be an array of claim ids");
        for (std::size_t i = 0; i < doc["claims"].size(); ++i) s.claims.push_back(r.string(doc["claims"][i], "claims[" + std::to_string(i) + "]"));
    }
    try {
        s.variant = model::variant_by_name(doc.contains("variant") ? r.string(doc["variant"], "variant") : "mcdonnell_1990");
    } catch (const std::invalid_argument& e) {
        r.fail("variant", e.what());
    }
    const json& start = r.need(doc, "start", "");
    if (!start.is_object()) r.fail("start", "must be an object");
    r.only(start, {"state", "params", "equilibrium"}, "start.");
    s.start_state = r.vector8<model::StateVector>(r.need(start, "state", "start."), "start.state");
    s.start_params = r.vector8<model::ParamVector>(r.need(start, "params", "start."), "start.params");
    r.physical8(s.start_params, "start.params", s.outside_physical_range);
    if (start.contains("equilibrium")) {
        if (!start["equilibrium"].is_boolean()) r.fail("start.equilibrium", "must be true or false");
        s.start_at_equilibrium = start["equilibrium"].get<bool>();
    }
    try {
        model::check_state(s.start_state, "start.state");
    } catch (const model::DomainError& e) {
        throw RunFileError(source + ": " + e.what());
    }
    if (doc.contains("perturbation")) s.perturbation = r.vector8<model::StateVector>(doc["perturbation"], "perturbation");
    if (doc.contains("controls")) {
        const json& c = doc["controls"];
        if (!c.is_array()) r.fail("controls", "must be an array of {\"at\": t, \"set\": {parameter: value}}");
        double last = 0.0;
        for (std::size_t i = 0; i < c.size(); ++i) {
            const std::string w = "controls[" + std::to_string(i) + "]";
            if (!c[i].is_object()) r.fail(w, "must be {\"at\": t, \"set\": {parameter: value}}");
            r.only(c[i], {"at", "set"}, w + ".");
            ControlStep step;
            step.at = r.number(r.need(c[i], "at", w + "."), w + ".at", 0.0, 1e6);
            if (step.at < last) r.fail(w + ".at", "steps must be in time order");
            last = step.at;
            const json& set = r.need(c[i], "set", w + ".");
            if (!set.is_object() || set.empty()) r.fail(w + ".set", "must be an object of parameter: value");
            for (const auto& item : set.items()) {
                const std::string field = w + ".set." + item.key();
                step.set.emplace_back(parameter_index(item.key(), source + ": " + w + ".set"), r.number(item.value(), field));
                r.physical(step.set.back().first, step.set.back().second, field, s.outside_physical_range);
            }
            s.controls.push_back(step);
        }
    }
    s.duration = r.number(r.need(doc, "duration", ""), "duration", 1e-6, 1e5);
    if (doc.contains("output_step")) s.output_step = r.number(doc["output_step"], "output_step", 1e-4, s.duration);
    if (const double rows = s.duration / s.output_step; rows > kMaxSimulationRows) {
        std::ostringstream os;
        os << "duration " << s.duration << " s / output_step " << s.output_step << " s = " << rows
           << " output rows; the limit is " << kMaxSimulationRows << " (raise output_step or shorten the duration)";
        r.fail("output_step", os.str());
    }
    if (doc.contains("tolerance")) {
        const json& t = doc["tolerance"];
        r.only(t, {"absolute", "relative"}, "tolerance.");
        if (t.contains("absolute")) s.abs_tolerance = r.number(t["absolute"], "tolerance.absolute", 1e-14, 1e-2);
        if (t.contains("relative")) s.rel_tolerance = r.number(t["relative"], "tolerance.relative", 1e-14, 1e-2);
    }
    if (doc.contains("alpha_extrapolation_deg"))
        s.alpha_extrapolation_deg = r.number(doc["alpha_extrapolation_deg"], "alpha_extrapolation_deg", 0, 90);
    if (doc.contains("recovery")) {
        const json& rc = doc["recovery"];
        r.only(rc, {"alpha_below_deg", "yaw_rate_below", "hold_s"}, "recovery.");
        if (rc.contains("alpha_below_deg")) s.recovery.alpha_below_deg = r.number(rc["alpha_below_deg"], "recovery.alpha_below_deg", -20, 90);
        if (rc.contains("yaw_rate_below")) s.recovery.yaw_rate_below = r.number(rc["yaw_rate_below"], "recovery.yaw_rate_below", 0, 10);
        if (rc.contains("hold_s")) s.recovery.hold_s = r.number(rc["hold_s"], "recovery.hold_s", 0, 1e4);
    }
    return s;
}

SimulationSpec read_simulation_file(const std::filesystem::path& path) {
    return parse_simulation(read_json_file(path), source_name(path));
}

SimulationResult simulate(const SimulationSpec& spec) {
    SimulationResult out;
    out.spec = spec;
    const model::FastModel model(spec.variant);
    model::ParamVector params = spec.start_params;
    model::StateVector u0 = spec.start_state;
    if (spec.start_at_equilibrium) {
        const EquilibriumProblem problem(model, params, model::kElevatorDeg);
        u0 = engine::solve_equilibrium(problem, u0, params[model::kElevatorDeg]);
    }
    u0 += spec.perturbation;

    State x;
    for (int i = 0; i < 8; ++i) x[i] = u0[i];
    auto rhs = [&](const State& s, State& dsdt, double) {
        const model::StateVector f = model.rhs(to_vector(s), params);
        for (int i = 0; i < 8; ++i) dsdt[i] = f[i];
    };

    // Event state carried across steps and segments.
    const auto& rec = spec.recovery;
    auto recovered = [&](const State& s) {
        return s[model::kAlphaDeg] < rec.alpha_below_deg && std::abs(s[model::kYawRate]) < rec.yaw_rate_below;
    };
    bool in_recovery = recovered(x), recovery_reported = false;
    double recovery_since = 0.0;
    State recovery_state = x;
    auto spin_direction = [](const State& s) {
        if (s[model::kAlphaDeg] <= 45.0 || std::abs(s[model::kYawRate]) <= 0.5) return 0;
        return s[model::kYawRate] > 0 ? 1 : -1;
    };
    int last_spin = spin_direction(x);
    double last_dalpha = 0.0;
    // Sustained oscillation: alpha's extrema, and the peak-to-trough amplitude and period of each
    // cycle from one maximum to the next.
    double last_max = NAN, last_max_t = NAN, min_since = NAN;
    std::vector<double> amplitudes, periods;
    bool limit_cycle_reported = false;
    // Above alpha 90 deg: the fits extrapolated.
    const double alpha_extra = spec.alpha_extrapolation_deg;
    auto above_fits = [](const State& s) { return s[model::kAlphaDeg] > model::kAlphaMaxDeg; };
    bool above = above_fits(x);
    double above_since = 0.0;
    {
        State d;
        rhs(x, d, 0.0);
        last_dalpha = d[model::kAlphaDeg];
    }

    auto add_event = [&](const std::string& type, double t, const State& s, std::string note = {}) {
        out.events.push_back({type, t, to_vector(s), std::move(note)});
    };

    // Output grid.
    const long n_out = static_cast<long>(std::floor(spec.duration / spec.output_step + 1e-9)) + 1;
    long next_out = 0;
    auto emit_until = [&](const auto& dense, double t_end) {
        State xo;
        while (next_out < n_out && next_out * spec.output_step <= t_end + 1e-12) {
            const double t = next_out * spec.output_step;
            dense.calc_state(t, xo);
            out.t.push_back(t);
            out.x.push_back(to_vector(xo));
            ++next_out;
        }
    };

    // Segments between control steps.
    std::vector<double> bounds = {0.0};
    for (const auto& c : spec.controls)
        if (c.at > 0.0 && c.at < spec.duration) bounds.push_back(c.at);
    bounds.push_back(spec.duration);
    std::size_t next_control = 0;
    auto apply_controls_at = [&](double t) {
        while (next_control < spec.controls.size() && spec.controls[next_control].at <= t + 1e-12) {
            std::string note;
            for (const auto& [k, v] : spec.controls[next_control].set) {
                params[k] = v;
                char buf[96];
                std::snprintf(buf, sizeof buf, "%s%s = %g", note.empty() ? "" : ", ", std::string(model::kParamNames[k]).c_str(), v);
                note += buf;
            }
            add_event("control", t, x, note);
            ++next_control;
        }
    };

    double t = 0.0;
    for (std::size_t seg = 0; seg + 1 < bounds.size() && out.completed; ++seg) {
        apply_controls_at(bounds[seg]);
        const double t_end = bounds[seg + 1];
        auto dense = odeint::make_dense_output(spec.abs_tolerance, spec.rel_tolerance, odeint::runge_kutta_dopri5<State>());
        dense.initialize(x, t, std::min(1e-3, t_end - t));
        if (seg == 0) {  // the start itself (the dense output has no step to interpolate yet)
            out.t.push_back(0.0);
            out.x.push_back(to_vector(x));
            next_out = 1;
        }
        while (dense.current_time() < t_end - 1e-12) {
            // Never step past the segment's end: the right-hand side changes there.
            if (dense.current_time() + dense.current_time_step() > t_end) {
                dense.initialize(dense.current_state(), dense.current_time(), t_end - dense.current_time());
            }
            const auto [ta, tb] = dense.do_step(rhs);
            ++out.steps;
            State xb = dense.current_state();
            const bool above_before = above;
            if (const std::string why = domain_violation(xb, alpha_extra); !why.empty()) {
                const double te = locate(dense, ta, tb, [&](const State& s) { return !domain_violation(s, alpha_extra).empty(); });
                emit_until(dense, te);
                State xe;
                dense.calc_state(te, xe);
                add_event("domain_exit", te, xe, why);
                out.completed = false;
                if (alpha_extra > 0 && (above_before || above_fits(xe))) ++out.extrapolated_steps;
                x = xe;
                t = te;
                break;
            }
            emit_until(dense, std::min(tb, t_end));
            // Above alpha 90 deg (only reachable with alpha_extrapolation_deg > 0): each entry and
            // return is an event, and every step that spends time there is counted.
            const bool above_now = above_fits(xb);
            if (above_now != above_before) {
                const double tx = locate(dense, ta, tb, [&](const State& s) { return above_fits(s) == above_now; });
                State xx;
                dense.calc_state(tx, xx);
                if (above_now) {
                    above_since = tx;
                    add_event("extrapolation_start", tx, xx, "alpha above 90 deg: the fits are extrapolated beyond their data");
                } else {
                    out.extrapolated_time += tx - above_since;
                    add_event("extrapolation_end", tx, xx, "alpha back below 90 deg");
                }
            }
            if (above_now || above_before) ++out.extrapolated_steps;
            above = above_now;
            // Recovery: entry into the recovered region, confirmed when held for hold_s.
            const bool now = recovered(xb);
            if (now && !in_recovery) {
                recovery_since = locate(dense, ta, tb, recovered);
                dense.calc_state(recovery_since, recovery_state);
            }
            in_recovery = now;
            if (in_recovery && !recovery_reported && tb - recovery_since >= rec.hold_s) {
                char buf[160];
                std::snprintf(buf, sizeof buf, "out of the spin: alpha below %g deg and |r| below %g rad/s from here, held for %g s",
                              rec.alpha_below_deg, rec.yaw_rate_below, rec.hold_s);
                add_event("recovery", recovery_since, recovery_state, buf);
                recovery_reported = true;
            }
            // A spin (alpha above 45 deg, |r| above 0.5 rad/s) the other way from the last one.
            const int spin_now = spin_direction(xb);
            if (spin_now != 0 && last_spin != 0 && spin_now != last_spin) {
                const double tc = locate(dense, ta, tb, [&](const State& s) { return spin_direction(s) == spin_now; });
                State xc;
                dense.calc_state(tc, xc);
                add_event("spin_direction_change", tc, xc, spin_now > 0 ? "now a right spin" : "now a left spin");
            }
            if (spin_now != 0) last_spin = spin_now;
            // Alpha's extrema (d alpha/dt changing sign). A limit cycle is a sustained oscillation:
            // three successive cycles (maximum to maximum) whose peak-to-trough amplitudes are at
            // least kMinAmplitude and agree to kAmplitudeAgreement, so that an oscillation decaying
            // to an equilibrium (or growing away) does not count. 0.5 deg is far above the
            // integration error and small against the sustained oscillations these runs show (the
            // wing rock after a recovery: 11-13 deg peak to trough).
            constexpr double kMinAmplitude = 0.5, kAmplitudeAgreement = 0.02;
            State db;
            rhs(xb, db, tb);
            const bool is_max = last_dalpha > 0 && db[model::kAlphaDeg] <= 0;
            const bool is_min = last_dalpha < 0 && db[model::kAlphaDeg] >= 0;
            if (is_max || is_min) {
                const double te = locate(dense, ta, tb, [&](const State& s) {
                    State d;
                    rhs(s, d, 0.0);
                    return is_max ? d[model::kAlphaDeg] <= 0 : d[model::kAlphaDeg] >= 0;
                });
                State xm;
                dense.calc_state(te, xm);
                const double a = xm[model::kAlphaDeg];
                if (is_min) {
                    min_since = std::isnan(min_since) ? a : std::min(min_since, a);
                } else {
                    if (!std::isnan(last_max) && !std::isnan(min_since)) {
                        amplitudes.push_back(0.5 * (last_max + a) - min_since);
                        periods.push_back(te - last_max_t);
                    }
                    last_max = a;
                    last_max_t = te;
                    min_since = NAN;
                    const std::size_t n = amplitudes.size();
                    if (!limit_cycle_reported && n >= 3) {
                        const double lo = std::min({amplitudes[n - 3], amplitudes[n - 2], amplitudes[n - 1]});
                        const double hi = std::max({amplitudes[n - 3], amplitudes[n - 2], amplitudes[n - 1]});
                        if (lo >= kMinAmplitude && hi - lo <= kAmplitudeAgreement * hi) {
                            char buf[160];
                            std::snprintf(buf, sizeof buf,
                                          "sustained oscillation: three successive alpha cycles of amplitude %.3g deg "
                                          "(peak to trough, agreeing to 2 %%), period %.3g s",
                                          amplitudes[n - 1], periods[n - 1]);
                            add_event("limit_cycle", te, xm, buf);
                            limit_cycle_reported = true;
                        }
                    }
                }
            }
            last_dalpha = db[model::kAlphaDeg];
        }
        if (out.completed) {
            x = dense.current_state();
            t = t_end;
        }
    }
    if (above) out.extrapolated_time += t - above_since;
    std::string end_note = out.completed ? "" : "stopped at the domain exit";
    if (out.extrapolated_steps > 0) {
        char buf[192];
        std::snprintf(buf, sizeof buf, "%s%ld steps (%.4g s) above alpha 90 deg, the fits extrapolated beyond their data",
                      end_note.empty() ? "" : "; ", out.extrapolated_steps, out.extrapolated_time);
        end_note += buf;
    }
    for (const auto& xo : out.x) out.alpha_max = std::max(out.alpha_max, xo[model::kAlphaDeg]);
    add_event("end", t, x, end_note);
    return out;
}

const SimulationEvent* first_event(const SimulationResult& r, const std::string& type) {
    for (const auto& e : r.events)
        if (e.type == type) return &e;
    return nullptr;
}

void write_simulation_outputs(const SimulationResult& r, const std::filesystem::path& dir) {
    std::ostringstream csv;
    csv << "t,alpha,beta,p,q,r,theta,phi,V_over_1000\n";
    char buf[48];
    for (std::size_t i = 0; i < r.t.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%.17g", r.t[i]);
        csv << buf;
        for (int k = 0; k < 8; ++k) {
            std::snprintf(buf, sizeof buf, ",%.17g", r.x[i][k]);
            csv << buf;
        }
        csv << '\n';
    }
    json events = json::array();
    for (const auto& e : r.events) {
        json st = json::array();
        for (int k = 0; k < 8; ++k) st.push_back(e.state[k]);
        events.push_back({{"type", e.type}, {"t", e.t}, {"state", st}, {"note", e.note}});
    }
    std::filesystem::create_directories(dir);
    io::write_files_checked({{dir / "history.csv", csv.str()}, {dir / "events.json", events.dump(1) + "\n"}});
}

}  // namespace f15::aircraft
