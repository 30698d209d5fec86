// The fast form's batched sines and cosines (model/src/sin_cos_batch.cpp: glibc's libmvec where
// the build found it, libm otherwise) against long double libm, and their exact zero angles.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>

#include "sin_cos_batch.hpp"

namespace {

// |got - exact| in units in the last place of the double nearest exact.
double ulps(double got, long double exact) {
    const double e = static_cast<double>(exact);
    if (e == 0.0) return got == 0.0 ? 0.0 : 1e300;
    return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) /
                               std::ldexp(1.0L, std::ilogb(e) - 52));
}

}  // namespace

TEST_CASE("batched sines and cosines are within libmvec's 4 ulp of long double libm", "[crosscheck][trig]") {
    // glibc's manual lists libmvec's sin and cos at up to 4 ulp; the angles cover the state
    // angles' range (alpha, beta, theta, phi within +-90 deg here, phi wider in spins) and far beyond.
    std::mt19937_64 rng(0x51C05ULL);
    double worst = 0.0, worst_at = 0.0;
    int n = 0;
    for (const double range : {0.1, 1.6, 7.0, 100.0, 1.0e4}) {
        for (int i = 0; i < 50000; ++i) {
            double a[4], s[4], c[4];
            for (double& x : a) x = range * (2.0 * (static_cast<double>(rng() >> 11) * 0x1.0p-53) - 1.0);
            f15::model::detail::sin_cos4(a[0], a[1], a[2], a[3], s, c);
            for (int k = 0; k < 4; ++k) {
                const double e = std::max(ulps(s[k], sinl(a[k])), ulps(c[k], cosl(a[k])));
                if (e > worst) worst = e, worst_at = a[k];
                ++n;
            }
        }
    }
    INFO("worst " << worst << " ulp at " << worst_at);
    CHECK(worst <= 4.0);
    std::cout << "\n[crosscheck] batched sin/cos: " << n << " angles up to 1e4 rad, worst " << worst
              << " ulp (at " << worst_at << ")\n";
}

TEST_CASE("batched sines and cosines of exactly zero angles are libm's, signs of zero kept", "[crosscheck][trig]") {
    double s[4], c[4];
    f15::model::detail::sin_cos4(0.0, -0.0, 0.5, 0.0, s, c);
    CHECK(s[0] == 0.0);
    CHECK_FALSE(std::signbit(s[0]));
    CHECK(s[1] == 0.0);
    CHECK(std::signbit(s[1]));
    CHECK(c[0] == 1.0);
    CHECK(c[1] == 1.0);
    CHECK(c[3] == 1.0);
    CHECK(s[2] == Approx(std::sin(0.5)).epsilon(1e-15));
}
