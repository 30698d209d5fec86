#include "f15/aircraft/equilibrium_run.hpp"

#include <chrono>

#include "f15/aircraft/equilibrium_problem.hpp"
#include "f15/aircraft/trim.hpp"

namespace f15::aircraft {

int RunResult::total_points() const {
    int n = 0;
    for (const auto& b : branches) n += static_cast<int>(b.branch.points.size());
    return n;
}

RunResult run_equilibrium(const RunSpec& spec) {
    const auto t0 = std::chrono::steady_clock::now();
    RunResult result;
    result.spec = spec;
    const model::FastModel model(spec.variant);
    model::StateVector u0 = spec.start_state;
    model::ParamVector p0 = spec.start_params;
    if (spec.trim) {
        const Trim t = solve_trim(model, *spec.trim, spec.start_params);
        u0 = t.state;
        p0 = t.params;
    }
    const EquilibriumProblem problem(model, p0, spec.parameter);
    const double lambda0 = p0[spec.parameter];
    result.start_state = engine::solve_equilibrium(problem, u0, lambda0, spec.settings);
    result.start_params = p0;

    auto settings_towards = [&](int direction) {
        engine::ContinuationSettings s = spec.settings;
        s.direction = direction;
        return s;
    };
    if (spec.direction != Direction::decreasing) {
        result.branches.push_back({engine::continue_branch(problem, result.start_state, lambda0, settings_towards(+1)),
                                   "start, increasing " + std::string(model::kParamNames[spec.parameter])});
    }
    if (spec.direction != Direction::increasing) {
        result.branches.push_back({engine::continue_branch(problem, result.start_state, lambda0, settings_towards(-1)),
                                   "start, decreasing " + std::string(model::kParamNames[spec.parameter])});
    }
    if (spec.branch_switching) {
        // One level: the branches that cross the start branches at their branch points. A BP
        // met twice (from both start directions) is followed once.
        const std::size_t start_count = result.branches.size();
        std::vector<engine::Vector> seen;
        auto passed_through = [&](const engine::Vector& x) {
            for (std::size_t k = start_count; k < result.branches.size(); ++k) {
                for (const auto& other : result.branches[k].branch.special) {
                    if (other.type != engine::PointType::BP) continue;
                    engine::Vector y(9);
                    y << other.u, other.lambda;
                    if ((y - x).norm() < 1e-6 * (1 + x.norm())) return true;
                }
            }
            return false;
        };
        const std::size_t start_branches = start_count;
        for (std::size_t bi = 0; bi < start_branches; ++bi) {
            const auto specials = result.branches[bi].branch.special;
            int bp_index = 0;
            for (const auto& sp : specials) {
                if (sp.type != engine::PointType::BP || sp.switch_direction.size() == 0) continue;
                engine::Vector x(9);
                x << sp.u, sp.lambda;
                bool dup = false;
                for (const auto& s : seen) dup = dup || (s - x).norm() < 1e-6 * (1 + x.norm());
                const int this_bp = bp_index++;
                if (dup) continue;
                seen.push_back(x);
                for (double sign : {+1.0, -1.0}) {
                    if (static_cast<int>(result.branches.size()) >= spec.max_branches) break;
                    // A switched branch that already passed through this BP (a loop joining two
                    // branch points) covers both of its directions: do not trace it again.
                    if (passed_through(x)) continue;
                    if (sign < 0 && !result.branches.empty() && result.branches.back().branch.stop_reason.rfind("closed loop", 0) == 0 &&
                        result.branches.back().origin.find("BP " + std::to_string(this_bp) + " of branch " + std::to_string(bi)) == 0) {
                        continue;  // the + side closed on itself through this BP: it was the whole loop
                    }
                    const engine::Vector dir = sign * sp.switch_direction;
                    const double h = spec.settings.ds;
                    try {
                        result.branches.push_back(
                            {engine::continue_branch(problem, sp.u + h * dir.head(8), sp.lambda + h * dir[8],
                                                     spec.settings, &dir, &x),
                             "BP " + std::to_string(this_bp) + " of branch " + std::to_string(bi) +
                                 (sign > 0 ? ", +" : ", -")});
                    } catch (const engine::ConvergenceError& e) {
                        engine::Branch failed;
                        failed.stop_reason = std::string("branch switching failed: ") + e.what();
                        failed.failed = true;
                        result.branches.push_back({failed, "BP " + std::to_string(this_bp) + " of branch " +
                                                               std::to_string(bi) + (sign > 0 ? ", +" : ", -")});
                    }
                }
            }
        }
    }
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

}  // namespace f15::aircraft
