#pragma once
// Calls the reference form with the fast form's vector types and variant.
#include <array>

#include "f15/model/types.hpp"
#include "f15/model/variant.hpp"
#include "f15/aircraft/reference_options.hpp"

namespace f15::checks {

using aircraft::reference_options;

template <class T = long double>
std::array<T, 8> reference_rhs(const model::StateVector& u, const model::ParamVector& p,
                               const model::ModelVariant& v, reference::Coefficients<T>* c = nullptr) {
    std::array<T, 8> U, PAR;
    for (int i = 0; i < 8; ++i) {
        U[i] = T(u[i]);
        PAR[i] = T(p[i]);
    }
    return reference::FUNX(U, PAR, reference_options(v), c);
}

}  // namespace f15::checks
