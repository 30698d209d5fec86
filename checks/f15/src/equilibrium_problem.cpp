#include "f15/aircraft/equilibrium_problem.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "f15/model/domain.hpp"
#include "f15/model/generated_slots.hpp"

namespace f15::aircraft {
namespace {

constexpr double kDegrad = 57.29577951;  // the listing's

struct Boundary {
    const char* what;
    int state;     // which state it is a boundary of (alpha or beta, in degrees), or -1: a parameter
    double value_deg;
    int param = -1;  // with state -1: which parameter (a kink only where that one is swept)
};
constexpr int kRudder = 1, kAileron = 2;  // model::kParamNames

// Every place where the model's right-hand side is not smooth in the states: the piece
// boundaries of the generated families, plus the hand-written constructs (spec section 7).
const std::vector<Boundary>& boundaries() {
    static const std::vector<Boundary> all = [] {
        std::vector<Boundary> b;
        for (const auto& bp : model::generated::kBreakpoints) {
            const bool alpha = std::string(bp.variable) == "RAL";
            b.push_back({bp.family, alpha ? 0 : 1, alpha ? bp.value * kDegrad : bp.value});
        }
        b.push_back({"CFX blend", 0, 20.0});
        b.push_back({"CFX blend", 0, 30.0});
        for (double a : {10.0, 12.0, 40.0, 45.0}) b.push_back({"CMMQ_NEW", 0, a});
        b.push_back({"CYRB", 0, 0.6108652 * kDegrad});
        b.push_back({"CYRB", 1, -0.0872665 * kDegrad});
        b.push_back({"CYRB", 1, 0.1745329 * kDegrad});
        b.push_back({"CNRB", 0, 0.69813 * kDegrad});
        b.push_back({"CNRB", 1, -0.174532 * kDegrad});
        b.push_back({"CNRB", 1, 0.34906 * kDegrad});
        // The magnitudes the fits take (spec section 3): kinks of the Jacobian at zero. The
        // symmetric branch lies exactly on beta = 0, on one side of its kink throughout.
        b.push_back({"|beta| in CFY1, CML1, CMN1", 1, 0.0});
        b.push_back({"|rudder| in CYDRD, CLDRD, CNDRD", -1, 0.0, kRudder});
        b.push_back({"|aileron| in CNDAD", -1, 0.0, kAileron});
        if (b.size() > 64) throw std::logic_error("smooth_piece: more than 64 breakpoints");
        return b;
    }();
    return all;
}

}  // namespace

EquilibriumProblem::EquilibriumProblem(model::FastModel model, model::ParamVector held, int swept_parameter)
    : model_(std::move(model)), held_(held), swept_(swept_parameter) {}

model::ParamVector EquilibriumProblem::params_at(double lambda) const {
    model::ParamVector p = held_;
    p[swept_] = lambda;
    return p;
}

engine::Vector EquilibriumProblem::f(const engine::Vector& u, double lambda) const {
    return model_.rhs(model::StateVector(u), params_at(lambda));
}

void EquilibriumProblem::jacobians(const engine::Vector& u, double lambda, engine::Vector& f, engine::Matrix& fu,
                                   engine::Vector& flambda) const {
    model::Jacobians jac;
    f = model_.rhs_and_jacobians(model::StateVector(u), params_at(lambda), jac);
    fu = jac.states;
    flambda = jac.params.col(swept_);
}

std::optional<std::string> EquilibriumProblem::outside_domain(const engine::Vector& u, double lambda) const {
    try {
        model::check_state(model::StateVector(u));
        model::check_params(params_at(lambda));
    } catch (const model::DomainError& e) {
        return std::string(e.what());
    }
    return std::nullopt;
}

std::uint64_t EquilibriumProblem::smooth_piece(const engine::Vector& u, double lambda) const {
    std::uint64_t bits = 0;
    const auto& b = boundaries();
    for (std::size_t i = 0; i < b.size() && i < 64; ++i) {
        const bool parameter = b[i].state < 0;
        if (parameter && b[i].param != swept_) continue;  // a held parameter crosses nothing
        if ((parameter ? lambda : u[b[i].state]) >= b[i].value_deg) bits |= (std::uint64_t{1} << i);
    }
    return bits;
}

std::string EquilibriumProblem::describe_breakpoint(std::uint64_t a, std::uint64_t b) const {
    std::ostringstream os;
    os.precision(6);
    const auto& all = boundaries();
    bool first = true;
    for (std::size_t i = 0; i < all.size() && i < 64; ++i) {
        if (((a ^ b) >> i) & 1u) {
            const std::string_view name = all[i].state == 0   ? "alpha"
                                          : all[i].state == 1 ? "beta"
                                                              : model::kParamNames[all[i].param];
            os << (first ? "" : ", ") << name << " = " << all[i].value_deg << " deg (" << all[i].what << ")";
            first = false;
        }
    }
    return first ? std::string("a curve-fit breakpoint") : os.str();
}

}  // namespace f15::aircraft
