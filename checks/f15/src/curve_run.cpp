// Executes a two-parameter run: the start run, its special point nearest the requested value,
// the curve from it in one or both directions of the second parameter.
#include <chrono>
#include <cmath>
#include <limits>

#include "f15/aircraft/curve_run.hpp"
#include "f15/aircraft/two_parameter_problem.hpp"

namespace f15::aircraft {

int CurveRunResult::total_points() const {
    int n = 0;
    for (const auto& c : curves) n += static_cast<int>(c.curve.points.size());
    return n;
}

CurveRunResult run_curve(const CurveRunSpec& spec, const std::filesystem::path& start_run_dir) {
    const auto dir = start_run_dir.empty() ? std::filesystem::path(spec.source).parent_path() : start_run_dir;
    const auto path = dir / (spec.start_run + ".json");
    if (!std::filesystem::exists(path))
        throw RunFileError(spec.source + ": start.run: no equilibrium run file '" + path.string() + "'");
    const RunSpec start = read_run_file(path);
    return run_curve(spec, run_equilibrium(start));
}

CurveRunResult run_curve(const CurveRunSpec& spec, const RunResult& start_run) {
    const auto t0 = std::chrono::steady_clock::now();
    CurveRunResult result;
    result.spec = spec;
    result.start_run = start_run.spec;
    // The start run's values beyond the physical ranges are the curve's too (its outputs list them).
    for (const auto& f : start_run.spec.outside_physical_range)
        result.spec.outside_physical_range.push_back(spec.start_run + ".json: " + f);
    result.start_run_seconds = start_run.wall_seconds;
    result.first_parameter = start_run.spec.parameter;
    const int a = result.first_parameter, b = spec.second_parameter;
    if (a == b || (b == kThrustDifference && (a == model::kThrustLeftKlbf || a == model::kThrustRightKlbf)))
        throw RunFileError(spec.source + ": second_parameter: " + curve_parameter_name(b) +
                           " is not independent of the start run's parameter " + curve_parameter_name(a));

    // The start run's special point of the requested type nearest the requested value.
    const engine::SpecialPoint* best = nullptr;
    for (const auto& cb : start_run.branches)
        for (const auto& sp : cb.branch.special)
            if (sp.type == spec.start_type && (!best || std::abs(sp.lambda - spec.start_near) < std::abs(best->lambda - spec.start_near)))
                best = &sp;
    if (!best)
        throw RunFileError(spec.source + ": start.type: the run '" + spec.start_run + "' has no " +
                           engine::to_string(spec.start_type) + " point");
    result.start_point = *best;
    model::ParamVector held = start_run.start_params;
    held[a] = best->lambda;

    model::ModelVariant variant = start_run.spec.variant;
    if (needs_total_thrust(a, b) && variant.thrust != model::ThrustInput::total_thrust) {
        // Reading thrust as total and difference must not move the start point.
        const double total = held[model::kThrustLeftKlbf] + held[model::kThrustRightKlbf];
        if (std::abs(total - held[model::kTotalThrustKlbf]) > 1e-9)
            throw RunFileError(spec.source + ": second_parameter: " + curve_parameter_name(b) +
                               " reads thrust as PAR(8) split about PAR(4) - PAR(5), but the start run holds PAR(8) = " +
                               std::to_string(held[model::kTotalThrustKlbf]) + " against PAR(4) + PAR(5) = " +
                               std::to_string(total));
        variant.thrust = model::ThrustInput::total_thrust;
    }
    result.held = held;
    result.variant = variant;
    const double b0 = TwoParameterEquilibriumProblem::value_of(held, b);
    if (b0 < spec.second_min || b0 > spec.second_max)
        throw RunFileError(spec.source + ": second_range: the start value " + std::to_string(b0) + " of " +
                           curve_parameter_name(b) + " lies outside the range");
    const TwoParameterEquilibriumProblem problem(model::FastModel(variant), held, a, b);

    for (int direction : {+1, -1}) {
        if ((direction > 0 && spec.direction == Direction::decreasing) || (direction < 0 && spec.direction == Direction::increasing))
            continue;
        // A start on a bound of the second parameter (a flameout: thrust difference = total) has
        // nothing to trace on the far side of it.
        if ((direction > 0 && b0 >= spec.second_max) || (direction < 0 && b0 <= spec.second_min)) continue;
        engine::CurveSettings s = spec.settings;
        s.direction = direction;
        const std::string origin = std::string("start, ") + (direction > 0 ? "increasing " : "decreasing ") + curve_parameter_name(b);
        ComputedCurve cc;
        cc.origin = origin;
        try {
            cc.curve = spec.start_type == engine::PointType::LP
                           ? engine::continue_fold_curve(problem, best->u, best->lambda, b0, s)
                           : engine::continue_hopf_curve(problem, best->u, best->lambda, b0, best->frequency, s);
        } catch (const engine::ConvergenceError& e) {
            cc.curve.kind = spec.start_type == engine::PointType::LP ? engine::CurveKind::fold : engine::CurveKind::hopf;
            cc.curve.stop_reason = std::string("could not start: ") + e.what();
            cc.curve.failed = true;
        }
        result.curves.push_back(std::move(cc));
    }
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

}  // namespace f15::aircraft
