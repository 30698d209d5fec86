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
namespace f15::model::detail {

void sin_cos4(double a0, double a1, double a2, double a3, double (&s)[4], double (&c)[4]);

}  // namespace f15::model::detail
