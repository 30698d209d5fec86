#pragma once
// Value types at the model's boundary: the 8 states and 8 parameters in the listing's units.
#include <Eigen/Core>
#include <array>
#include <string_view>

namespace f15::model {

inline constexpr int kStates = 8;
inline constexpr int kParams = 8;

using StateVector = Eigen::Matrix<double, kStates, 1>;  // U(1..8)
using ParamVector = Eigen::Matrix<double, kParams, 1>;  // PAR(1..8)
using StateJacobian = Eigen::Matrix<double, kStates, kStates>;  // dF/dU
using ParamJacobian = Eigen::Matrix<double, kStates, kParams>;  // dF/dPAR

// U(1..8): alpha deg, beta deg, p q r rad/s (body), theta deg, phi deg, V/1000 (1000 ft/s).
enum State : int { kAlphaDeg, kBetaDeg, kRollRate, kPitchRate, kYawRate, kThetaDeg, kPhiDeg, kSpeedKfps };
// PAR(1..8): elevator, rudder, aileron deg; left, right engine 1000 lbf; pitch, yaw vector deg;
// total thrust 1000 lbf (read only in ThrustInput::total_thrust, AUTO's ICP = 8).
enum Param : int {
    kElevatorDeg, kRudderDeg, kAileronDeg, kThrustLeftKlbf, kThrustRightKlbf,
    kPitchVectorDeg, kYawVectorDeg, kTotalThrustKlbf
};

inline constexpr std::array<std::string_view, kStates> kStateNames = {
    "alpha", "beta", "p", "q", "r", "theta", "phi", "V/1000"};
inline constexpr std::array<std::string_view, kParams> kParamNames = {
    "elevator", "rudder", "aileron", "thrust_left", "thrust_right",
    "pitch_vector", "yaw_vector", "total_thrust"};

// The six body-axis totals of COEFF (aerodynamic plus thrust).
struct Coefficients {
    double CX, CY, CZ, CLM, CMM, CNM;
};

}  // namespace f15::model
