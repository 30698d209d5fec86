#pragma once
// Forward-mode dual number over the 16 model inputs (8 states, then 8 parameters). Used only for
// the assembly and the equations of motion; the coefficient families supply exact partials of
// their own, so a dual never runs through a polynomial.
#include <Eigen/Core>
#include <cmath>

namespace f15::model::detail {

inline constexpr int kInputs = 16;
using Gradient = Eigen::Matrix<double, kInputs, 1>;

struct Dual {
    double v = 0.0;
    Gradient g = Gradient::Zero();

    Dual() = default;
    Dual(double value) : v(value) {}  // NOLINT: constants promote implicitly
    Dual(double value, const Gradient& grad) : v(value), g(grad) {}
    static Dual input(double value, int index) {
        Dual d(value);
        d.g[index] = 1.0;
        return d;
    }
};

inline Dual operator+(const Dual& a, const Dual& b) { return {a.v + b.v, a.g + b.g}; }
inline Dual operator-(const Dual& a, const Dual& b) { return {a.v - b.v, a.g - b.g}; }
inline Dual operator-(const Dual& a) { return {-a.v, -a.g}; }
inline Dual operator*(const Dual& a, const Dual& b) { return {a.v * b.v, b.v * a.g + a.v * b.g}; }
inline Dual operator/(const Dual& a, const Dual& b) {
    const double inv = 1.0 / b.v;
    const double q = a.v * inv;
    return {q, (a.g - q * b.g) * inv};
}
inline Dual operator+(const Dual& a, double b) { return {a.v + b, a.g}; }
inline Dual operator+(double a, const Dual& b) { return {a + b.v, b.g}; }
inline Dual operator-(const Dual& a, double b) { return {a.v - b, a.g}; }
inline Dual operator-(double a, const Dual& b) { return {a - b.v, -b.g}; }
inline Dual operator*(const Dual& a, double b) { return {a.v * b, a.g * b}; }
inline Dual operator*(double a, const Dual& b) { return {a * b.v, a * b.g}; }
inline Dual operator/(const Dual& a, double b) { return {a.v / b, a.g / b}; }

inline Dual sin(const Dual& a) { return {std::sin(a.v), std::cos(a.v) * a.g}; }
inline Dual cos(const Dual& a) { return {std::cos(a.v), -std::sin(a.v) * a.g}; }
// d|x|/dx = sign(x), 0 at 0. Every |.| of the model multiplies a factor that is 0 at the kink
// (EPA02S/L at beta = 0, the rudder or aileron itself), so the product's derivative is exact.
inline Dual abs(const Dual& a) {
    const double s = a.v > 0.0 ? 1.0 : (a.v < 0.0 ? -1.0 : 0.0);
    return {std::abs(a.v), s * a.g};
}

inline double value(double x) { return x; }
inline double value(const Dual& x) { return x.v; }

}  // namespace f15::model::detail
