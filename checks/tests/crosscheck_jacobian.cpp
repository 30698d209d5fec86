// Check 3 of the model issue: the fast form's exact Jacobian (dF/dU and dF/dPAR) against finite
// differences of the REFERENCE form evaluated in 50 decimal digits (cpp_bin_float_50), so that the
// differences' own truncation and rounding are far below the tolerance and any disagreement is the
// fast form's.
//
// Two test cases:
//  - random points over the whole domain, both variants, both thrust inputs: central differences,
//    skipping (per column) any point within two steps of a non-smooth place of that column's input;
//  - every breakpoint of MODEL-SPEC.md section 6 ("Breakpoints and who owns them") and every |.|
//    kink: the Jacobian AT the boundary against the one-sided difference taken inside the piece
//    that owns the point, plus the nearest point on the other side against its own piece.
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "f15/model/fast_model.hpp"
#include "f15/reference/model.hpp"

using namespace f15;

namespace {

using Big = boost::multiprecision::cpp_bin_float_50;

// The Jacobian's columns: the 8 states, then the 8 parameters (the fast form's dF/dU | dF/dPAR).
constexpr int kInputs = model::kStates + model::kParams;
constexpr int kRudderColumn = model::kStates + model::kRudderDeg;
constexpr int kAileronColumn = model::kStates + model::kAileronDeg;
using Point = std::array<double, kInputs>;
using BigPoint = std::array<Big, kInputs>;
using BigRhs = std::array<Big, model::kStates>;
using FullJacobian = Eigen::Matrix<double, model::kStates, kInputs>;

// The bound, applied as |J_fast - J_fd| <= tol * (1 + |J_fd|). The entries are in the
// listing's mixed units (per deg, per rad/s, per klbf, per 1000 ft/s) and span 0 to ~1e3: the
// relative part keeps the large ones (dF/dU8, dF3/dalpha at 1000 ft/s) honest at 1e-8 of their
// size, the floor of 1 checks the small and structurally zero ones (e.g. dF/dPAR8 with
// per-engine thrust) to 1e-8 absolute, i.e. 1e-8 of the O(1) entries that set the eigenvalues.
// The fast form's own error (double rounding of cancelling terms up to ~1e3) measures <= 6e-13.
constexpr double kJacobianTolerance = 1e-8;
// Difference step relative to max(1, |x|): central truncation h^2 f'''/6 ~ 1e-24 f''', 50-digit
// rounding 1e-50/h ~ 1e-38; both vanish against the tolerance.
constexpr double kRelativeStep = 1e-12;
// A column is differenced centrally only if no non-smooth place is within this many steps.
constexpr double kSkipSteps = 2.0;
// "A few hundred" points, each in all four variant/thrust combinations (~0.13 ms per 50-digit
// FUNX, 32 per Jacobian: ~5 s in Release).
constexpr int kRandomPoints = 300;
constexpr std::uint64_t kRandomSeed = 0x15B1990ULL;
// Random contexts (the other 15 inputs) per breakpoint and side.
constexpr int kKinkContexts = 3;
constexpr std::uint64_t kKinkSeed = 0xB4EA4ULL;
// How far (in ulps of the input) to look for a double that both forms place on a given side
// (from 0 into the negatives the search crosses denormals that alpha/DEGRAD rounds to 0).
constexpr int kMaxUlpSearch = 64;
// Ulps a boundary point is moved into its side when it is not exactly on the boundary (see
// boundary_point): more than any last-ulp difference between the forms' RAL.
constexpr int kMarginUlps = 4;
// The fast form forms RAL = alpha / 57.29577951 in double (fast_model.cpp).
constexpr double kFastDegrad = 57.29577951;

std::string input_name(int column) {
    return column < model::kStates ? std::string(model::kStateNames[column])
                                   : std::string(model::kParamNames[column - model::kStates]);
}

// One variant / thrust-input combination, as both forms spell it.
struct Combination {
    std::string label;
    model::ModelVariant variant;
    reference::Options options;
};

std::vector<Combination> combinations() {
    std::vector<Combination> out;
    for (const char* name : {"mcdonnell_1990", "baumann_old_cmq"}) {
        for (const auto thrust : {model::ThrustInput::per_engine, model::ThrustInput::total_thrust}) {
            Combination c{std::string(name) + (thrust == model::ThrustInput::total_thrust ? "/total_thrust" : "/per_engine"),
                          model::variant_by_name(name), {}};
            c.variant.thrust = thrust;
            c.options.cmq = c.variant.cmq == model::PitchDampingFit::baumann_old ? reference::PitchDampingFit::baumann_old
                                                                                 : reference::PitchDampingFit::mcdonnell_new;
            c.options.thrust = thrust == model::ThrustInput::total_thrust ? reference::ThrustInput::total_thrust
                                                                          : reference::ThrustInput::per_engine;
            out.push_back(std::move(c));
        }
    }
    // The Cn-delta-r correction (its factor on CNDRD is C1 in the elevator, so central
    // differences apply everywhere).
    Combination c{"cndr_corrected/per_engine", model::variant_by_name("cndr_corrected"), {}};
    c.options.cndr_corrected = true;
    out.push_back(std::move(c));
    return out;
}

// The ranges: alpha [-20, 90], beta [-30, 30] deg, p q r [-3, 3] rad/s, theta phi
// [-85, 85] deg, V [150, 1000] ft/s; elevator [-30, 15], rudder +-30, aileron +-25 deg; engines
// [0, 30] klbf; vector angles +-20 deg; total thrust [0, 60] klbf.
class Sampler {
public:
    explicit Sampler(std::uint64_t seed) : rng_(seed) {}
    Point next() {
        return {uniform(-20, 90), uniform(-30, 30), uniform(-3, 3),   uniform(-3, 3),
                uniform(-3, 3),   uniform(-85, 85), uniform(-85, 85), uniform(0.150, 1.000),
                uniform(-30, 15), uniform(-30, 30), uniform(-25, 25), uniform(0, 30),
                uniform(0, 30),   uniform(-20, 20), uniform(-20, 20), uniform(0, 60)};
    }

private:
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
    std::mt19937_64 rng_;
};

BigRhs reference_rhs(const BigPoint& x, const reference::Options& options) {
    std::array<Big, 8> U, PAR;
    for (int i = 0; i < 8; ++i) {
        U[i] = x[i];
        PAR[i] = x[8 + i];
    }
    return reference::FUNX(U, PAR, options);
}

BigPoint to_big(const Point& x) {
    BigPoint b;
    for (int i = 0; i < kInputs; ++i) b[i] = Big(x[i]);  // exact: 53 bits into 166
    return b;
}

Big step_for(double x) { return Big(kRelativeStep) * Big(std::max(1.0, std::abs(x))); }

// d F / d x_column by the central difference of the 50-digit reference.
BigRhs central_difference(const Point& x, int column, const reference::Options& options) {
    const Big h = step_for(x[column]);
    BigPoint up = to_big(x), down = up;
    up[column] += h;
    down[column] -= h;
    const BigRhs fu = reference_rhs(up, options), fd = reference_rhs(down, options);
    BigRhs d;
    for (int i = 0; i < 8; ++i) d[i] = (fu[i] - fd[i]) / (2 * h);
    return d;
}

// d F / d x_column by the second-order one-sided difference on side `side` (+1 above, -1 below):
// f'(x) = side * (-3 f(x) + 4 f(x + side h) - f(x + 2 side h)) / (2h); truncation h^2 f'''/3.
BigRhs one_sided_difference(const Point& x, int column, int side, const reference::Options& options) {
    const Big h = step_for(x[column]);
    BigPoint x0 = to_big(x), x1 = x0, x2 = x0;
    x1[column] += side * h;
    x2[column] += 2 * side * h;
    const BigRhs f0 = reference_rhs(x0, options), f1 = reference_rhs(x1, options), f2 = reference_rhs(x2, options);
    BigRhs d;
    for (int i = 0; i < 8; ++i) d[i] = side * (-3 * f0[i] + 4 * f1[i] - f2[i]) / (2 * h);
    return d;
}

FullJacobian fast_jacobian(const model::FastModel& fast, const Point& x) {
    model::StateVector u;
    model::ParamVector p;
    for (int i = 0; i < 8; ++i) {
        u[i] = x[i];
        p[i] = x[8 + i];
    }
    model::Jacobians jac;
    fast.rhs_and_jacobians(u, p, jac);
    FullJacobian J;
    J << jac.states, jac.params;
    return J;
}

double scaled_error(double fast, const Big& fd) {
    return static_cast<double>(abs(Big(fast) - fd) / (1 + abs(fd)));
}

std::string describe(const Point& x) {
    std::ostringstream os;
    os.precision(17);
    os << "U = [";
    for (int i = 0; i < 8; ++i) os << (i ? ", " : "") << x[i];
    os << "]\n        PAR = [";
    for (int i = 8; i < 16; ++i) os << (i > 8 ? ", " : "") << x[i];
    os << "]";
    return os.str();
}

// The worst entry seen so far, for the report.
struct Worst {
    double error = -1.0;
    int row = -1, column = -1;
    double fast = 0.0;
    Big fd = 0;
    Point x{};
    std::string where;

    void offer(double e, int i, int j, double f, const Big& d, const Point& at, const std::string& label) {
        if (e > error) {
            error = e;
            row = i;
            column = j;
            fast = f;
            fd = d;
            x = at;
            where = label;
        }
    }
    void print(const std::string& title) const {
        if (row < 0) {
            std::cout << title << ": no entry checked\n";
            return;
        }
        std::cout << std::setprecision(17) << title << ": worst |J_fast - J_fd| / (1 + |J_fd|) = "
                  << std::setprecision(3) << error << " at dF(" << row + 1 << ")/d " << input_name(column) << " ("
                  << where << ")\n        fast " << std::setprecision(17) << fast << ", 50-digit difference "
                  << static_cast<double>(fd) << "\n        " << describe(x) << "\n";
    }
};

// ---- Non-smooth places (MODEL-SPEC.md section 6, "Breakpoints and who owns them") -------------

// How a family's own variable follows from the model input that is varied.
enum class Scale {
    radians,             // RAL = alpha/DEGRAD, RBETA = beta/DEGRAD
    degrees_round_trip,  // CMMQ_NEW's A = (alpha/DEGRAD)*DEGRAD, as both forms compute it
    degrees,             // beta (EPA02S/L), |beta|, |rudder|, |aileron| used as given
};
// What the fast form compares its double against.
enum class FastBoundary {
    exact_decimal,    // the generated families: tests rewritten to equal the exact decimal test
    double_constant,  // the bumps' guards: the literal rounded to double
    deg_over_degrad,  // the CFX blend: A1, A2 = 20/DEGRAD, 30/DEGRAD computed in double
};
// An input set so that the family under test dominates its Jacobian column (the sign is kept).
struct Emphasis {
    int column = -1;  // -1: none
    double magnitude = 0.0;
    bool set_value = false;  // true: column := magnitude (not just its size)
};

struct Kink {
    const char* family;
    int column;            // the input varied across the boundary
    Scale scale;
    const char* boundary;  // as printed, in the family's variable
    FastBoundary fast_boundary;
    int owner;               // +1: the boundary belongs to the piece above, -1: below, 0: C1 |.| kink
    const char* only_model;  // nullptr: any variant; else the variant that uses the family
    Emphasis emphasis;
};

constexpr Emphasis kRollRate{model::kRollRate, 3.0, false};
constexpr Emphasis kPitchRate{model::kPitchRate, 3.0, false};
constexpr Emphasis kYawRate{model::kYawRate, 3.0, false};
constexpr Emphasis kAileron{kAileronColumn, 25.0, false};
constexpr Emphasis kBeta{model::kBetaDeg, 30.0, false};
constexpr Emphasis kNone{};

// The table of section 6, plus the |.| kinks at beta, rudder and aileron = 0 (C1: each |.| is
// multiplied by a factor that vanishes there). Breakpoints of the CMMQ fits only in their variant.
const std::vector<Kink>& kinks() {
    using S = Scale;
    using B = FastBoundary;
    static const std::vector<Kink> table = {
        {"CFYP", 0, S::radians, "0.52359998", B::exact_decimal, +1, nullptr, kRollRate},
        {"CFYP", 0, S::radians, "0.610865", B::exact_decimal, -1, nullptr, kRollRate},
        {"CFYR", 0, S::radians, "-0.06981", B::exact_decimal, +1, nullptr, kYawRate},
        {"CFYR", 0, S::radians, "0.0", B::exact_decimal, +1, nullptr, kYawRate},
        {"CFYR", 0, S::radians, "0.523599", B::exact_decimal, -1, nullptr, kYawRate},
        {"CFYR", 0, S::radians, "0.61087", B::exact_decimal, -1, nullptr, kYawRate},
        {"CYDAD", 0, S::radians, "0.55851", B::exact_decimal, +1, nullptr, kAileron},
        {"CYDAD", 0, S::radians, "0.61087", B::exact_decimal, +1, nullptr, kAileron},
        {"CMLP", 0, S::radians, "0.29671", B::exact_decimal, +1, nullptr, kRollRate},
        {"CMLP", 0, S::radians, "0.34907", B::exact_decimal, +1, nullptr, kRollRate},
        {"CMLR", 0, S::radians, "0.7854", B::exact_decimal, +1, nullptr, kYawRate},
        {"CMLR", 0, S::radians, "0.87266", B::exact_decimal, -1, nullptr, kYawRate},
        {"DCLB", 0, S::radians, "0.0", B::exact_decimal, +1, nullptr, kBeta},
        {"DCLB", 0, S::radians, "0.209434", B::exact_decimal, -1, nullptr, kBeta},
        {"CMMQ_OLD", 0, S::radians, "0.25307", B::exact_decimal, -1, "baumann_old_cmq", kPitchRate},
        {"CMMQ_OLD", 0, S::radians, "0.29671", B::exact_decimal, +1, "baumann_old_cmq", kPitchRate},
        {"CMNP", 0, S::radians, "0.55851", B::exact_decimal, +1, nullptr, kRollRate},
        {"CMNP", 0, S::radians, "0.61087", B::exact_decimal, -1, nullptr, kRollRate},
        {"CMNR", 0, S::radians, "-0.069813", B::exact_decimal, -1, nullptr, kYawRate},
        {"CMNR", 0, S::radians, "0.0", B::exact_decimal, +1, nullptr, kYawRate},
        {"CMNR", 0, S::radians, "0.78539801", B::exact_decimal, -1, nullptr, kYawRate},
        {"CMNR", 0, S::radians, "0.95993102", B::exact_decimal, +1, nullptr, kYawRate},
        {"CFX blend", 0, S::radians, "20", B::deg_over_degrad, +1, nullptr, kNone},
        {"CFX blend", 0, S::radians, "30", B::deg_over_degrad, -1, nullptr, kNone},
        {"CMMQ_NEW", 0, S::degrees_round_trip, "10.0", B::exact_decimal, +1, "mcdonnell_1990", kPitchRate},
        {"CMMQ_NEW", 0, S::degrees_round_trip, "12.0", B::exact_decimal, +1, "mcdonnell_1990", kPitchRate},
        {"CMMQ_NEW", 0, S::degrees_round_trip, "40.0", B::exact_decimal, +1, "mcdonnell_1990", kPitchRate},
        {"CMMQ_NEW", 0, S::degrees_round_trip, "45.0", B::exact_decimal, +1, "mcdonnell_1990", kPitchRate},
        {"CYRB", 0, S::radians, "0.6108652", B::double_constant, +1, nullptr, {model::kBetaDeg, 5.0, true}},
        {"CNRB", 0, S::radians, "0.69813", B::double_constant, +1, nullptr, {model::kBetaDeg, 5.0, true}},
        {"EPA02S", 1, S::degrees, "-1.0", B::exact_decimal, +1, nullptr, kNone},
        {"EPA02S", 1, S::degrees, "1.0", B::exact_decimal, -1, nullptr, kNone},
        {"EPA02L", 1, S::degrees, "-5.0", B::exact_decimal, +1, nullptr, kNone},
        {"EPA02L", 1, S::degrees, "5.0", B::exact_decimal, -1, nullptr, kNone},
        {"CYRB", 1, S::radians, "-0.0872665", B::double_constant, +1, nullptr, {model::kAlphaDeg, 55.0, true}},
        {"CYRB", 1, S::radians, "0.1745329", B::double_constant, -1, nullptr, {model::kAlphaDeg, 55.0, true}},
        {"CNRB", 1, S::radians, "-0.174532", B::double_constant, +1, nullptr, {model::kAlphaDeg, 60.0, true}},
        {"CNRB", 1, S::radians, "0.34906", B::double_constant, -1, nullptr, {model::kAlphaDeg, 60.0, true}},
        {"|beta|", 1, S::degrees, "0.0", B::exact_decimal, 0, nullptr, kNone},
        {"|rudder|", kRudderColumn, S::degrees, "0.0", B::exact_decimal, 0, nullptr, kNone},
        {"|aileron|", kAileronColumn, S::degrees, "0.0", B::exact_decimal, 0, nullptr, kNone},
    };
    return table;
}

const Big& big_degrad() {
    static const Big d = reference::DEGRAD<Big>();
    return d;
}

// The family's variable at input x, as the reference computes it (50 digits) ...
Big reference_variable(const Kink& k, double x) {
    switch (k.scale) {
        case Scale::radians: return Big(x) / big_degrad();
        case Scale::degrees_round_trip: return (Big(x) / big_degrad()) * big_degrad();
        case Scale::degrees: break;
    }
    return Big(x);
}
// ... and as the fast form computes it (double, then exactly into 50 digits).
Big fast_variable(const Kink& k, double x) {
    switch (k.scale) {
        case Scale::radians: return Big(x / kFastDegrad);
        case Scale::degrees_round_trip: return Big((x / kFastDegrad) * kFastDegrad);
        case Scale::degrees: break;
    }
    return Big(x);
}
Big reference_boundary(const Kink& k) {
    if (k.fast_boundary == FastBoundary::deg_over_degrad) return Big(k.boundary) / big_degrad();
    return Big(k.boundary);
}
Big fast_boundary(const Kink& k) {
    switch (k.fast_boundary) {
        case FastBoundary::exact_decimal: return Big(k.boundary);
        case FastBoundary::double_constant: return Big(std::strtod(k.boundary, nullptr));
        case FastBoundary::deg_over_degrad: return Big(std::strtod(k.boundary, nullptr) / kFastDegrad);
    }
    return Big(k.boundary);
}
// The boundary in the units of the varied input (deg), for the skip test and the search start.
double boundary_in_input_units(const Kink& k) {
    const Big b = reference_boundary(k);
    return static_cast<double>(k.scale == Scale::radians ? b * big_degrad() : b);
}

// Does the piece on `side` own variable v? Strictly inside, or at the boundary if it owns it.
bool on_side(const Big& v, const Big& boundary, int side, int owner) {
    if (v == boundary) return owner == 0 || owner == side;
    return side > 0 ? v > boundary : v < boundary;
}

// Every non-smooth place of each input column (in the input's units).
const std::array<std::vector<double>, kInputs>& non_smooth_places() {
    static const auto places = [] {
        std::array<std::vector<double>, kInputs> p;
        for (const Kink& k : kinks()) p[k.column].push_back(boundary_in_input_units(k));
        return p;
    }();
    return places;
}

bool near_non_smooth_place(const Point& x, int column) {
    const double h = kRelativeStep * std::max(1.0, std::abs(x[column]));
    for (const double b : non_smooth_places()[column]) {
        if (std::abs(x[column] - b) <= kSkipSteps * h) return true;
    }
    return false;
}

// The point used on `side` of a boundary. Where the boundary is a double that both forms hit
// exactly (alpha = 0, beta = +-1, +-5, 0, a control at 0, ...), the boundary itself if `side`
// owns it: that tests the listing's <= versus <. Otherwise the first double that both forms put
// on `side`, moved kMarginUlps further in, so that a last-ulp difference in how a form rounds its
// RAL cannot pick the other piece: the point is still within ~1e-15 (relative) of the boundary,
// far inside the 1e-12 steps of the difference. NaN if nothing is found within kMaxUlpSearch.
double boundary_point(const Kink& k, int side, bool& exactly_at_boundary) {
    const Big rb = reference_boundary(k), fb = fast_boundary(k);
    const double toward = side > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    double x = boundary_in_input_units(k);
    exactly_at_boundary = false;
    for (int n = 0; n < kMaxUlpSearch; ++n) {
        const Big rv = reference_variable(k, x), fv = fast_variable(k, x);
        if (on_side(rv, rb, side, k.owner) && on_side(fv, fb, side, k.owner)) {
            exactly_at_boundary = rv == rb && fv == fb;
            if (!exactly_at_boundary) {
                for (int m = 0; m < kMarginUlps; ++m) x = std::nextafter(x, toward);
            }
            return x;
        }
        x = std::nextafter(x, toward);
    }
    return std::numeric_limits<double>::quiet_NaN();
}

void apply(const Emphasis& e, Point& x) {
    if (e.column < 0) return;
    x[e.column] = e.set_value ? e.magnitude : std::copysign(e.magnitude, x[e.column]);
}

}  // namespace

TEST_CASE("fast Jacobian = central differences of the 50-digit reference at random points",
          "[crosscheck][jacobian]") {
    const auto start = std::chrono::steady_clock::now();
    const auto combos = combinations();
    std::vector<model::FastModel> fast;
    for (const auto& c : combos) fast.emplace_back(c.variant);

    Sampler sampler(kRandomSeed);
    Worst worst;
    Worst worst_large;  // among entries with |J| > 1, where the test is relative
    long checked = 0, failures = 0, skipped_columns = 0;
    std::vector<std::string> first_failures;
    for (int k = 0; k < kRandomPoints; ++k) {
        const Point x = sampler.next();
        for (std::size_t c = 0; c < combos.size(); ++c) {
            const FullJacobian J = fast_jacobian(fast[c], x);
            for (int j = 0; j < kInputs; ++j) {
                if (near_non_smooth_place(x, j)) {
                    ++skipped_columns;
                    continue;
                }
                const BigRhs d = central_difference(x, j, combos[c].options);
                for (int i = 0; i < 8; ++i) {
                    const double e = scaled_error(J(i, j), d[i]);
                    ++checked;
                    worst.offer(e, i, j, J(i, j), d[i], x, combos[c].label);
                    if (abs(d[i]) > 1) worst_large.offer(e, i, j, J(i, j), d[i], x, combos[c].label);
                    if (!(e <= kJacobianTolerance)) {
                        ++failures;
                        if (first_failures.size() < 10) {
                            std::ostringstream os;
                            os.precision(17);
                            os << "dF(" << i + 1 << ")/d " << input_name(j) << " (" << combos[c].label << "): fast "
                               << J(i, j) << ", fd " << static_cast<double>(d[i]) << ", scaled error " << e
                               << "\n        " << describe(x);
                            first_failures.push_back(os.str());
                        }
                    }
                }
            }
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "[jacobian] " << kRandomPoints << " random points x " << combos.size() << " combinations, " << checked
              << " entries checked, " << skipped_columns << " columns skipped (within " << kSkipSteps
              << " steps of a non-smooth place), " << failures << " above " << kJacobianTolerance << ", "
              << std::setprecision(3) << seconds << " s\n";
    worst.print("[jacobian] random points");
    worst_large.print("[jacobian] random points, entries |J| > 1");
    for (const auto& f : first_failures) std::cout << "  FAIL " << f << "\n";
    CHECK(failures == 0);
    CHECK(worst.error <= kJacobianTolerance);
}

TEST_CASE("fast Jacobian = one-sided differences of the owning piece at breakpoints and kinks",
          "[crosscheck][jacobian]") {
    const auto start = std::chrono::steady_clock::now();
    const auto combos = combinations();
    std::vector<model::FastModel> fast;
    for (const auto& c : combos) fast.emplace_back(c.variant);

    Sampler sampler(kKinkSeed);
    Worst worst;
    long checked = 0, failures = 0;
    int discriminating = 0;
    std::vector<std::string> first_failures;
    std::cout << "[jacobian] breakpoints: family, boundary (deg), owner, point used on each side (ulps from the\n"
              << "           double nearest the boundary; '=' exactly at it in both forms), worst scaled error, and the\n"
              << "           largest scaled slope jump of the varied column across the boundary\n";
    for (const Kink& k : kinks()) {
        // The owner's side first; a C1 |.| kink is checked from both sides at the kink itself.
        const std::array<int, 2> sides = k.owner == 0 ? std::array<int, 2>{+1, -1} : std::array<int, 2>{k.owner, -k.owner};
        std::array<double, 2> at{};
        std::array<bool, 2> exact{};
        for (int s = 0; s < 2; ++s) at[s] = boundary_point(k, sides[s], exact[s]);
        INFO(k.family << " at " << k.boundary);
        REQUIRE(std::isfinite(at[0]));
        REQUIRE(std::isfinite(at[1]));
        // A boundary the input hits exactly must be tested exactly there (the <= versus < of the listing).
        const double nearest = boundary_in_input_units(k);
        if (reference_variable(k, nearest) == reference_boundary(k)) CHECK(exact[0]);

        double worst_here = 0.0, jump_here = 0.0;
        for (int ctx = 0; ctx < kKinkContexts; ++ctx) {
            Point base = sampler.next();
            apply(k.emphasis, base);
            std::size_t c = ctx % combos.size();
            if (k.only_model) {  // the CMMQ fits: the variant that uses them, thrust input alternating
                c = (std::string(k.only_model) == "mcdonnell_1990" ? 0 : 2) + ctx % 2;
            }
            std::array<BigRhs, 2> column_fd;
            for (int s = 0; s < 2; ++s) {
                Point x = base;
                x[k.column] = at[s];
                const FullJacobian J = fast_jacobian(fast[c], x);
                for (int j = 0; j < kInputs; ++j) {
                    BigRhs d;
                    if (j == k.column) {
                        d = one_sided_difference(x, j, sides[s], combos[c].options);
                        column_fd[s] = d;
                    } else if (near_non_smooth_place(x, j)) {
                        continue;
                    } else {
                        d = central_difference(x, j, combos[c].options);
                    }
                    for (int i = 0; i < 8; ++i) {
                        const double e = scaled_error(J(i, j), d[i]);
                        ++checked;
                        worst_here = std::max(worst_here, e);
                        worst.offer(e, i, j, J(i, j), d[i], x,
                                    std::string(k.family) + " " + k.boundary + (s == 0 ? " owner side, " : " other side, ") +
                                        combos[c].label);
                        if (!(e <= kJacobianTolerance)) {
                            ++failures;
                            if (first_failures.size() < 10) {
                                std::ostringstream os;
                                os.precision(17);
                                os << k.family << " " << k.boundary << (s == 0 ? " (owner side)" : " (other side)")
                                   << ": dF(" << i + 1 << ")/d " << input_name(j) << " (" << combos[c].label
                                   << "): fast " << J(i, j) << ", fd " << static_cast<double>(d[i]) << ", scaled error "
                                   << e << "\n        " << describe(x);
                                first_failures.push_back(os.str());
                            }
                        }
                    }
                }
            }
            for (int i = 0; i < 8; ++i) {
                jump_here = std::max(jump_here, static_cast<double>(abs(column_fd[0][i] - column_fd[1][i]) /
                                                                    (1 + abs(column_fd[0][i]))));
            }
        }
        if (jump_here > kJacobianTolerance) ++discriminating;
        const double b = boundary_in_input_units(k);
        auto ulps = [b](double x) {
            long n = 0;
            for (double y = b; y != x && n <= kMaxUlpSearch + kMarginUlps; y = std::nextafter(y, x)) ++n;
            return n;
        };
        std::cout << "  " << std::left << std::setw(10) << k.family << std::right << " " << std::setw(8)
                  << input_name(k.column) << " = " << std::setw(11) << std::setprecision(7) << b << "  owner "
                  << (k.owner > 0 ? "above" : k.owner < 0 ? "below" : "C1   ") << "  points " << (exact[0] ? "=" : "")
                  << (at[0] >= b ? "+" : "-") << ulps(at[0]) << " / " << (exact[1] ? "=" : "") << (at[1] >= b ? "+" : "-")
                  << ulps(at[1]) << "  worst " << std::setprecision(2) << std::scientific << worst_here << "  jump "
                  << jump_here << std::defaultfloat << "\n";
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "[jacobian] " << kinks().size() << " non-smooth places x " << kKinkContexts << " contexts x 2 sides, "
              << checked << " entries checked, " << failures << " above " << kJacobianTolerance << "; "
              << discriminating << " places have a slope jump above the tolerance (there the check tells the pieces apart), "
              << std::setprecision(3) << seconds << " s\n";
    worst.print("[jacobian] breakpoints and kinks");
    for (const auto& f : first_failures) std::cout << "  FAIL " << f << "\n";
    CHECK(failures == 0);
    CHECK(worst.error <= kJacobianTolerance);
}
