#pragma once
// Sines and cosines of four angles in one call, through glibc's vector math library (libmvec)
// where the build found it: the four state angles of an evaluation (and the two thrust vector
// angles, when not zero) take one AVX call each instead of four scalar sincos calls.
//
// libmvec is accurate to 4 ulp (glibc's manual; 3 ulp measured against libm here), not to libm's
// < 1 ulp: far inside the 1e-12 agreement with the reference that crosscheck_rhs.cpp asserts.
// Its AVX2 and SSE4 kernels differ in the last bits, so results on a machine without AVX2 differ
// from this machine's by ulps. An exactly zero angle gives sin = the angle (+-0) and cos = 1
// exactly, as libm does, which the mirror-symmetric branches rely on.
//
// The angles are passed by value: built in registers, the vector needs no store and reload
// (a vector load of four separate scalar stores cannot be forwarded and waits for them; measured,
// passing an array cost about 5 ns an evaluation).
#if F15_HAVE_LIBMVEC
#include <immintrin.h>

// libmvec's AVX entry points (x86-64 vector function ABI: 'd' = AVX2, 4 lanes, unmasked, one
// vector argument). glibc declares them only under -ffast-math, which the model must not be
// compiled with. The AVX entry point runs the AVX2 kernel where AVX2 and FMA are usable.
extern "C" __attribute__((target("avx"))) __m256d _ZGVdN4v_sin(__m256d);
extern "C" __attribute__((target("avx"))) __m256d _ZGVdN4v_cos(__m256d);
#endif

namespace f15::model::detail {

void sin_cos4(double a0, double a1, double a2, double a3, double (&s)[4], double (&c)[4]);

// Whether code compiled for AVX2 may call sin_cos4_avx below: the build found libmvec, the CPU
// has AVX2 (and the operating system saves its registers), F15_TRIGONOMETRY=sse4 does not ask for
// the SSE4 kernel, and libmvec's kernel gives sin(+-0) = +-0 and cos(+-0) = 1 exactly, as libm
// does (tried once, when first asked). Where it may, sin_cos4_avx gives sin_cos4's bits.
bool avx2_trigonometry();

#if F15_HAVE_LIBMVEC
// sin_cos4 inlined into code compiled for AVX2 (the fast RHS's AVX2 path): the angles already in
// a register, one call of each kernel, and no lane to fix (avx2_trigonometry() made sure that the
// kernel keeps exactly zero angles exact: each lane is computed on its own). About 10
// instructions around the kernels, against sin_cos4's 70 (its lanes built from scalars, the
// instruction set tested at every call, then a loop testing the lanes).
[[gnu::always_inline]] __attribute__((target("avx2"))) inline void sin_cos4_avx(__m256d x, double* s, double* c) {
    _mm256_storeu_pd(s, _ZGVdN4v_sin(x));
    _mm256_storeu_pd(c, _ZGVdN4v_cos(x));
}
#endif

}  // namespace f15::model::detail
