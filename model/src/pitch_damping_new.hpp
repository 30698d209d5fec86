#pragma once
// CMMQ_NEW, McDonnell's pitch-damping fit (spec section 7), in the fast form: alpha A in degrees;
// F1, F2, F3 blended by cubic ramps over 10-12 and 40-45 deg.
//
// As printed, the polynomials are in powers of A and cancel heavily (F2's terms reach 5e5 for a
// value of about 15), which double Horner cannot afford. Re-expanded about the middle of the
// range each one is used on (F1 on [-20, 12], F2 on [10, 45], F3 on [40, 90] deg), the largest
// sum of |terms| is 2.4e3 (F1 at -20 deg), 299 (F2) and 110 (F3): double Horner is then accurate
// to about 1e-13 absolute, checked against the 50-digit spec in crosscheck_families.cpp.
namespace f15::model::pitch_damping_new {

// The value, and its derivative with respect to A (per degree).
double value(double A);
double value_and_slope(double A, double& slope);

}  // namespace f15::model::pitch_damping_new
