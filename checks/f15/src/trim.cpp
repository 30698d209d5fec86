#include "f15/aircraft/trim.hpp"

#include <Eigen/Dense>
#include <sstream>

#include "f15/engine/continuation.hpp"

namespace f15::aircraft {

Trim solve_trim(const model::FastModel& model, const TrimSpec& spec, const model::ParamVector& params) {
    // Unknowns: the six states other than phi and V, then the free controls.
    constexpr int kFreeStates[] = {model::kAlphaDeg, model::kBetaDeg, model::kRollRate,
                                   model::kPitchRate, model::kYawRate, model::kThetaDeg};
    const int n = 6 + static_cast<int>(spec.free_controls.size());
    Trim t{spec.guess, params};
    t.state[model::kSpeedKfps] = spec.speed_fps / 1000.0;
    t.state[model::kPhiDeg] = spec.bank_deg;
    double residual = 0.0;
    for (int it = 0; it < 60; ++it) {
        model::Jacobians jac;
        const model::StateVector f = model.rhs_and_jacobians(t.state, t.params, jac);
        residual = f.lpNorm<Eigen::Infinity>();
        if (residual < 1e-11) return t;
        Eigen::MatrixXd J(8, n);
        for (int k = 0; k < 6; ++k) J.col(k) = jac.states.col(kFreeStates[k]);
        for (int k = 6; k < n; ++k) J.col(k) = jac.params.col(spec.free_controls[k - 6]);
        const Eigen::VectorXd step = J.colPivHouseholderQr().solve(-f);
        // Limit each step to a few degrees so a poor guess cannot throw alpha out of the fits.
        const double scale = std::min(1.0, 5.0 / std::max(1e-300, step.lpNorm<Eigen::Infinity>()));
        for (int k = 0; k < 6; ++k) t.state[kFreeStates[k]] += scale * step[k];
        for (int k = 6; k < n; ++k) t.params[spec.free_controls[k - 6]] += scale * step[k];
    }
    std::ostringstream os;
    os << "trim: no equilibrium found at " << spec.speed_fps << " ft/s, bank " << spec.bank_deg
       << " deg (|F|_inf = " << residual << " after 60 Gauss-Newton iterations)";
    throw engine::ConvergenceError(os.str());
}

}  // namespace f15::aircraft
