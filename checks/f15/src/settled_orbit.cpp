#include "f15/aircraft/settled_orbit.hpp"

#include <cmath>
#include <string>

namespace f15::aircraft {
namespace {

// Catmull-Rom cubic through the uniform output grid at time t (third-order accurate; the
// collocation corrector removes what is left).
engine::Vector state_at(const SimulationResult& r, double t) {
    const double dt = r.t[1] - r.t[0];
    const long n = static_cast<long>(r.t.size());
    long i = static_cast<long>(std::floor((t - r.t[0]) / dt));
    i = std::max(1L, std::min(i, n - 3));
    const double s = (t - r.t[i]) / dt;
    const auto& p0 = r.x[i - 1];
    const auto& p1 = r.x[i];
    const auto& p2 = r.x[i + 1];
    const auto& p3 = r.x[i + 2];
    const model::StateVector v =
        0.5 * (2.0 * p1 + (p2 - p0) * s + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * s * s + (3.0 * p1 - p0 - 3.0 * p2 + p3) * s * s * s);
    return engine::Vector(v);
}

}  // namespace

SettledOrbit settled_orbit(const SimulationResult& r, int samples) {
    const std::string who = r.spec.source + ": ";
    const auto* event = first_event(r, "limit_cycle");
    if (!event)
        throw std::runtime_error(who + "the simulation reports no limit cycle (no limit_cycle event: three alpha cycles of at "
                                       "least 0.5 deg agreeing to 2 %), so there is no orbit to start from");
    // Alpha's maxima on the grid after the event, each refined by the parabola through its
    // neighbours.
    const double dt = r.t[1] - r.t[0];
    std::vector<double> maxima;
    for (std::size_t i = 1; i + 1 < r.t.size(); ++i) {
        if (r.t[i] < event->t) continue;
        const double a0 = r.x[i - 1][model::kAlphaDeg], a1 = r.x[i][model::kAlphaDeg], a2 = r.x[i + 1][model::kAlphaDeg];
        if (!(a1 > a0 && a1 >= a2)) continue;
        const double curvature = a0 - 2.0 * a1 + a2;
        maxima.push_back(r.t[i] + (curvature < 0 ? 0.5 * dt * (a0 - a2) / curvature : 0.0));
    }
    if (maxima.size() < 2)
        throw std::runtime_error(who + "fewer than two alpha maxima after the limit_cycle event at t = " + std::to_string(event->t) +
                                 " s: run the simulation longer");
    SettledOrbit o;
    o.t0 = maxima[maxima.size() - 2];
    o.period = maxima.back() - o.t0;
    if (o.period < 8 * dt)
        throw std::runtime_error(who + "the period " + std::to_string(o.period) + " s spans fewer than 8 output steps: lower output_step");
    for (int k = 0; k < samples; ++k) o.samples.push_back(state_at(r, o.t0 + o.period * k / samples));
    o.params = params_at_end(r.spec);
    return o;
}

model::ParamVector params_at_end(const SimulationSpec& spec) {
    model::ParamVector p = spec.start_params;
    for (const auto& c : spec.controls)
        if (c.at <= spec.duration)
            for (const auto& [index, value] : c.set) p[index] = value;
    return p;
}

}  // namespace f15::aircraft
