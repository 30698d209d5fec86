#pragma once
// CMMQ_NEW, McDonnell's pitch-damping fit (spec section 7), in the fast form: alpha A in degrees;
// F1, F2, F3 blended by cubic ramps over 10-12 and 40-45 deg.
//
// As printed, the polynomials are in powers of A and cancel heavily (F2's terms reach 5e5 for a
// value of about 15), which double Horner cannot afford. Re-expanded about the middle of the
// range each one is used on (F1 on [-20, 12], F2 on [10, 45], F3 on [40, 90] deg), the largest
// sum of |terms| is 2.4e3 (F1 at -20 deg), 299 (F2) and 110 (F3): double Horner is then accurate
// to about 1e-13 absolute, checked against the 50-digit spec in crosscheck_families.cpp.
#include <array>
#include <cstddef>

namespace f15::model::pitch_damping_new {
namespace detail {

// The listing's literals, constant term first (spec section 7).
constexpr std::array<long double, 11> kF1 = {-4.33509L,    -0.141624L,   0.0946448L,   -0.00798481L,
                                             -0.00168344L, 0.000260037L, 6.64054e-6L,  -2.20055e-6L,
                                             -2.74413e-8L, 7.14476e-9L,  2.07046e-10L};
constexpr std::array<long double, 8> kF2 = {-302.567L,   106.288L,    -14.7034L, 1.02524L,
                                            -0.0393491L, 0.00084082L, -9.365e-6L, 4.2355e-8L};
constexpr std::array<long double, 6> kF3 = {1724.99L, -158.944L, 5.59729L, -0.0949624L, 0.000779066L, -2.47982e-6L};

// A polynomial re-expanded about `centre`: p(A) = sum c[k] (A - centre)^k.
template <std::size_t N>
struct Shifted {
    double centre;
    std::array<double, N> c;
};

// Taylor shift by repeated synthetic division in long double, as expand_literals does for the
// generated families (at compile time here); then rounded to double once.
template <std::size_t N>
constexpr Shifted<N> shift(const std::array<long double, N>& a, double centre) {
    std::array<long double, N> b = a;
    constexpr int degree = static_cast<int>(N) - 1;
    for (int i = 0; i < degree; ++i)
        for (int k = degree - 1; k >= i; --k) b[k] += centre * b[k + 1];
    Shifted<N> out{centre, {}};
    for (std::size_t k = 0; k < N; ++k) out.c[k] = static_cast<double>(b[k]);
    return out;
}

constexpr Shifted<11> F1 = shift(kF1, -4.0);  // used on [-20, 12] deg
constexpr Shifted<8> F2 = shift(kF2, 27.5);   // used on [10, 45] deg
constexpr Shifted<6> F3 = shift(kF3, 65.0);   // used on [40, 90] deg

template <std::size_t N>
inline double horner(const Shifted<N>& p, double A) {
    const double x = A - p.centre;
    double v = p.c[N - 1];
    for (std::size_t k = N - 1; k-- > 0;) v = v * x + p.c[k];
    return v;
}
template <std::size_t N>
inline double horner(const Shifted<N>& p, double A, double& slope) {
    const double x = A - p.centre;
    double v = p.c[N - 1];
    slope = 0.0;
    for (std::size_t k = N - 1; k-- > 0;) {
        slope = slope * x + v;
        v = v * x + p.c[k];
    }
    return v;
}

// The blend of two fits by the ramp R = 1 - a t^2 + b t^3, t = A - a0: lo R + hi (1 - R).
inline double blend(double lo, double hi, double A, double a0, double a, double b) {
    const double t = A - a0;
    const double R = 1.0 - a * t * t + b * t * t * t;
    return lo * R + hi * (1.0 - R);
}
inline double blend(double lo, double dlo, double hi, double dhi, double A, double a0, double a, double b,
             double& slope) {
    const double t = A - a0;
    const double R = 1.0 - a * t * t + b * t * t * t;
    const double dR = -2.0 * a * t + 3.0 * b * t * t;
    slope = dlo * R + dhi * (1.0 - R) + (lo - hi) * dR;
    return lo * R + hi * (1.0 - R);
}

// The ramps' constants: R1 over 10-12 deg, R3 over 40-45 deg (R2 = 1 - R1, R4 = 1 - R3).
constexpr double kR1a = 0.75, kR1b = 0.25;
constexpr double kR3a = 7.5 / 62.5, kR3b = 1.0 / 62.5;

}  // namespace detail

// The value, and its derivative with respect to A (per degree). Inline: a call in the middle of
// the fast RHS made the caller save every live floating-point register around it.
[[gnu::always_inline]] inline double value(double A) {
    using namespace detail;
    if (A < 10.0) return horner(F1, A);
    if (A < 12.0) return blend(horner(F1, A), horner(F2, A), A, 10.0, kR1a, kR1b);
    if (A < 40.0) return horner(F2, A);
    if (A < 45.0) return blend(horner(F2, A), horner(F3, A), A, 40.0, kR3a, kR3b);
    return horner(F3, A);
}

[[gnu::always_inline]] inline double value_and_slope(double A, double& slope) {
    using namespace detail;
    double d1, d2;
    if (A < 10.0) return horner(F1, A, slope);
    if (A < 12.0) {
        const double v1 = horner(F1, A, d1), v2 = horner(F2, A, d2);
        return blend(v1, d1, v2, d2, A, 10.0, kR1a, kR1b, slope);
    }
    if (A < 40.0) return horner(F2, A, slope);
    if (A < 45.0) {
        const double v2 = horner(F2, A, d1), v3 = horner(F3, A, d2);
        return blend(v2, d1, v3, d2, A, 40.0, kR3a, kR3b, slope);
    }
    return horner(F3, A, slope);
}

}  // namespace f15::model::pitch_damping_new
