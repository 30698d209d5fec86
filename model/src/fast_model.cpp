// The fast form. The right-hand side: the aerodynamic coefficients (aero_coeff), the thrust
// coefficients (thrust_coeff) and the equations of motion (funx). The Jacobian: the aerodynamic
// gradients chained by hand from the families' exact partials (aero_coeff_gradient), the thrust
// gradients by a small dual number, and the equations of motion differentiated by hand
// (funx_with_jacobian): J = dF/dU|_C + dF/dC dC/d(U, PAR).
#include "f15/model/fast_model.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <type_traits>

#include "dual.hpp"
#include "alpha_polynomials.hpp"
#include "generated_families.hpp"
#include "pitch_damping_new.hpp"
#include "sin_cos_batch.hpp"

namespace f15::model {
namespace {

// Every step of an evaluation is inlined into its entry point (rhs, rhs_and_jacobians), so that
// each is compiled once for the baseline and once for AVX2 (the AVX2 path, below).
#define F15_INLINE [[gnu::always_inline]] inline
#define F15_LAMBDA_INLINE __attribute__((always_inline))

using detail::Dual;
using detail::is_dual;
using detail::value;
using ThrustDual = Dual<6>;  // V/1000, left and right engine, pitch and yaw vector, total thrust
namespace gen = generated;

// Constants as printed (spec sections 3, 4, 7); DEGRAD is the listing's, not 180/pi.
constexpr double DEGRAD = 57.29577951;
constexpr double G = 32.1740;
constexpr double BWING = 42.8, CWING = 15.94, SREF = 608.0, RHO = 0.0012673;
constexpr double K1 = 3.350088890e-04, K5 = -3.924646781e-02, K7 = -5.349596105e-03;
constexpr double K8 = 3.685650971e-05, K9 = 0.9689713119, K10 = -6.001680471e-03;
constexpr double K12 = 0.79747314581, K13 = -9.615755341e-03, K14 = 6.472745847e-04;
constexpr double K15 = -0.754990553922, K16 = K13, K17 = 8.822851558e-05;
constexpr double DTFLX5 = 0.975, DRFLX5 = 0.89, DTFLX1 = 0.975, DRFLX1 = 0.85;
constexpr double DTFLX3 = 0.975, DRFLX3 = 0.89, EPA43 = 1.0, DCNB = -2.5e-4;
constexpr double CL_DIVISOR = 57.29578;
constexpr double ENGINE_Y_FT = 25.5 / 12.0, ENGINE_Z_FT = 0.25 / 12.0, NOZZLE_X_FT = 20.219;

// A function of one argument known by value and derivative, lifted onto T.
template <class T>
F15_INLINE T lift(double v, double dv, const T& a) {
    if constexpr (std::is_same_v<T, double>) {
        (void)dv;
        (void)a;
        return v;
    } else {
        return T(v, dv * a.g);
    }
}

// The compact-support shape S(v; v1, v2, vs) = (5 z^2 - 4 z x - 1) (x^2 - 1)^2 / (z^2 - 1)^3,
// x = (2 v - (v1 + v2)) / (v2 - v1), z likewise of vs.
// The shape's terms that depend on the shape's ends and peak alone, formed once per model as
// the shape's formula forms them (the same operations: the same bits), so that an evaluation computes only
// those in v: S = ((a - b x) - 1) (x^2 - 1)^2 / den, x = (2 v - sum) / width.
struct BumpShape {
    double sum, width, a, b, den;
    BumpShape() = default;
    BumpShape(double v1, double v2, double vs) : sum(v1 + v2), width(v2 - v1) {
        const double z = (2.0 * vs - (v1 + v2)) / (v2 - v1);
        a = 5.0 * z * z;
        b = 4.0 * z;
        den = (z * z - 1.0) * (z * z - 1.0) * (z * z - 1.0);
    }
    F15_INLINE double at(double v) const {
        const double x = (2.0 * v - sum) / width;
        const double x2m1 = x * x - 1.0;
        return (a - b * x - 1.0) * (x2m1 * x2m1) / den;
    }
};
struct BumpShapes {
    BumpShape alpha, beta;
    BumpShapes() = default;
    explicit BumpShapes(const BumpParams& b)
        : alpha(b.alpha_start, b.alpha_end, b.alpha_peak), beta(b.beta_start, b.beta_end, b.beta_peak) {}
};

F15_INLINE double bump(const BumpParams& b, const BumpShapes& shapes, double RAL, double RBETA) {
    if (RAL < b.guard_alpha_min) return 0.0;
    if (RBETA < b.guard_beta_min || RBETA > b.guard_beta_max) return 0.0;
    return b.amplitude * shapes.alpha.at(RAL) * shapes.beta.at(RBETA);
}

// What a FastModel computes once besides its literal table: the alpha polynomial batch and the
// bumps' shape terms. Held as the AlphaPolynomials the public header names (FastModel's
// constructor makes nothing else, so the downcast in tables() is always valid).
struct ModelTables : AlphaPolynomials {
    BumpShapes cyrb, cnrb;
    ModelTables(const double* E, const ModelVariant& var) : AlphaPolynomials(E), cyrb(var.cyrb), cnrb(var.cnrb) {}
};

// The Cn-delta-r correction factor of the cndr_corrected variant and its slope per deg of
// elevator (the reference's CNDR_CORRECTION: 1 above -10 deg, 0.5 below -20, smoothstep between).
F15_INLINE void cndr_correction(double elevator_deg, double& f, double& df) {
    if (elevator_deg >= -10.0) { f = 1.0; df = 0.0; return; }
    if (elevator_deg <= -20.0) { f = 0.5; df = 0.0; return; }
    const double x = (-10.0 - elevator_deg) / 10.0;
    f = 1.0 - 0.5 * (3.0 * x * x - 2.0 * x * x * x);
    df = -0.5 * (6.0 * x - 6.0 * x * x) * (-0.1);
}

// The CFX blend over 20-30 deg: CFX1*F1 + CFX2*F2 with F1 + F2 = 1 (spec section 7). CFX1 and
// CFX2 are evaluated only where they are used (cfx1(), cfx2()): below 20 deg CFX2 is not, above
// 30 deg CFX1 is not (nor CL, its argument).
template <class T, class Cfx1, class Cfx2>
F15_INLINE T cfx_blend(const T& RAL, const Cfx1& cfx1, const Cfx2& cfx2) {
    static const double A1 = 20.0 / DEGRAD, A2 = 30.0 / DEGRAD;
    static const double BA = 2.0 / (-A1 * A1 * A1 + 3.0 * A1 * A2 * (A1 - A2) + A2 * A2 * A2);
    static const double BB = -3.0 * BA * (A1 + A2) / 2.0, BC = 3.0 * BA * A1 * A2;
    static const double BD = BA * A2 * A2 * (A2 - 3.0 * A1) / 2.0;
    const double r = value(RAL);
    if (r < A1) return cfx1();
    if (r > A2) return cfx2();
    // F2(RAL) = 1 - F1(RAL) exactly in the spec's algebra; computed from F1 so F1 + F2 = 1 holds.
    const double F1 = ((BA * r + BB) * r + BC) * r + BD;
    const double dF1 = (3.0 * BA * r + 2.0 * BB) * r + BC;
    const T w = lift(F1, dF1, RAL);
    return cfx1() * w + cfx2() * (1.0 - w);
}

// The sines and cosines of the model's six angles, once per evaluation:
// - the four state angles in one batch: alpha's are used by the coefficients (the body-axis
//   rotation, in the value and the Jacobian paths alike) and by FUNX, from the one argument
//   U[0] / DEGRAD;
// - the thrust vector angles (rad), both zero in all runs but the vectoring sweeps, and then no
//   call is made (sin(+-0) = +-0, cos(+-0) = 1 exactly).
struct Trig {
    double SA, CA, SB, CB, STHE, CTHE, SPHI, CPHI;  // alpha, beta, theta, phi
    double SP, CP, SY, CY;                          // pitch and yaw vector angles
};
Trig trig(const double* U, const double* PAR) {
    Trig t;
    double s[4], c[4];
    detail::sin_cos4(U[kAlphaDeg] / DEGRAD, U[kBetaDeg] / DEGRAD, U[kThetaDeg] / DEGRAD, U[kPhiDeg] / DEGRAD, s, c);
    t.SA = s[0], t.CA = c[0], t.SB = s[1], t.CB = c[1], t.STHE = s[2], t.CTHE = c[2], t.SPHI = s[3], t.CPHI = c[3];
    const double PTAL = PAR[kPitchVectorDeg] / DEGRAD, YTAL = PAR[kYawVectorDeg] / DEGRAD;
    if (PTAL == 0.0 && YTAL == 0.0) {
        t.SP = PTAL, t.CP = 1.0, t.SY = YTAL, t.CY = 1.0;
    } else {
        detail::sin_cos4(PTAL, YTAL, PTAL, YTAL, s, c);  // two lanes repeat: one batch is the cheapest
        t.SP = s[0], t.CP = c[0], t.SY = s[1], t.CY = c[1];
    }
    return t;
}

#if F15_HAVE_LIBMVEC
// trig for the AVX2 path: the state angles converted in one division, the vector angles in
// another, and their sines and cosines by sin_cos4_avx (the same kernels on the same doubles:
// trig's bits; the vector angles' call skipped where both are zero, as trig does).
F15_INLINE __attribute__((target("avx2"))) Trig trig_avx2(const double* U, const double* PAR) {
    Trig t;
    alignas(32) double s[4], c[4];
    const __m256d deg = _mm256_setr_pd(U[kAlphaDeg], U[kBetaDeg], U[kThetaDeg], U[kPhiDeg]);
    detail::sin_cos4_avx(_mm256_div_pd(deg, _mm256_set1_pd(DEGRAD)), s, c);
    t.SA = s[0], t.CA = c[0], t.SB = s[1], t.CB = c[1], t.STHE = s[2], t.CTHE = c[2], t.SPHI = s[3], t.CPHI = c[3];
    static_assert(kYawVectorDeg == kPitchVectorDeg + 1);
    const __m128d vec = _mm_div_pd(_mm_loadu_pd(PAR + kPitchVectorDeg), _mm_set1_pd(DEGRAD));  // PTAL, YTAL
    if (_mm_movemask_pd(_mm_cmpneq_pd(vec, _mm_setzero_pd())) == 0) {
        t.SP = _mm_cvtsd_f64(vec), t.CP = 1.0, t.SY = _mm_cvtsd_f64(_mm_unpackhi_pd(vec, vec)), t.CY = 1.0;
    } else {
        detail::sin_cos4_avx(_mm256_set_m128d(vec, vec), s, c);
        t.SP = s[0], t.CP = c[0], t.SY = s[1], t.CY = c[1];
    }
    return t;
}
#endif

template <class T>
struct Totals {
    T CX, CY, CZ, CLM, CMM, CNM;
};

// The multipliers of PB, QB, RB in the aerodynamic coefficients (the rates enter only there,
// linearly), so that the Jacobian can treat p, q, r and V by hand.
struct RateDerivatives {
    double CFYP, CFYR, CMLP, CMLR, CMMQ, CMNP, CMNR;
};

// COEFF, aerodynamic part (spec section 8 and the aerodynamic half of section 9), from alpha, beta,
// elevator, rudder and aileron (deg) and the rate groups PB, QB, RB (p b/2V, q c/2V, r b/2V).
// SA, CA: sin and cos of alpha, computed once per evaluation (Trig) and shared with FUNX.
// H: the families' polynomials in alpha at RAL, from one batch (AlphaPolynomials, bit-identical
// to the families' own Horner chains); CFX1 (in CL) and EPA02S/L (in beta) evaluate their own.
F15_INLINE Totals<double> aero_coeff(const ModelVariant& var, const ModelTables& tables, const double* c, const double* H,
                          const std::array<double, 5>& in, double PB, double QB, double RB, double SA, double CA) {
    const double RAL = in[0] / DEGRAD;
    const double BETA = in[1];
    const double RBETA = BETA / DEGRAD;
    const double RABET = std::abs(BETA) / DEGRAD;

    const double DELESR = in[2] / DEGRAD;
    const double DRUDD = in[3];
    const double DDA = in[4];
    const double RARUD = std::abs(DRUDD) / DEGRAD;
    const double DAILA = std::abs(DDA);
    const double DELEDD = 0.30 * DDA;
    double cndr_factor = 1.0, unused_slope;
    if (var.cndr_corrected) cndr_correction(in[2], cndr_factor, unused_slope);

    const double CFZ = gen::CFZ1_h(c, H, RAL, DELESR);
    const double CFX = cfx_blend(RAL, [&]() F15_LAMBDA_INLINE { return gen::CFX1(c, CFZ / CL_DIVISOR); },
                                 [&]() F15_LAMBDA_INLINE { return gen::CFX2_h(c, H, RAL, DELESR); });

    const double CFYP = gen::CFYP_h(c, H, RAL), CFYR = gen::CFYR_h(c, H, RAL);
    const double CFY = gen::CFY1_h(c, H, RAL, RABET, DELESR) * gen::EPA02L(c, BETA) + gen::CYDAD_h(c, H, RAL) * DDA +
                       gen::CYDRD_h(c, H, RAL, RARUD) * (DRUDD * (DRFLX5 * EPA43)) +
                       gen::CYDTD_h(c, H, RAL, DELESR) * (DTFLX5 * DELEDD) + CFYP * PB + CFYR * RB +
                       bump(var.cyrb, tables.cyrb, RAL, RBETA);
    const double CMLP = gen::CMLP_h(c, H, RAL), CMLR = gen::CMLR_h(c, H, RAL);
    const double CML = gen::CML1_h(c, H, RAL, RABET) * gen::EPA02S(c, BETA) + gen::CLDAD_h(c, H, RAL, DELESR) * DDA +
                       gen::CLDRD_h(c, H, RAL, RARUD) * (DRUDD * (DRFLX1 * EPA43)) +
                       gen::CLDTD_h(c, H, RAL, DELESR) * (DTFLX1 * DELEDD) + CMLP * PB + CMLR * RB +
                       gen::DCLB_h(c, H, RAL) * BETA;
    const double CMMQ = var.cmq == PitchDampingFit::mcdonnell_new ? pitch_damping_new::value(RAL * DEGRAD)
                                                                  : gen::CMMQ_OLD_h(c, H, RAL);
    const double CMM = gen::CMM1_h(c, H, RAL, DELESR) + CMMQ * QB;
    const double CMNP = gen::CMNP_h(c, H, RAL), CMNR = gen::CMNR_h(c, H, RAL);
    const double CMN =
        gen::CMN1_h(c, H, RAL, RABET, DELESR) * gen::EPA02S(c, BETA) + gen::CNDAD_h(c, H, RAL, DAILA) * DDA +
        gen::CNDRD_h(c, H, RAL, RBETA, RARUD, DELESR) * (DRUDD * (DRFLX3 * EPA43 * cndr_factor)) +
        gen::CNDTD_h(c, H, RAL, DELESR) * (DTFLX3 * DELEDD) + CMNP * PB + CMNR * RB + DCNB * BETA +
        bump(var.cnrb, tables.cnrb, RAL, RBETA);

    // Stability-axis lift and drag rotated into body axes (spec section 9).
    return {CFZ * SA - CFX * CA, CFY, -(CFZ * CA + CFX * SA), CML, CMM, CMN};
}

// COEFF, thrust part (spec section 10), from V/1000, PAR(4), PAR(5), the vector angles (deg) and
// PAR(8). Per engine, or (ICP = 8) total thrust split about the left-minus-right difference.
template <class T>
F15_INLINE Totals<T> thrust_coeff(const ModelVariant& var, const std::array<T, 6>& in, const Trig& tr) {
    const T VTRFPS = in[0] * 1000.0;
    T ENGPA = in[1], ENGSA = in[2];
    if (var.thrust == ThrustInput::total_thrust) {
        const T half_diff = 0.5 * (in[1] - in[2]);
        ENGPA = 0.5 * in[5] + half_diff;
        ENGSA = 0.5 * in[5] - half_diff;
    }
    const T QBARS = (0.5 * RHO * SREF) * (VTRFPS * VTRFPS);
    const T PTAL = in[3] / DEGRAD, YTAL = in[4] / DEGRAD;
    // The angles' sines and cosines come from trig (the same arguments, in[3] and in[4] / DEGRAD).
    const T SP = lift(tr.SP, tr.CP, PTAL), CP = lift(tr.CP, -tr.SP, PTAL);
    const T SY = lift(tr.SY, tr.CY, YTAL), CY_ = lift(tr.CY, -tr.SY, YTAL);
    const T inv_q = 1.0 / QBARS;
    const T ENGP = ENGPA * 1000.0 * inv_q, ENGS = ENGSA * 1000.0 * inv_q;  // thrust / QBARS
    const T CXENGP = ENGP * CP * CY_, CXENGS = ENGS * CP * CY_;
    const T CYT = (ENGP + ENGS) * CP * SY;
    const T CZENGP = ENGP * SP, CZENGS = ENGS * SP;
    const T CXT = CXENGP + CXENGS;
    const T CZT = CZENGS + CZENGP;
    const T CLMT = (CZENGS - CZENGP) * (ENGINE_Y_FT / BWING);
    const T CMMT = CXT * (ENGINE_Z_FT / CWING) + CZT * (NOZZLE_X_FT / CWING);
    const T CNMT = (CXENGP - CXENGS) * (ENGINE_Y_FT / BWING) - CYT * (NOZZLE_X_FT / BWING);
    return {CXT, CYT, CZT, CLMT, CMMT, CNMT};
}

// The aerodynamic coefficients and their gradients with respect to alpha, beta, elevator, rudder
// and aileron (deg), written out term by term from aero_coeff (the same lines, differentiated):
// every family supplies its exact partials, so this is the chain rule on sums of products. The
// Jacobian cross-check (checks/tests/crosscheck_jacobian.cpp) holds the two together.
using AeroGradient = Eigen::Matrix<double, 6, 5>;  // rows CX..CNM; columns alpha, beta, de, dr, da
enum AeroColumn { kA, kB, kE, kR, kL };

// The shape S and its derivative dS/dv.
F15_INLINE void bump_shape_d(double v, double v1, double v2, double vs, double& S, double& dS) {
    const double w = 2.0 / (v2 - v1);
    const double x = (2.0 * v - (v1 + v2)) / (v2 - v1);
    const double z = (2.0 * vs - (v1 + v2)) / (v2 - v1);
    const double den = (z * z - 1.0) * (z * z - 1.0) * (z * z - 1.0);
    const double a = 5.0 * z * z - 4.0 * z * x - 1.0, x2m1 = x * x - 1.0;
    S = a * x2m1 * x2m1 / den;
    dS = (-4.0 * z * x2m1 * x2m1 + a * 4.0 * x * x2m1) / den * w;
}
// A bump's value and partials in RAL and RBETA (rad).
F15_INLINE void bump_d(const BumpParams& b, double RAL, double RBETA, double& v, double& v_ral, double& v_rbeta) {
    v = v_ral = v_rbeta = 0.0;
    if (RAL < b.guard_alpha_min || RBETA < b.guard_beta_min || RBETA > b.guard_beta_max) return;
    double Sa, dSa, Sb, dSb;
    bump_shape_d(RAL, b.alpha_start, b.alpha_end, b.alpha_peak, Sa, dSa);
    bump_shape_d(RBETA, b.beta_start, b.beta_end, b.beta_peak, Sb, dSb);
    v = b.amplitude * Sa * Sb;
    v_ral = b.amplitude * dSa * Sb;
    v_rbeta = b.amplitude * Sa * dSb;
}
F15_INLINE double sign_of(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }  // d|x|/dx, 0 at 0

F15_INLINE Totals<double> aero_coeff_gradient(const ModelVariant& var, const double* c, const double* H, const double* DH,
                                   const std::array<double, 5>& in, double PB, double QB, double RB, double SA,
                                   double CA, AeroGradient& g, RateDerivatives& rate) {
    namespace G = gen;
    constexpr double r = 1.0 / DEGRAD;  // d(rad)/d(deg)
    // The arguments exactly as aero_coeff forms them, so that this is the Jacobian of the very
    // function rhs evaluates (the same pieces, to the bit).
    const double RAL = in[0] / DEGRAD, BETA = in[1], RBETA = BETA / DEGRAD, RABET = std::abs(BETA) / DEGRAD;
    const double DELESR = in[2] / DEGRAD, DRUDD = in[3], DDA = in[4], RARUD = std::abs(DRUDD) / DEGRAD;
    const double DAILA = std::abs(DDA);
    const double DELEDD = 0.30 * DDA;
    const double sb = sign_of(BETA), sr = sign_of(DRUDD), sl = sign_of(DDA);
    double d[4];
    g.setZero();

    // Lift and drag (stability axes); z = CFZ1, x = CFX with partials in alpha and elevator.
    const double z = G::CFZ1_hd(c, H, DH, RAL, DELESR, d), z_a = d[0] * r, z_e = d[1] * r;
    const double x1 = G::CFX1_d(c, z / CL_DIVISOR, d), x1_cl = d[0];
    const double x2 = G::CFX2_hd(c, H, DH, RAL, DELESR, d), x2_a = d[0] * r, x2_e = d[1] * r;
    const double x1_a = x1_cl * z_a / CL_DIVISOR, x1_e = x1_cl * z_e / CL_DIVISOR;
    static const double A1 = 20.0 / DEGRAD, A2 = 30.0 / DEGRAD;
    static const double BA = 2.0 / (-A1 * A1 * A1 + 3.0 * A1 * A2 * (A1 - A2) + A2 * A2 * A2);
    static const double BB = -3.0 * BA * (A1 + A2) / 2.0, BC = 3.0 * BA * A1 * A2;
    static const double BD = BA * A2 * A2 * (A2 - 3.0 * A1) / 2.0;
    double x, x_a, x_e;
    if (RAL < A1) {
        x = x1, x_a = x1_a, x_e = x1_e;
    } else if (RAL > A2) {
        x = x2, x_a = x2_a, x_e = x2_e;
    } else {
        const double w = ((BA * RAL + BB) * RAL + BC) * RAL + BD;
        const double w_a = ((3.0 * BA * RAL + 2.0 * BB) * RAL + BC) * r;
        x = x1 * w + x2 * (1.0 - w);
        x_a = x1_a * w + x2_a * (1.0 - w) + (x1 - x2) * w_a;
        x_e = x1_e * w + x2_e * (1.0 - w);
    }
    Totals<double> out;
    out.CX = z * SA - x * CA;
    out.CZ = -(z * CA + x * SA);
    g(0, kA) = z_a * SA + z * CA * r - x_a * CA + x * SA * r;
    g(0, kE) = z_e * SA - x_e * CA;
    g(2, kA) = -(z_a * CA - z * SA * r + x_a * SA + x * CA * r);
    g(2, kE) = -(z_e * CA + x_e * SA);

    // Side force.
    {
        const double y1 = G::CFY1_hd(c, H, DH, RAL, RABET, DELESR, d);
        const double y1_a = d[0] * r, y1_b = d[1] * r * sb, y1_e = d[2] * r;
        const double eL = G::EPA02L_d(c, BETA, d), eL_b = d[0];
        const double yda = G::CYDAD_hd(c, H, DH, RAL, d), yda_a = d[0] * r;
        const double ydr = G::CYDRD_hd(c, H, DH, RAL, RARUD, d), ydr_a = d[0] * r, ydr_u = d[1] * r * sr;
        const double ydt = G::CYDTD_hd(c, H, DH, RAL, DELESR, d), ydt_a = d[0] * r, ydt_e = d[1] * r;
        const double yp = G::CFYP_hd(c, H, DH, RAL, d), yp_a = d[0] * r;
        const double yr = G::CFYR_hd(c, H, DH, RAL, d), yr_a = d[0] * r;
        double yb, yb_ral, yb_rbeta;
        bump_d(var.cyrb, RAL, RBETA, yb, yb_ral, yb_rbeta);
        const double kr = DRFLX5 * EPA43, kt = DTFLX5 * 0.30;
        out.CY = y1 * eL + yda * DDA + ydr * (DRUDD * kr) + ydt * (DTFLX5 * DELEDD) + yp * PB + yr * RB + yb;
        g(1, kA) = y1_a * eL + yda_a * DDA + ydr_a * DRUDD * kr + ydt_a * DTFLX5 * DELEDD + yp_a * PB + yr_a * RB + yb_ral * r;
        g(1, kB) = y1_b * eL + y1 * eL_b + yb_rbeta * r;
        g(1, kE) = y1_e * eL + ydt_e * DTFLX5 * DELEDD;
        g(1, kR) = (ydr_u * DRUDD + ydr) * kr;
        g(1, kL) = yda + ydt * kt;
        rate.CFYP = yp;
        rate.CFYR = yr;
    }
    // Rolling moment.
    {
        const double l1 = G::CML1_hd(c, H, DH, RAL, RABET, d), l1_a = d[0] * r, l1_b = d[1] * r * sb;
        const double eS = G::EPA02S_d(c, BETA, d), eS_b = d[0];
        const double lda = G::CLDAD_hd(c, H, DH, RAL, DELESR, d), lda_a = d[0] * r, lda_e = d[1] * r;
        const double ldr = G::CLDRD_hd(c, H, DH, RAL, RARUD, d), ldr_a = d[0] * r, ldr_u = d[1] * r * sr;
        const double ldt = G::CLDTD_hd(c, H, DH, RAL, DELESR, d), ldt_a = d[0] * r, ldt_e = d[1] * r;
        const double lp = G::CMLP_hd(c, H, DH, RAL, d), lp_a = d[0] * r;
        const double lr = G::CMLR_hd(c, H, DH, RAL, d), lr_a = d[0] * r;
        const double lb = G::DCLB_hd(c, H, DH, RAL, d), lb_a = d[0] * r;
        const double kr = DRFLX1 * EPA43, kt = DTFLX1 * 0.30;
        out.CLM = l1 * eS + lda * DDA + ldr * (DRUDD * kr) + ldt * (DTFLX1 * DELEDD) + lp * PB + lr * RB + lb * BETA;
        g(3, kA) = l1_a * eS + lda_a * DDA + ldr_a * DRUDD * kr + ldt_a * DTFLX1 * DELEDD + lp_a * PB + lr_a * RB + lb_a * BETA;
        g(3, kB) = l1_b * eS + l1 * eS_b + lb;
        g(3, kE) = lda_e * DDA + ldt_e * DTFLX1 * DELEDD;
        g(3, kR) = (ldr_u * DRUDD + ldr) * kr;
        g(3, kL) = lda + ldt * kt;
        rate.CMLP = lp;
        rate.CMLR = lr;
    }
    // Pitching moment.
    {
        double q, q_a;
        if (var.cmq == PitchDampingFit::mcdonnell_new) {
            // CMMQ_NEW takes alpha in degrees: its slope is d/d(alpha deg) directly.
            q = pitch_damping_new::value_and_slope(RAL * DEGRAD, q_a);
        } else {
            q = G::CMMQ_OLD_hd(c, H, DH, RAL, d);
            q_a = d[0] * r;
        }
        const double m1 = G::CMM1_hd(c, H, DH, RAL, DELESR, d), m1_a = d[0] * r, m1_e = d[1] * r;
        out.CMM = m1 + q * QB;
        g(4, kA) = m1_a + q_a * QB;
        g(4, kE) = m1_e;
        rate.CMMQ = q;
    }
    // Yawing moment.
    {
        const double n1 = G::CMN1_hd(c, H, DH, RAL, RABET, DELESR, d), n1_a = d[0] * r, n1_b = d[1] * r * sb, n1_e = d[2] * r;
        const double eS = G::EPA02S_d(c, BETA, d), eS_b = d[0];
        const double nda = G::CNDAD_hd(c, H, DH, RAL, DAILA, d), nda_a = d[0] * r, nda_l = d[1] * sl;
        const double ndr = G::CNDRD_hd(c, H, DH, RAL, RBETA, RARUD, DELESR, d);
        const double ndr_a = d[0] * r, ndr_b = d[1] * r, ndr_u = d[2] * r * sr, ndr_e = d[3] * r;
        const double ndt = G::CNDTD_hd(c, H, DH, RAL, DELESR, d), ndt_a = d[0] * r, ndt_e = d[1] * r;
        const double np = G::CMNP_hd(c, H, DH, RAL, d), np_a = d[0] * r;
        const double nr = G::CMNR_hd(c, H, DH, RAL, d), nr_a = d[0] * r;
        double nb, nb_ral, nb_rbeta;
        bump_d(var.cnrb, RAL, RBETA, nb, nb_ral, nb_rbeta);
        double fc = 1.0, fc_e = 0.0;  // the cndr_corrected variant's factor on CNDRD and its slope
        if (var.cndr_corrected) cndr_correction(in[2], fc, fc_e);
        const double kr = DRFLX3 * EPA43 * fc, kt = DTFLX3 * 0.30;
        out.CNM = n1 * eS + nda * DDA + ndr * (DRUDD * kr) + ndt * (DTFLX3 * DELEDD) + np * PB + nr * RB + DCNB * BETA + nb;
        g(5, kA) = n1_a * eS + nda_a * DDA + ndr_a * DRUDD * kr + ndt_a * DTFLX3 * DELEDD + np_a * PB + nr_a * RB + nb_ral * r;
        g(5, kB) = n1_b * eS + n1 * eS_b + ndr_b * DRUDD * kr + DCNB + nb_rbeta * r;
        g(5, kE) = n1_e * eS + ndr_e * DRUDD * kr + ndr * DRUDD * DRFLX3 * EPA43 * fc_e + ndt_e * DTFLX3 * DELEDD;
        g(5, kR) = (ndr_u * DRUDD + ndr) * kr;
        g(5, kL) = nda_l * DDA + nda + ndt * kt;
        rate.CMNP = np;
        rate.CMNR = nr;
    }
    return out;
}

// Which of the 16 model inputs (8 states, then 8 parameters) each dual's slots stand for.
constexpr std::array<int, 5> kAeroInputs = {kAlphaDeg, kBetaDeg, 8 + kElevatorDeg, 8 + kRudderDeg, 8 + kAileronDeg};
constexpr std::array<int, 6> kThrustInputs = {kSpeedKfps, 8 + kThrustLeftKlbf, 8 + kThrustRightKlbf,
                                              8 + kPitchVectorDeg, 8 + kYawVectorDeg, 8 + kTotalThrustKlbf};

template <class T, std::size_t N>
F15_INLINE std::array<T, N> gather(const std::array<int, N>& which, const double* U, const double* PAR) {
    std::array<T, N> out;
    for (std::size_t k = 0; k < N; ++k) {
        const double x = which[k] < 8 ? U[which[k]] : PAR[which[k] - 8];
        if constexpr (is_dual<T>::value) out[k] = T::input(x, static_cast<int>(k));
        else out[k] = x;
    }
    return out;
}

// PB, QB, RB: the rates made dimensionless, p b/(2V), q c/(2V), r b/(2V).
struct RateGroups {
    double PB, QB, RB;
};
F15_INLINE RateGroups rate_groups(const double* U) {
    const double half_over_v = 0.5 / (U[kSpeedKfps] * 1000.0);
    return {U[kRollRate] * BWING * half_over_v, U[kPitchRate] * CWING * half_over_v, U[kYawRate] * BWING * half_over_v};
}

F15_INLINE Totals<double> coeff(const ModelVariant& var, const ModelTables& tables, const double* c, const double* H,
                                const double* U, const double* PAR, const Trig& tr) {
    const RateGroups g = rate_groups(U);
    const auto a = aero_coeff(var, tables, c, H, gather<double>(kAeroInputs, U, PAR), g.PB, g.QB, g.RB, tr.SA, tr.CA);
    const auto t = thrust_coeff(var, gather<double>(kThrustInputs, U, PAR), tr);
    return {a.CX + t.CX, a.CY + t.CY, a.CZ + t.CZ, a.CLM + t.CLM, a.CMM + t.CMM, a.CNM + t.CNM};
}

// The coefficients and their gradients with respect to the 16 inputs (rows CX..CNM).
using CoefficientGradients = Eigen::Matrix<double, 6, 16>;
F15_INLINE Totals<double> coeff_with_gradients(const ModelVariant& var, const double* c, const double* U,
                                    const double* PAR, const double* H, const double* DH, const Trig& tr,
                                    CoefficientGradients& dC) {
    const RateGroups g = rate_groups(U);
    RateDerivatives rd;
    AeroGradient ga;
    const auto a = aero_coeff_gradient(var, c, H, DH, gather<double>(kAeroInputs, U, PAR), g.PB, g.QB, g.RB, tr.SA,
                                       tr.CA, ga, rd);
    const auto t = thrust_coeff(var, gather<ThrustDual>(kThrustInputs, U, PAR), tr);
    // Every column once: the aerodynamic and the thrust inputs are different columns; p, q, r are
    // neither (the rate terms below add to them and to V's); no coefficient depends on theta, phi.
    static_assert(kAeroInputs.size() + kThrustInputs.size() + 5 == 16);
    const ThrustDual* td[6] = {&t.CX, &t.CY, &t.CZ, &t.CLM, &t.CMM, &t.CNM};
    for (int r = 0; r < 6; ++r) {
        dC(r, kRollRate) = dC(r, kPitchRate) = dC(r, kYawRate) = dC(r, kThetaDeg) = dC(r, kPhiDeg) = 0.0;
        for (int k = 0; k < 5; ++k) dC(r, kAeroInputs[k]) = ga(r, k);
        for (int k = 0; k < 6; ++k) dC(r, kThrustInputs[k]) = td[r]->g[k];
    }
    // The rate terms, by hand: d(PB)/dp = b/2V, d(QB)/dq = c/2V, d(RB)/dr = b/2V, and each group
    // is proportional to 1/V (d/d(V/1000) of it is -group/(V/1000)).
    const double b2v = BWING * 0.5 / (U[kSpeedKfps] * 1000.0), c2v = CWING * 0.5 / (U[kSpeedKfps] * 1000.0);
    const double u8 = U[kSpeedKfps];
    dC(1, kRollRate) += rd.CFYP * b2v;
    dC(1, kYawRate) += rd.CFYR * b2v;
    dC(1, kSpeedKfps) -= (rd.CFYP * g.PB + rd.CFYR * g.RB) / u8;
    dC(3, kRollRate) += rd.CMLP * b2v;
    dC(3, kYawRate) += rd.CMLR * b2v;
    dC(3, kSpeedKfps) -= (rd.CMLP * g.PB + rd.CMLR * g.RB) / u8;
    dC(4, kPitchRate) += rd.CMMQ * c2v;
    dC(4, kSpeedKfps) -= rd.CMMQ * g.QB / u8;
    dC(5, kRollRate) += rd.CMNP * b2v;
    dC(5, kYawRate) += rd.CMNR * b2v;
    dC(5, kSpeedKfps) -= (rd.CMNP * g.PB + rd.CMNR * g.RB) / u8;
    return {a.CX + t.CX.v, a.CY + t.CY.v, a.CZ + t.CZ.v, a.CLM + t.CLM.v, a.CMM + t.CMM.v, a.CNM + t.CNM.v};
}

// The intermediate quantities of FUNX (spec section 5), shared by the value and the Jacobian.
struct EomTerms {
    double V, P, Q, R, CA, SA, CB, SB, CTHE, STHE, CPHI, SPHI, V2, K1V, G_V, ax, ay, az, TTHE;
};
F15_INLINE EomTerms eom_terms(const double* U, const Totals<double>& C, const Trig& tr) {
    EomTerms t;
    t.V = U[7] * 1000.0;
    t.P = U[2], t.Q = U[3], t.R = U[4];
    t.CA = tr.CA, t.SA = tr.SA, t.CB = tr.CB, t.SB = tr.SB;
    t.CTHE = tr.CTHE, t.STHE = tr.STHE, t.CPHI = tr.CPHI, t.SPHI = tr.SPHI;
    t.V2 = t.V * t.V;
    t.K1V = K1 * t.V;
    t.G_V = G / t.V;
    t.ax = t.K1V * C.CX - t.G_V * t.STHE;
    t.ay = t.K1V * C.CY + t.G_V * (t.CTHE * t.SPHI);
    t.az = t.K1V * C.CZ + t.G_V * (t.CTHE * t.CPHI);
    t.TTHE = t.STHE / t.CTHE;
    return t;
}

// FUNX: the equations of motion (spec section 5).
F15_INLINE std::array<double, 8> funx(const double* U, const Totals<double>& C, const EomTerms& t) {
    std::array<double, 8> F;
    F[0] = DEGRAD * (t.Q + (-(t.ax + t.R * t.SB) * t.SA + (t.az - t.P * t.SB) * t.CA) / t.CB);
    F[1] = DEGRAD * (-(t.ax * t.SB + t.R) * t.CA + t.ay * t.CB - (t.az * t.SB - t.P) * t.SA);
    F[2] = -K12 * (t.Q * t.R) + K13 * (t.P * t.Q) + (K14 * (C.CLM + K7 * C.CNM)) * t.V2;
    F[3] = (K8 * C.CMM) * t.V2 + K9 * (t.P * t.R) + K10 * (t.R * t.R - t.P * t.P);
    F[4] = K15 * (t.P * t.Q) - K16 * (t.Q * t.R) + (K17 * (K5 * C.CLM + C.CNM)) * t.V2;
    F[5] = DEGRAD * (t.Q * t.CPHI - t.R * t.SPHI);
    F[6] = DEGRAD * (t.P + t.TTHE * (t.Q * t.SPHI + t.R * t.CPHI));
    F[7] = U[7] * ((t.ax * t.CA + t.az * t.SA) * t.CB + t.ay * t.SB);
    return F;
}

// FUNX and its Jacobian, written straight into jac: dF/dC times the coefficients' gradients, column
// by column (both column-major, so every column is contiguous), plus the explicit dF/dU with the
// coefficients held, written out by hand from the lines of funx, entry by entry (no mostly-zero
// matrices to clear and multiply). The alpha, beta, theta, phi states are in degrees (a factor
// 1/DEGRAD on their derivatives), V/1000 in thousands (a factor 1000).
F15_INLINE std::array<double, 8> funx_with_jacobian(const double* U, const Totals<double>& C, const Trig& tr,
                                         const CoefficientGradients& dC, Jacobians& jac) {
    const EomTerms t = eom_terms(U, C, tr);
    const std::array<double, 8> F = funx(U, C, t);
    const double V = t.V, P = t.P, Q = t.Q, R = t.R, CA = t.CA, SA = t.SA, CB = t.CB, SB = t.SB;
    const double CTHE = t.CTHE, STHE = t.STHE, CPHI = t.CPHI, SPHI = t.SPHI, TTHE = t.TTHE;
    const double V2 = t.V2, K1V = t.K1V, G_V = t.G_V, G_V2 = G / V2, ax = t.ax, ay = t.ay, az = t.az;
    const double deg = 1.0 / DEGRAD;  // d(rad)/d(deg)
    constexpr double kfps = 1000.0;   // dV/d(V/1000)

    // dF/d(ax, ay, az): only F1, F2 and F8 depend on the specific forces (F1 not on ay).
    const double f1_ax = -DEGRAD * SA / CB, f1_az = DEGRAD * CA / CB;
    const double f2_ax = -DEGRAD * SB * CA, f2_ay = DEGRAD * CB, f2_az = -DEGRAD * SB * SA;
    const double f8_ax = U[7] * CA * CB, f8_ay = U[7] * SB, f8_az = U[7] * SA * CB;

    // dF/dC times dC/d(inputs): ax, ay, az change by K1 V per unit CX, CY, CZ; F3-F5 hold their own
    // CLM, CMM, CNM terms; F6 and F7 depend on no coefficient.
    const double k3 = K14 * V2, k4 = K8 * V2, k5 = K17 * V2;
    for (int k = 0; k < 16; ++k) {
        const double* d = &dC(0, k);
        double* j = k < 8 ? &jac.states(0, k) : &jac.params(0, k - 8);
        const double A0 = K1V * d[0], A1 = K1V * d[1], A2 = K1V * d[2];  // d(ax, ay, az)/d(input k)
        j[0] = f1_ax * A0 + f1_az * A2;
        j[1] = f2_ax * A0 + f2_ay * A1 + f2_az * A2;
        j[2] = k3 * (d[3] + K7 * d[5]);
        j[3] = k4 * d[4];
        j[4] = k5 * (K5 * d[3] + d[5]);
        j[5] = 0.0;
        j[6] = 0.0;
        j[7] = f8_ax * A0 + f8_ay * A1 + f8_az * A2;
    }

    // The specific forces' explicit partials in theta, phi (deg) and V/1000 (per thousand ft/s).
    const double ax_th = -G_V * CTHE * deg, ax_V = (K1 * C.CX + G_V2 * STHE) * kfps;
    const double ay_th = -G_V * STHE * SPHI * deg, ay_ph = G_V * CTHE * CPHI * deg;
    const double ay_V = (K1 * C.CY - G_V2 * CTHE * SPHI) * kfps;
    const double az_th = -G_V * STHE * CPHI * deg, az_ph = -G_V * CTHE * SPHI * deg;
    const double az_V = (K1 * C.CZ - G_V2 * CTHE * CPHI) * kfps;

    StateJacobian& J = jac.states;
    // F1 = DEGRAD (q + N1/CB), N1 = -(ax + r SB) SA + (az - p SB) CA.
    const double N1 = -(ax + R * SB) * SA + (az - P * SB) * CA;
    J(0, kAlphaDeg) += DEGRAD * (-(ax + R * SB) * CA - (az - P * SB) * SA) / CB * deg;
    J(0, kBetaDeg) += DEGRAD * ((-R * CB * SA - P * CB * CA) / CB + N1 * SB / (CB * CB)) * deg;
    J(0, kRollRate) += -DEGRAD * SB * CA / CB;
    J(0, kPitchRate) += DEGRAD;
    J(0, kYawRate) += -DEGRAD * SB * SA / CB;
    J(0, kThetaDeg) += f1_ax * ax_th + f1_az * az_th;
    J(0, kPhiDeg) += f1_az * az_ph;
    J(0, kSpeedKfps) += f1_ax * ax_V + f1_az * az_V;
    // F2 = DEGRAD (-(ax SB + r) CA + ay CB - (az SB - p) SA).
    J(1, kAlphaDeg) += DEGRAD * ((ax * SB + R) * SA - (az * SB - P) * CA) * deg;
    J(1, kBetaDeg) += DEGRAD * (-ax * CB * CA - ay * SB - az * CB * SA) * deg;
    J(1, kRollRate) += DEGRAD * SA;
    J(1, kYawRate) += -DEGRAD * CA;
    J(1, kThetaDeg) += f2_ax * ax_th + f2_ay * ay_th + f2_az * az_th;
    J(1, kPhiDeg) += f2_ay * ay_ph + f2_az * az_ph;
    J(1, kSpeedKfps) += f2_ax * ax_V + f2_ay * ay_V + f2_az * az_V;
    // F3, F4, F5: the moment equations (no ax, ay, az).
    J(2, kRollRate) += K13 * Q;
    J(2, kPitchRate) += -K12 * R + K13 * P;
    J(2, kYawRate) += -K12 * Q;
    J(2, kSpeedKfps) += 2.0 * K14 * (C.CLM + K7 * C.CNM) * V * kfps;
    J(3, kRollRate) += K9 * R - 2.0 * K10 * P;
    J(3, kYawRate) += K9 * P + 2.0 * K10 * R;
    J(3, kSpeedKfps) += 2.0 * K8 * C.CMM * V * kfps;
    J(4, kRollRate) += K15 * Q;
    J(4, kPitchRate) += K15 * P - K16 * R;
    J(4, kYawRate) += -K16 * Q;
    J(4, kSpeedKfps) += 2.0 * K17 * (K5 * C.CLM + C.CNM) * V * kfps;
    // F6 = DEGRAD (q CPHI - r SPHI).
    J(5, kPitchRate) = DEGRAD * CPHI;
    J(5, kYawRate) = -DEGRAD * SPHI;
    J(5, kPhiDeg) = DEGRAD * (-Q * SPHI - R * CPHI) * deg;
    // F7 = DEGRAD (p + TTHE (q SPHI + r CPHI)).
    J(6, kRollRate) = DEGRAD;
    J(6, kPitchRate) = DEGRAD * TTHE * SPHI;
    J(6, kYawRate) = DEGRAD * TTHE * CPHI;
    J(6, kThetaDeg) = DEGRAD * (Q * SPHI + R * CPHI) / (CTHE * CTHE) * deg;
    J(6, kPhiDeg) = DEGRAD * TTHE * (Q * CPHI - R * SPHI) * deg;
    // F8 = U8 W, W = (ax CA + az SA) CB + ay SB: the explicit U8 factor, then the forces' V dependence.
    const double W = (ax * CA + az * SA) * CB + ay * SB;
    J(7, kAlphaDeg) += U[7] * (-ax * SA + az * CA) * CB * deg;
    J(7, kBetaDeg) += U[7] * (-(ax * CA + az * SA) * SB + ay * CB) * deg;
    J(7, kThetaDeg) += f8_ax * ax_th + f8_ay * ay_th + f8_az * az_th;
    J(7, kPhiDeg) += f8_ay * ay_ph + f8_az * az_ph;
    J(7, kSpeedKfps) += W + (f8_ax * ax_V + f8_ay * ay_V + f8_az * az_V);
    return F;
}

template <class T>
F15_INLINE Coefficients as_coefficients(const Totals<T>& t) {
    return {value(t.CX), value(t.CY), value(t.CZ), value(t.CLM), value(t.CMM), value(t.CNM)};
}

}  // namespace

FastModel::FastModel(ModelVariant variant) : variant_(std::move(variant)) {
    generated::expand_literals(variant_.literals.data(), expanded_.data());
    alpha_polynomials_ = std::make_shared<const ModelTables>(expanded_.data(), variant_);
}

namespace {

// Every evaluation counts in the calling thread's record (evaluation_record.hpp), in each path.
static_assert(EvaluationRecord::kFits == 2 && static_cast<int>(PitchDampingFit::mcdonnell_new) == 0 &&
              static_cast<int>(PitchDampingFit::baumann_old) == 1);
// Returns U[kAlphaDeg], read once for the record and for RAL: the record's stores might alias U,
// so a second read would load it again (one instruction more an evaluation).
F15_INLINE double note(const ModelVariant& var, const double* U) {
    const double alpha_deg = U[kAlphaDeg];
    detail::note_evaluation(alpha_deg, static_cast<int>(var.cmq));
    return alpha_deg;
}

// The right-hand side after the alpha batch and the trigonometry, for both paths.
const ModelTables& tables(const std::shared_ptr<const AlphaPolynomials>& p) {
    return static_cast<const ModelTables&>(*p);
}

F15_INLINE StateVector rhs_rest(const ModelVariant& var, const ModelTables& tables, const double* E, const double* H,
                                const double* U, const double* PAR, const Trig& tr, Coefficients* coefficients) {
    const Totals<double> C = coeff(var, tables, E, H, U, PAR, tr);
    if (coefficients) *coefficients = as_coefficients(C);
    return StateVector(funx(U, C, eom_terms(U, C, tr)).data());
}

#if F15_HAVE_LIBMVEC
// The AVX2 path: the same operations on the same doubles, so the same bits, compiled for AVX2
// (three-operand VEX instructions: no register copies before each operation), the trigonometry
// inlined (trig_avx2). Taken where detail::avx2_trigonometry() holds, decided once when the
// library loads; a call before then (from a static initialiser) takes the baseline path.
__attribute__((target("avx2"))) StateVector rhs_avx2(const ModelVariant& var, const double* E,
                                                     const ModelTables& alpha, const double* U, const double* PAR,
                                                     Coefficients* coefficients) {
    const double alpha_deg = note(var, U);
    alignas(64) double H[AlphaPolynomials::kValues];
    alpha.evaluate(alpha_deg / DEGRAD, H);  // first, as in the baseline path
    const Trig tr = trig_avx2(U, PAR);
    return rhs_rest(var, alpha, E, H, U, PAR, tr, coefficients);
}
const bool kAvx2Path = detail::avx2_trigonometry();
#endif

// The baseline path (SSE2), a function of its own so that FastModel::rhs, choosing the path,
// sets up no stack frame. The alpha polynomials first, then the trigonometry: the two longest
// chains of the evaluation, started in this order, overlap best (measured: about 10 ns an
// evaluation against the other order). RAL as aero_coeff forms it.
[[gnu::noinline]] StateVector rhs_baseline(const ModelVariant& var, const double* E, const ModelTables& alpha,
                                           const double* U, const double* PAR, Coefficients* coefficients) {
    const double alpha_deg = note(var, U);
    alignas(64) double H[AlphaPolynomials::kValues];
    alpha.evaluate(alpha_deg / DEGRAD, H);
    const Trig tr = trig(U, PAR);
    return rhs_rest(var, alpha, E, H, U, PAR, tr, coefficients);
}

}  // namespace

StateVector FastModel::rhs(const StateVector& u, const ParamVector& p, Coefficients* coefficients) const {
#if F15_HAVE_LIBMVEC
    if (kAvx2Path) return rhs_avx2(variant_, expanded_.data(), tables(alpha_polynomials_), u.data(), p.data(), coefficients);
#endif
    return rhs_baseline(variant_, expanded_.data(), tables(alpha_polynomials_), u.data(), p.data(), coefficients);
}

namespace {

// F and the Jacobians after the alpha batch (values and slopes) and the trigonometry.
F15_INLINE StateVector jacobians_rest(const ModelVariant& var, const double* E, const double* H, const double* DH,
                                      const double* U, const double* PAR, const Trig& tr, Jacobians& jac,
                                      Coefficients* coefficients) {
    CoefficientGradients dC;
    const Totals<double> C = coeff_with_gradients(var, E, U, PAR, H, DH, tr, dC);
    if (coefficients) *coefficients = as_coefficients(C);
    const auto F = funx_with_jacobian(U, C, tr, dC, jac);
    return StateVector(F.data());
}

#if F15_HAVE_LIBMVEC
// The Jacobian's AVX2 path, as rhs_avx2 (the same bits as the baseline path).
__attribute__((target("avx2"))) StateVector jacobians_avx2(const ModelVariant& var, const double* E,
                                                           const AlphaPolynomials& alpha, const double* U,
                                                           const double* PAR, Jacobians& jac,
                                                           Coefficients* coefficients) {
    const double alpha_deg = note(var, U);
    alignas(64) double H[AlphaPolynomials::kValues], DH[AlphaPolynomials::kValues];
    alpha.evaluate_with_slopes(alpha_deg / DEGRAD, H, DH);  // first, as in rhs
    const Trig tr = trig_avx2(U, PAR);
    return jacobians_rest(var, E, H, DH, U, PAR, tr, jac, coefficients);
}
#endif

[[gnu::noinline]] StateVector jacobians_baseline(const ModelVariant& var, const double* E, const AlphaPolynomials& alpha,
                                                 const double* U, const double* PAR, Jacobians& jac,
                                                 Coefficients* coefficients) {
    const double alpha_deg = note(var, U);
    alignas(64) double H[AlphaPolynomials::kValues], DH[AlphaPolynomials::kValues];
    alpha.evaluate_with_slopes(alpha_deg / DEGRAD, H, DH);  // first, as in rhs
    const Trig tr = trig(U, PAR);
    return jacobians_rest(var, E, H, DH, U, PAR, tr, jac, coefficients);
}

}  // namespace

StateVector FastModel::rhs_and_jacobians(const StateVector& u, const ParamVector& p, Jacobians& jac,
                                         Coefficients* coefficients) const {
#if F15_HAVE_LIBMVEC
    if (kAvx2Path)
        return jacobians_avx2(variant_, expanded_.data(), *alpha_polynomials_, u.data(), p.data(), jac, coefficients);
#endif
    return jacobians_baseline(variant_, expanded_.data(), *alpha_polynomials_, u.data(), p.data(), jac, coefficients);
}

}  // namespace f15::model
