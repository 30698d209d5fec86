#pragma once
// Forward-mode dual number over N inputs. The fast form's Jacobian uses one for the thrust
// coefficients (over V, both engines, both vector angles and total thrust); the aerodynamic
// gradients are chained by hand from the families' exact partials (aero_coeff_gradient).
#include <Eigen/Core>
#include <cmath>

namespace f15::model::detail {

// The operators inlined: GCC otherwise calls some (operator* among them), and the call costs more
// than the few vector operations it holds.
#if defined(__GNUC__)
#define F15_DUAL_INLINE inline __attribute__((always_inline))
#else
#define F15_DUAL_INLINE inline
#endif

template <int N>
struct Dual {
    using Gradient = Eigen::Matrix<double, N, 1>;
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

template <int N> F15_DUAL_INLINE Dual<N> operator+(const Dual<N>& a, const Dual<N>& b) { return {a.v + b.v, a.g + b.g}; }
template <int N> F15_DUAL_INLINE Dual<N> operator-(const Dual<N>& a, const Dual<N>& b) { return {a.v - b.v, a.g - b.g}; }
template <int N> F15_DUAL_INLINE Dual<N> operator-(const Dual<N>& a) { return {-a.v, -a.g}; }
template <int N> F15_DUAL_INLINE Dual<N> operator*(const Dual<N>& a, const Dual<N>& b) { return {a.v * b.v, b.v * a.g + a.v * b.g}; }
template <int N> F15_DUAL_INLINE Dual<N> operator/(const Dual<N>& a, const Dual<N>& b) {
    const double inv = 1.0 / b.v;
    const double q = a.v * inv;
    return {q, (a.g - q * b.g) * inv};
}
template <int N> F15_DUAL_INLINE Dual<N> operator+(const Dual<N>& a, double b) { return {a.v + b, a.g}; }
template <int N> F15_DUAL_INLINE Dual<N> operator+(double a, const Dual<N>& b) { return {a + b.v, b.g}; }
template <int N> F15_DUAL_INLINE Dual<N> operator-(const Dual<N>& a, double b) { return {a.v - b, a.g}; }
template <int N> F15_DUAL_INLINE Dual<N> operator-(double a, const Dual<N>& b) { return {a - b.v, -b.g}; }
template <int N> F15_DUAL_INLINE Dual<N> operator*(const Dual<N>& a, double b) { return {a.v * b, a.g * b}; }
template <int N> F15_DUAL_INLINE Dual<N> operator*(double a, const Dual<N>& b) { return {a * b.v, a * b.g}; }
template <int N> F15_DUAL_INLINE Dual<N> operator/(const Dual<N>& a, double b) { return {a.v / b, a.g / b}; }
template <int N> F15_DUAL_INLINE Dual<N> operator/(double a, const Dual<N>& b) {
    const double q = a / b.v;
    return {q, (-q / b.v) * b.g};
}

inline double value(double x) { return x; }
template <int N> double value(const Dual<N>& x) { return x.v; }

template <class T> struct is_dual : std::false_type {};
template <int N> struct is_dual<Dual<N>> : std::true_type {};

}  // namespace f15::model::detail

#undef F15_DUAL_INLINE
