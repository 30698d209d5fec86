#pragma once
// The reference form's options for a fast-form variant (the two forms keep their own option
// types: each floor knows nothing of the other).
#include "f15/model/variant.hpp"
#include "f15/reference/model.hpp"

namespace f15::aircraft {

inline reference::Options reference_options(const model::ModelVariant& v) {
    reference::Options o;
    o.cmq = v.cmq == model::PitchDampingFit::baumann_old ? reference::PitchDampingFit::baumann_old
                                                         : reference::PitchDampingFit::mcdonnell_new;
    o.thrust = v.thrust == model::ThrustInput::total_thrust ? reference::ThrustInput::total_thrust
                                                            : reference::ThrustInput::per_engine;
    o.cndr_corrected = v.cndr_corrected;
    return o;
}

}  // namespace f15::aircraft
