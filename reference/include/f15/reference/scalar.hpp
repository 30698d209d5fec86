#pragma once
// Scalar helpers of the reference form. The reference is templated on the scalar so that the
// same text evaluates in long double (the default) and in boost::multiprecision::cpp_bin_float_50.
#include <cstdlib>
#include <type_traits>

namespace f15::reference {

// A printed decimal literal converted once to T (correctly rounded in T, not via double).
template <class T>
T parse_literal(const char* text) {
    if constexpr (std::is_floating_point_v<T>) {
        return static_cast<T>(std::strtold(text, nullptr));
    } else {
        return T(text);
    }
}

// The listing's X**N for a whole N: repeated multiplication, as a Fortran compiler emits it.
template <class T>
T pw(const T& x, int n) {
    T r = T(1);
    for (int i = 0; i < n; ++i) r *= x;
    return r;
}

}  // namespace f15::reference

// LIT(0.52359998): the printed literal as a T, parsed once per instantiation. Only used inside
// templates with a scalar parameter named T; #undef'd at the end of f15/reference/model.hpp.
#define LIT(text) ([]() -> const T& { static const T value_ = ::f15::reference::parse_literal<T>(#text); return value_; }())
