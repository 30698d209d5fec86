#pragma once
// Calls the reference form with the fast form's vector types and variant.
#include <array>

#include "f15/model/types.hpp"
#include "f15/model/variant.hpp"
#include "f15/reference/model.hpp"

namespace f15::checks {

inline reference::Options reference_options(const model::ModelVariant& v) {
    reference::Options o;
    o.cmq = v.cmq == model::PitchDampingFit::baumann_old ? reference::PitchDampingFit::baumann_old
                                                         : reference::PitchDampingFit::mcdonnell_new;
    o.thrust = v.thrust == model::ThrustInput::total_thrust ? reference::ThrustInput::total_thrust
                                                            : reference::ThrustInput::per_engine;
    o.cndr_corrected = v.cndr_corrected;
    return o;
}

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
