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

// Outside the model's domain: the reason, else empty.
std::string domain_violation(const State& s) {
    if (!(s[model::kAlphaDeg] >= model::kAlphaMinDeg && s[model::kAlphaDeg] <= model::kAlphaMaxDeg)) return "alpha left [-20, 90] deg";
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
                 "duration", "output_step", "tolerance", "recovery", kAllowOutsidePhysicalRange}, "");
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
    std::vector<double> alpha_maxima;
    bool limit_cycle_reported = false;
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
            if (const std::string why = domain_violation(xb); !why.empty()) {
                const double te = locate(dense, ta, tb, [](const State& s) { return !domain_violation(s).empty(); });
                emit_until(dense, te);
                State xe;
                dense.calc_state(te, xe);
                add_event("domain_exit", te, xe, why);
                out.completed = false;
                x = xe;
                t = te;
                break;
            }
            emit_until(dense, std::min(tb, t_end));
            // Recovery: entry into the recovered region, confirmed when held for hold_s.
            const bool now = recovered(xb);
            if (now && !in_recovery) {
                recovery_since = locate(dense, ta, tb, recovered);
                dense.calc_state(recovery_since, recovery_state);
            }
            in_recovery = now;
            if (in_recovery && !recovery_reported && tb - recovery_since >= rec.hold_s) {
                add_event("recovery", recovery_since, recovery_state, "recovery definition held for " + std::to_string(rec.hold_s) + " s");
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
            // Alpha maxima (d alpha/dt from + to -): the amplitude settles into a limit cycle.
            State db;
            rhs(xb, db, tb);
            if (last_dalpha > 0 && db[model::kAlphaDeg] <= 0) {
                const double tm = locate(dense, ta, tb, [&](const State& s) {
                    State d;
                    rhs(s, d, 0.0);
                    return d[model::kAlphaDeg] <= 0;
                });
                State xm;
                dense.calc_state(tm, xm);
                alpha_maxima.push_back(xm[model::kAlphaDeg]);
                const std::size_t n = alpha_maxima.size();
                if (!limit_cycle_reported && n >= 3) {
                    const double a = alpha_maxima[n - 3], b = alpha_maxima[n - 2], c = alpha_maxima[n - 1];
                    const double spread = std::max({a, b, c}) - std::min({a, b, c});
                    if (spread <= 0.01 * std::abs(c) && spread > 1e-6) {
                        add_event("limit_cycle", tm, xm, "three successive alpha maxima within 1 %");
                        limit_cycle_reported = true;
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
    add_event("end", t, x, out.completed ? "" : "stopped at the domain exit");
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
    io::write_files_atomically({{dir / "history.csv", csv.str()}, {dir / "events.json", events.dump(1) + "\n"}});
}

}  // namespace f15::aircraft
