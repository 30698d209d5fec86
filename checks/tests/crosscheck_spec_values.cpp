// The numbers of MODEL-SPEC.md section 14 that need no solver: (b) the K constants, printed
// against their formulas, recomputed in 50 digits from the JSON; (a) the value jumps at every
// family breakpoint, recomputed with the reference form; (c) the longitudinal coefficient table.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "f15/model/spec_json.hpp"
#include "f15/reference/model.hpp"
#include "f15/spec_eval/spec_eval.hpp"

namespace {

namespace ref = f15::reference;
using f15::spec_eval::Real;
using L = long double;
using Json = nlohmann::ordered_json;  // file order: each K formula only uses K's listed before it

const Json& spec_json() {
    static const Json j = [] {
        const std::string_view text = f15::model::spec_json();
        return Json::parse(text.begin(), text.end());
    }();
    return j;
}

const f15::spec_eval::SpecEvaluator& evaluator() {
    static const f15::spec_eval::SpecEvaluator e;
    return e;
}

// Agreement to n significant digits: within half a unit of the n-th digit of `expected`.
bool agrees_to_digits(double actual, double expected, int digits) {
    if (expected == 0) return actual == 0;
    const double unit = std::pow(10.0, std::floor(std::log10(std::abs(expected))) - (digits - 1));
    return std::abs(actual - expected) <= 0.5 * unit;
}

// The K formulas of k_constants evaluated in order in 50 digits over `names` (the constants).
std::map<std::string, Real> k_formulas(std::map<std::string, Real> names) {
    std::map<std::string, Real> k;
    for (const auto& [name, entry] : spec_json().at("k_constants").items()) {
        k[name] = f15::spec_eval::evaluate_expression(entry.at("formula").get<std::string>(), names);
        names[name] = k[name];  // later formulas use earlier K's (K12 = (K2+K3)/(1-K3))
    }
    return k;
}

// The printed K values (a printed value may name another K: K16 = K13).
std::map<std::string, Real> k_printed() {
    std::map<std::string, Real> printed;
    for (const auto& [name, entry] : spec_json().at("k_constants").items()) {
        if (!entry.contains("printed")) continue;  // intermediates K2, K3, K4, K6, K11
        printed[name] = f15::spec_eval::evaluate_expression(entry.at("printed").get<std::string>(), printed);
    }
    return printed;
}

double relative_difference(const Real& printed, const Real& formula) {
    return (abs(printed - formula) / abs(formula)).convert_to<double>();
}

// ------------------------------------------------------------------------------------------------
// Section 14(a): the reference form at a breakpoint.
// ------------------------------------------------------------------------------------------------
enum class Owner { left, right };

struct JumpRow {
    const char* family;
    const char* breakpoint;  // as printed in the table (and in the listing test)
    double left, right, jump;
    Owner owner;  // "bound belongs to"
};

// MODEL-SPEC.md section 14(a), "Breakpoint jumps" table: family, breakpoint, left, right, value
// jump, bound belongs to (left/right printed to 6 significant digits, the jump to 4). The CFX
// rows are in kCfxJumps; the CMMQ_NEW rows are documented discrepancies (see their test case).
const std::vector<JumpRow> kJumps = {
    {"CFYP", "0.52359998", 0.00235486, 0.00236511, 1.025e-05, Owner::right},
    {"CFYP", "0.610865", -2.88642e-08, 0, 2.886e-08, Owner::left},
    {"CFYR", "-0.06981", 0.35, 0.35, -1.000e-08, Owner::right},
    {"CFYR", "0", 0.354686, 0.354686, -7.058e-08, Owner::right},
    {"CFYR", "0.523599", 0.0018982, 0.00193782, 3.962e-05, Owner::left},
    {"CFYR", "0.61087", 2.19052e-08, 0, -2.191e-08, Owner::left},
    {"CYDAD", "0.55851", 0.000238938, 0.00023894, 2.413e-09, Owner::right},
    {"CYDAD", "0.61087", 0.00039127, 0.00039124, -3.028e-08, Owner::right},
    {"CMLP", "0.29671", -0.163526, -0.163526, 1.046e-08, Owner::right},
    {"CMLP", "0.34907", -0.143082, -0.143082, 4.353e-08, Owner::right},
    {"CMLR", "0.7854", 0.092553, 0.0925579, 4.880e-06, Owner::right},
    {"CMLR", "0.87266", 0.0698104, 0.0699398, 1.295e-04, Owner::left},
    {"DCLB", "0", -6e-05, -6e-05, 0.000e+00, Owner::right},
    {"DCLB", "0.209434", 8.04062e-12, 0, -8.041e-12, Owner::left},
    {"CMMQ_OLD", "0.25307", -8.49269, -8.49266, 2.348e-05, Owner::left},
    {"CMMQ_OLD", "0.29671", -8.32736, -8.32738, -2.429e-05, Owner::right},
    {"CMNP", "0.55851", -0.0702328, -0.0702324, 4.000e-07, Owner::right},
    {"CMNP", "0.61087", -0.0167578, -0.016773, -1.524e-05, Owner::left},
    {"CMNR", "-0.069813", -0.2805, -0.2805, 5.200e-09, Owner::left},
    {"CMNR", "0", -0.280715, -0.280715, -3.750e-08, Owner::right},
    {"CMNR", "0.78539801", -0.109631, -0.109695, -6.404e-05, Owner::left},
    {"CMNR", "0.95993102", -0.11, -0.11, -2.535e-09, Owner::right},
    {"EPA02S", "-1", -1, -1, 0.000e+00, Owner::right},
    {"EPA02S", "1", 1, 1, 0.000e+00, Owner::left},
    {"EPA02L", "-5", -1, -1, 0.000e+00, Owner::right},
    {"EPA02L", "5", 1, 1, 0.000e+00, Owner::left},
};

struct CfxJumpRow {
    double elevator_deg, alpha_deg;
    double left, right, jump;
};

// MODEL-SPEC.md section 14(a), the CFX rows, "probed at +/-1e-7 deg" (breakpoints A1 = 20/DEGRAD
// printed 0.34906585 and A2 = 30/DEGRAD printed 0.52359878): left, right, value jump.
const std::vector<CfxJumpRow> kCfxJumps = {
    {-25, 20, 0.345126, 0.345126, 9.661e-09}, {-25, 30, 0.897881, 0.897881, 7.671e-09},
    {0, 20, 0.538185, 0.538185, 1.404e-08},   {0, 30, 0.931153, 0.931153, 7.671e-09},
    {15, 20, 0.725826, 0.725826, 1.795e-08},  {15, 30, 1.00705, 1.00705, 7.671e-09},
};

// The table prints the jump to 4 significant digits: half a unit of the 4th digit is 5e-4 relative.
constexpr double kJumpRelative = 5e-4;
// The table prints left and right values to 6 significant digits (%.6g): 5e-6 relative.
constexpr double kSideRelative = 5e-6;
// Absolute floor: below 1e-12 the table's digits are rounding of values that are 0 or nearly so.
constexpr double kAbsoluteFloor = 1e-12;
// The JSON's formula_value entries are double evaluations of a few operations: a few ulps; 1e-14 leaves margin.
constexpr double kJsonFormulaTolerance = 1e-14;
// An identity evaluated in 50 digits agrees to ~1e-49 after a few operations; 1e-40 leaves margin.
constexpr double kIdentityTolerance = 1e-40;
// Section 14(c) prints CFZ1, CFX, CMM1 to 4 decimals: half a unit of the last printed digit.
constexpr double kFourDecimals = 0.5e-4;
// Section 14(c) prints CMMQ to 3 decimals: half a unit of the last printed digit.
constexpr double kThreeDecimals = 0.5e-3;
// Section 14(a) prints the CYRB guard step to 3 significant digits (-4.85e-09): 5e-3 relative.
constexpr double kThreeDigits = 5e-3;

bool within(double actual, double expected, double relative) {
    return std::abs(actual - expected) <= std::max(relative * std::abs(expected), kAbsoluteFloor);
}

const std::map<std::string, std::function<L(L)>>& one_variable_families() {
    static const std::map<std::string, std::function<L(L)>> table = {
        {"CFYP", [](L x) { return ref::CFYP(x); }},         {"CFYR", [](L x) { return ref::CFYR(x); }},
        {"CYDAD", [](L x) { return ref::CYDAD(x); }},       {"CMLP", [](L x) { return ref::CMLP(x); }},
        {"CMLR", [](L x) { return ref::CMLR(x); }},         {"DCLB", [](L x) { return ref::DCLB(x); }},
        {"CMMQ_OLD", [](L x) { return ref::CMMQ_OLD(x); }}, {"CMNP", [](L x) { return ref::CMNP(x); }},
        {"CMNR", [](L x) { return ref::CMNR(x); }},         {"EPA02S", [](L x) { return ref::EPA02S(x); }},
        {"EPA02L", [](L x) { return ref::EPA02L(x); }},     {"CMMQ_NEW", [](L x) { return ref::CMMQ_NEW(x); }},
    };
    return table;
}

struct SideValues {
    L left, right;
};

// Left and right piece at the breakpoint: the piece that owns it at the breakpoint itself (the
// reference tests against the same long double literal), the other one a long double ulp away.
SideValues at_breakpoint(const std::function<L(L)>& f, const char* text, Owner owner) {
    const L b = std::strtold(text, nullptr);
    const L below = std::nextafter(b, -INFINITY), above = std::nextafter(b, INFINITY);
    return owner == Owner::right ? SideValues{f(below), f(b)} : SideValues{f(b), f(above)};
}

// The reference form's CFX as COEFF forms it (other variables 0): CFX1 of the CL artifact, CFX2.
L reference_cfx(L ral, L delesr) {
    const L cl = ref::CL_ARTIFACT(ref::CFZ1(ral, delesr));
    return ref::CFX(ral, ref::CFX1(cl), ref::CFX2(ral, delesr));
}

}  // namespace

TEST_CASE("K constants: printed against formula, relative differences as tabulated", "[crosscheck][spec]") {
    const auto formula = k_formulas(evaluator().constants());
    const auto printed = k_printed();
    CHECK(printed.size() == 12);  // K1, K5, K7..K10, K12..K17 are printed in FUNC
    for (const auto& [name, entry] : spec_json().at("k_constants").items()) {
        INFO(name << " = " << entry.at("formula").get<std::string>() << " = " << formula.at(name).str(20));
        // The JSON's formula values are double evaluations: equal to ours to a few ulps.
        const double json_formula = entry.at("formula_value").get<double>();
        CHECK(relative_difference(Real(json_formula), formula.at(name)) < kJsonFormulaTolerance);
        if (!printed.count(name)) continue;
        const double ours = relative_difference(printed.at(name), formula.at(name));
        const double tabulated = entry.at("relative_difference_printed_vs_formula").get<double>();
        INFO("printed " << printed.at(name).str(12) << ", relative difference " << ours << " vs tabulated " << tabulated);
        CHECK(agrees_to_digits(ours, tabulated, 2));
    }
}

TEST_CASE("K16 = K13 is an identity of the K formulas", "[crosscheck][spec]") {
    const auto& c = evaluator().constants();
    const auto k = k_formulas(c);
    // (1+K2)*K7 = (1-K4)*K5 = IXZ*(IX - IY + IZ)/(IX*IZ) (spec section 4), so K16 = K13 exactly.
    CHECK(relative_difference(k.at("K16"), k.at("K13")) < kIdentityTolerance);
    const Real common = c.at("IXZ") * (c.at("IX") - c.at("IY") + c.at("IZ")) / (c.at("IX") * c.at("IZ"));
    CHECK(relative_difference((1 + k.at("K2")) * k.at("K7"), common) < kIdentityTolerance);
    CHECK(relative_difference((1 - k.at("K4")) * k.at("K5"), common) < kIdentityTolerance);
    // And the listing's K16 = K13 assignment gives the printed K16 the printed K13.
    CHECK(k_printed().at("K16") == k_printed().at("K13"));
}

TEST_CASE("printed K1 is the formula with RMASS = 37000./32.174 formed in single precision", "[crosscheck][spec]") {
    // Fortran REAL literals: 37000. and 32.174 are single precision and so is their quotient.
    const float rmass_single = 37000.0f / 32.174f;
    auto names = evaluator().constants();
    const Real printed_k1 = k_printed().at("K1");
    const Real double_formula = k_formulas(names).at("K1");
    names["RMASS"] = Real(rmass_single);
    const Real single_formula = k_formulas(names).at("K1");
    INFO("RMASS single " << std::setprecision(17) << rmass_single << "; K1 single " << single_formula.str(15)
                         << ", exact " << double_formula.str(15) << ", printed " << printed_k1.str(15));
    CHECK(agrees_to_digits(single_formula.convert_to<double>(), printed_k1.convert_to<double>(), 10));
    CHECK_FALSE(agrees_to_digits(double_formula.convert_to<double>(), printed_k1.convert_to<double>(), 10));
}

TEST_CASE("breakpoint jumps of section 14(a) reproduce with the reference form", "[crosscheck][spec]") {
    for (const JumpRow& row : kJumps) {
        const SideValues v = at_breakpoint(one_variable_families().at(row.family), row.breakpoint, row.owner);
        const double left = static_cast<double>(v.left), right = static_cast<double>(v.right);
        const double jump = static_cast<double>(v.right - v.left);
        INFO(row.family << " at " << row.breakpoint << ": left " << std::setprecision(8) << left << ", right " << right
                        << ", jump " << jump << " (table " << row.left << ", " << row.right << ", " << row.jump << ")");
        CHECK(within(jump, row.jump, kJumpRelative));
        CHECK(within(left, row.left, kSideRelative));
        CHECK(within(right, row.right, kSideRelative));
    }
}

TEST_CASE("section 14(a)'s 'bound belongs to' column matches the spec's intervals", "[crosscheck][spec]") {
    // The piece holding at the exact breakpoint, in 50 digits, is the one the table names.
    const Real nudge("1e-30");
    for (const JumpRow& row : kJumps) {
        INFO(row.family << " at " << row.breakpoint);
        const Real b = f15::spec_eval::parse_decimal(row.breakpoint);
        const std::size_t at = evaluator().piece_index(row.family, {b});
        const std::size_t below = evaluator().piece_index(row.family, {b - nudge});
        const std::size_t above = evaluator().piece_index(row.family, {b + nudge});
        CHECK(below != above);
        CHECK(at == (row.owner == Owner::right ? above : below));
    }
}

TEST_CASE("CFX jumps of section 14(a) reproduce with the reference form probed at +/-1e-7 deg", "[crosscheck][spec]") {
    // The table probes CFX one-sidedly, 1e-7 deg either side of 20 and 30 deg: the blend is C1, so
    // its "jump" is the slope times 2e-7 deg, not a discontinuity.
    const L degrad = ref::DEGRAD<L>();
    for (const CfxJumpRow& row : kCfxJumps) {
        const L delesr = static_cast<L>(row.elevator_deg) / degrad;
        const L left = reference_cfx((static_cast<L>(row.alpha_deg) - 1e-7L) / degrad, delesr);
        const L right = reference_cfx((static_cast<L>(row.alpha_deg) + 1e-7L) / degrad, delesr);
        const double jump = static_cast<double>(right - left);
        INFO("CFX at elevator " << row.elevator_deg << " deg, alpha " << row.alpha_deg << " deg: left "
                                << std::setprecision(8) << static_cast<double>(left) << ", right "
                                << static_cast<double>(right) << ", jump " << jump << " (table " << row.jump << ")");
        CHECK(within(jump, row.jump, kJumpRelative));
        CHECK(within(static_cast<double>(left), row.left, kSideRelative));
        CHECK(within(static_cast<double>(right), row.right, kSideRelative));
    }
}

TEST_CASE("CMMQ_NEW rows of section 14(a): known discrepancy, the tabulated jumps are 1e-9 deg differences",
          "[crosscheck][spec]") {
    // Known discrepancy of MODEL-SPEC.md section 14(a). At A = 10, 12, 40, 45 deg the ramps are
    // exactly 1 or 0 (R1(10) = 1, R1(12) = 1 - 3 + 2 = 0, R3(40) = 1, R3(45) = 1 - 3 + 2 = 0), so
    // the right piece equals the left one AT the breakpoint: the value jump is exactly 0, and the
    // reference form gives 0 to its rounding. The table's non-zero "value jumps" (5.098e-10, ...)
    // are CMMQ_NEW's slope times 1e-9 deg: differences across a 1e-9 deg interval around the
    // breakpoint (not the +/-1e-7 deg the table states for CFX), evaluated in double, so that at
    // 40 and 45 deg their 4th digit is the double rounding noise u * abs_sum (4e-11 and 4e-12 of
    // F2's and F3's cancelling terms). Checked: the measured jump is 0, the measured 1e-9 deg
    // difference is the value recorded here, and the table differs from it by at most that noise.
    struct Row {
        const char* breakpoint;
        double left, right, table_jump;  // the table's row
        double measured_difference;      // CMMQ_NEW(b + 5e-10) - CMMQ_NEW(b - 5e-10), long double
    };
    const std::vector<Row> rows = {
        {"10", -3.99623, -3.99623, 5.098e-10, 5.0983e-10},
        {"12", -5.95198, -5.95198, -1.591e-09, -1.5913e-09},
        {"40", -14.4518, -14.4518, 8.267e-10, 8.4096e-10},
        {"45", -9.36547, -9.36547, 1.042e-09, 1.0410e-09},
    };
    constexpr double kDoubleRoundoff = 0x1.0p-53;  // the table was evaluated in double
    const auto& cmmq = one_variable_families().at("CMMQ_NEW");
    for (const Row& row : rows) {
        const SideValues v = at_breakpoint(cmmq, row.breakpoint, Owner::right);  // pieces are [lo, hi)
        const double jump = static_cast<double>(v.right - v.left);
        const L a = std::strtold(row.breakpoint, nullptr);
        const double difference = static_cast<double>(cmmq(a + 5e-10L) - cmmq(a - 5e-10L));
        const f15::spec_eval::Real abs_sum =
            evaluator().family("CMMQ_NEW", std::vector<f15::spec_eval::Real>{f15::spec_eval::Real(row.breakpoint)}).abs_sum;
        const double noise = 2 * kDoubleRoundoff * abs_sum.convert_to<double>();  // two double evaluations
        INFO("CMMQ_NEW at " << row.breakpoint << " deg: jump at the breakpoint " << jump << ", 1e-9 deg difference "
                            << std::setprecision(6) << difference << " (table " << row.table_jump
                            << ", double noise " << noise << ")");
        CHECK(std::abs(jump) < kAbsoluteFloor);                       // the measured jump: 0
        CHECK(within(difference, row.measured_difference, kJumpRelative));
        CHECK(std::abs(row.table_jump - difference) <= noise + kJumpRelative * std::abs(row.table_jump));
        CHECK(within(static_cast<double>(v.left), row.left, kSideRelative));
        CHECK(within(static_cast<double>(v.right), row.right, kSideRelative));
    }
}

TEST_CASE("longitudinal coefficients at elevator 0 as in section 14(c)", "[crosscheck][spec]") {
    // MODEL-SPEC.md section 14(c), "Longitudinal coefficients at elevator 0": alpha deg, CFZ1,
    // CFX, CMM1, CMMQ_NEW, CMMQ_OLD, printed to 4 decimals (CMMQ to 3).
    struct Row {
        double alpha, cfz1, cfx, cmm1, cmmq_new, cmmq_old;
    };
    const std::vector<Row> table = {
        {-5, -0.3249, 0.0389, 0.0050, -1.874, -1.536},  {0, -0.0037, 0.0181, 0.0050, -4.335, -3.839},
        {5, 0.3283, 0.0341, -0.0100, -3.978, -5.448},   {10, 0.6524, 0.0974, -0.0396, -3.996, -3.999},
        {15, 0.9528, 0.2529, -0.0793, -9.314, -23.615}, {20, 1.2164, 0.5382, -0.1241, -6.625, -7.268},
        {25, 1.4326, 0.8385, -0.1700, -3.089, -6.186},  {30, 1.5938, 0.9312, -0.2155, -7.133, -6.470},
        {40, 1.7333, 1.2962, -0.3084, -14.452, -7.984}, {50, 1.6270, 1.5926, -0.4147, -5.066, -5.736},
        {60, 1.3102, 1.7949, -0.5329, -4.897, -3.843},  {70, 0.8618, 1.9077, -0.6309, -8.931, -14.469},
        {80, 0.4036, 1.9653, -0.6790, -3.954, -34.062}, {90, 0.1009, 2.0322, -0.7706, 1.921, 2.001},
    };
    const L degrad = ref::DEGRAD<L>();
    for (const Row& r : table) {
        const L ral = static_cast<L>(r.alpha) / degrad;
        INFO("alpha " << r.alpha << " deg");
        CHECK(std::abs(static_cast<double>(ref::CFZ1(ral, 0.0L)) - r.cfz1) <= kFourDecimals);
        CHECK(std::abs(static_cast<double>(reference_cfx(ral, 0.0L)) - r.cfx) <= kFourDecimals);
        CHECK(std::abs(static_cast<double>(ref::CMM1(ral, 0.0L)) - r.cmm1) <= kFourDecimals);
        CHECK(std::abs(static_cast<double>(ref::CMMQ_NEW(static_cast<L>(r.alpha))) - r.cmmq_new) <= kThreeDecimals);
        CHECK(std::abs(static_cast<double>(ref::CMMQ_OLD(ral)) - r.cmmq_old) <= kThreeDecimals);
    }
}

TEST_CASE("CYRB's step at its lower beta guard as in section 14(a)", "[crosscheck][spec]") {
    // Section 7 / 14(a): the shape's lower beta end -0.0872565 differs from the guard -0.0872665
    // so just inside the guard CYRB is not 0 but -4.85e-9 (at the alpha peak, where the
    // alpha shape is 1).
    const L astar = std::strtold("0.95993", nullptr);
    const L guard = std::strtold("-0.0872665", nullptr);
    const double inside = static_cast<double>(ref::CYRB(astar, guard));
    const double outside = static_cast<double>(ref::CYRB(astar, std::nextafter(guard, -INFINITY)));
    INFO("CYRB at RAL = 0.95993, RBETA = -0.0872665: " << inside);
    CHECK(within(inside, -4.85e-09, kThreeDigits));
    CHECK(outside == 0.0);
}
