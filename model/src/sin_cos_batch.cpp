#include "sin_cos_batch.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

#include "f15/model/fast_model.hpp"

#if F15_HAVE_LIBMVEC
// libmvec's SSE entry points ('b' = SSE, 2 lanes; the AVX ones are declared in the header).
extern "C" __m128d _ZGVbN2v_sin(__m128d);
extern "C" __m128d _ZGVbN2v_cos(__m128d);
#endif

namespace f15::model::detail {
namespace {

#if F15_HAVE_LIBMVEC
// F15_TRIGONOMETRY=sse4 makes an AVX2 machine run the kernel of a CPU without AVX2 (libmvec's SSE4
// one, through the SSE entry point): the last-bit noise a drift calibration must be quiet under.
bool sse4_forced() {
    const char* k = std::getenv("F15_TRIGONOMETRY");
    return k != nullptr && std::string(k) == "sse4";
}

// The AVX version where the CPU has AVX (glibc then runs its AVX2 kernel, or its SSE4 kernel twice
// without AVX2), the SSE version elsewhere; chosen at run time.
__attribute__((target("avx"))) void batch4_avx(double a0, double a1, double a2, double a3, double* s, double* c) {
    const __m256d x = _mm256_set_pd(a3, a2, a1, a0);
    _mm256_storeu_pd(s, _ZGVdN4v_sin(x));
    _mm256_storeu_pd(c, _ZGVdN4v_cos(x));
}
void batch4_sse(double a0, double a1, double a2, double a3, double* s, double* c) {
    const __m128d x01 = _mm_set_pd(a1, a0), x23 = _mm_set_pd(a3, a2);
    _mm_storeu_pd(s, _ZGVbN2v_sin(x01));
    _mm_storeu_pd(c, _ZGVbN2v_cos(x01));
    _mm_storeu_pd(s + 2, _ZGVbN2v_sin(x23));
    _mm_storeu_pd(c + 2, _ZGVbN2v_cos(x23));
}
void batch4(double a0, double a1, double a2, double a3, double* s, double* c) {
    static const bool avx = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx") != 0 && !sse4_forced();
    }();
    if (avx) batch4_avx(a0, a1, a2, a3, s, c);
    else batch4_sse(a0, a1, a2, a3, s, c);
}
#else
// Without libmvec: libm, one angle at a time.
void batch4(double a0, double a1, double a2, double a3, double* s, double* c) {
    const double a[4] = {a0, a1, a2, a3};
    for (int k = 0; k < 4; ++k) {
        s[k] = std::sin(a[k]);
        c[k] = std::cos(a[k]);
    }
}
#endif

}  // namespace

#if F15_HAVE_LIBMVEC
// Whether libmvec's AVX kernel gives libm's results at exactly zero angles, signs kept.
__attribute__((target("avx2"))) bool kernel_keeps_zeros() {
    double s[4], c[4];
    sin_cos4_avx(_mm256_setr_pd(0.0, -0.0, 0.0, -0.0), s, c);
    bool exact = true;
    for (int k = 0; k < 4; ++k) exact = exact && s[k] == 0.0 && std::signbit(s[k]) == (k % 2 == 1) && c[k] == 1.0;
    return exact;
}
#endif

bool avx2_trigonometry() {
#if F15_HAVE_LIBMVEC
    static const bool ok = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") != 0 && !sse4_forced() && kernel_keeps_zeros();
    }();
    return ok;
#else
    return false;
#endif
}

void sin_cos4(double a0, double a1, double a2, double a3, double (&s)[4], double (&c)[4]) {
    batch4(a0, a1, a2, a3, s, c);
    // Exactly zero angles as libm gives them (libmvec does so too on this machine; made sure of
    // because the symmetric branches depend on it).
    const double a[4] = {a0, a1, a2, a3};
    for (int k = 0; k < 4; ++k) {
        if (a[k] == 0.0) {
            s[k] = a[k];
            c[k] = 1.0;
        }
    }
}

}  // namespace f15::model::detail

namespace f15::model {

std::string trigonometry_kernel() {
#if F15_HAVE_LIBMVEC
    // glibc's choice (sysdeps/x86_64/fpu/multiarch, ifunc-mathvec-*.h): the AVX entry point runs
    // the AVX2 kernel where AVX2 and FMA are usable, else the SSE4 one twice; the SSE entry point
    // runs the SSE4 kernel where SSE4.1 is, else scalar libm.
    __builtin_cpu_init();
    const bool avx = __builtin_cpu_supports("avx") != 0 && !detail::sse4_forced();
    if (avx && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return "libmvec AVX2";
    if (__builtin_cpu_supports("sse4.1")) return "libmvec SSE4";
#endif
    return "libm";
}

}  // namespace f15::model
