#include "f15/model/domain.hpp"

#include <cmath>
#include <sstream>

namespace f15::model {

namespace {
std::string message(const std::string& field, double value, const std::string& allowed) {
    std::ostringstream os;
    os.precision(17);
    os << field << " = " << value << " is outside the model: allowed " << allowed;
    return os.str();
}
std::string label(const std::string& where, int i, std::string_view name) {
    return where + "[" + std::to_string(i) + "] (" + std::string(name) + ")";
}
}  // namespace

DomainError::DomainError(std::string field, double value, std::string allowed)
    : std::invalid_argument(message(field, value, allowed)),
      field_(std::move(field)), value_(value), allowed_(std::move(allowed)) {}

void check_state(const StateVector& u, const std::string& where) {
    for (int i = 0; i < kStates; ++i) {
        if (!std::isfinite(u[i])) throw DomainError(label(where, i, kStateNames[i]), u[i], "a finite number");
    }
    if (u[kAlphaDeg] < kAlphaMinDeg || u[kAlphaDeg] > kAlphaMaxDeg) {
        throw DomainError(label(where, kAlphaDeg, "alpha"), u[kAlphaDeg], "-20 <= alpha <= 90 deg");
    }
    if (std::abs(u[kThetaDeg]) >= kThetaLimitDeg) {
        throw DomainError(label(where, kThetaDeg, "theta"), u[kThetaDeg], "|theta| < 89.999 deg (tan theta)");
    }
    if (!(u[kSpeedKfps] >= kSpeedMinKfps && u[kSpeedKfps] <= kSpeedMaxKfps)) {
        throw DomainError(label(where, kSpeedKfps, "V/1000"), u[kSpeedKfps], "0.001 <= V/1000 <= 10 (1 to 10,000 ft/s)");
    }
}

void check_params(const ParamVector& p, const std::string& where) {
    for (int i = 0; i < kParams; ++i) {
        if (!std::isfinite(p[i])) throw DomainError(label(where, i, kParamNames[i]), p[i], "a finite number");
    }
}

}  // namespace f15::model
