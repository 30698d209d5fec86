#pragma once
// The F-15 model as the engine sees it: the 8 states, one parameter swept, the others held.
#include <string>

#include "f15/engine/problem.hpp"
#include "f15/model/fast_model.hpp"

namespace f15::aircraft {

class EquilibriumProblem : public engine::Problem {
public:
    EquilibriumProblem(model::FastModel model, model::ParamVector held, int swept_parameter);

    int dimension() const override { return model::kStates; }
    engine::Vector f(const engine::Vector& u, double lambda) const override;
    void jacobians(const engine::Vector& u, double lambda, engine::Vector& f, engine::Matrix& fu,
                   engine::Vector& flambda) const override;
    // alpha outside [-20, 90] deg (the curve fits' data), |theta| >= 89.999 deg, V outside [1, 10,000] ft/s.
    std::optional<std::string> outside_domain(const engine::Vector& u, double lambda) const override;
    // Bit i set when the state is above breakpoint i (alpha breakpoints of the fits, beta bands).
    std::uint64_t smooth_piece(const engine::Vector& u, double lambda) const override;
    std::string describe_breakpoint(std::uint64_t a, std::uint64_t b) const override;

    model::ParamVector params_at(double lambda) const;
    int swept_parameter() const { return swept_; }
    const model::FastModel& model() const { return model_; }

private:
    model::FastModel model_;
    model::ParamVector held_;
    int swept_;
};

}  // namespace f15::aircraft
