#pragma once
// The model's domain: where the curve fits and the equations of motion are defined. Every entry
// point that takes states or parameters from outside (files, the command line) checks them here.
#include <stdexcept>
#include <string>

#include "f15/model/types.hpp"

namespace f15::model {

// Raised for an input outside the model; what() names the field, the value and the allowed range.
class DomainError : public std::invalid_argument {
public:
    DomainError(std::string field, double value, std::string allowed);
    const std::string& field() const { return field_; }
    double value() const { return value_; }
    const std::string& allowed() const { return allowed_; }

private:
    std::string field_;
    double value_;
    std::string allowed_;
};

inline constexpr double kAlphaMinDeg = -20.0;  // the curve fits' data range (spec section 13)
inline constexpr double kAlphaMaxDeg = 90.0;
// |theta| below 90 deg (F(7) divides by cos theta); the margin keeps tan(theta) finite.
inline constexpr double kThetaLimitDeg = 89.999;

// Speed bounds. The equations divide by V and square it: below 1 ft/s the gravity terms G/V
// overflow any step (the fuzzer found 1e-160 ft/s accepted under a plain V > 0), and above
// 10,000 ft/s nothing is flight. The thesis's lowest equilibria are near 13 ft/s (T1 at alpha 90).
inline constexpr double kSpeedMinKfps = 0.001;
inline constexpr double kSpeedMaxKfps = 10.0;

// Throws DomainError for a non-finite entry, alpha outside [-20, 90] deg, |theta| >= 89.999 deg or
// V outside [1, 10,000] ft/s. `where` prefixes the field name (e.g. "state" gives "state[0] (alpha)").
void check_state(const StateVector& u, const std::string& where = "state");
void check_params(const ParamVector& p, const std::string& where = "params");

}  // namespace f15::model
