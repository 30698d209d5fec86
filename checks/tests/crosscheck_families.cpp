// Cross-check of every coefficient family: the reference form (long double) and the fast form
// (double results, Horner, some pieces in long double, with partials) against the 50-digit
// evaluation straight from the spec JSON. Points: every printed breakpoint with its 3 neighbouring
// doubles either side, plus 2000 deterministic pseudo-random points per family over the model's
// range (alpha -20..90 deg, beta -30..30 deg, elevator -30..15 deg, rudder and aileron +/-30 deg).
// The error bound of each point scales with that evaluation's own abs_sum (sum of |terms|), i.e.
// relative error times condition number. abs_sum does not count the rounding of a shift such as
// 0.52359903 (no binary format holds it), which is why CFYR and CFYP show the largest err/abs_sum.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <utility>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "alpha_polynomials.hpp"
#include "f15/model/fast_model.hpp"
#include "pitch_damping_new.hpp"
#include "f15/model/variant.hpp"
#include "f15/reference/model.hpp"
#include "f15/spec_eval/spec_eval.hpp"
#include "generated_families.hpp"

namespace {

namespace ref = f15::reference;
namespace gen = f15::model::generated;
using f15::spec_eval::Breakpoint;
using f15::spec_eval::FamilyValue;
using f15::spec_eval::Real;
using f15::spec_eval::SpecEvaluator;

// Long double u = 5.4e-20 times ~20 roundings of a degree-10 term sum is ~1.1e-18; 1e-15 leaves 1000x.
constexpr double kReferenceTolerance = 1e-15;
// Double u = 1.1e-16 times the same ~20 roundings of a degree-10 Horner is ~2.2e-15; 1e-12 leaves 450x.
constexpr double kFastTolerance = 1e-12;
// Partials: fast Horner derivative errs ~2e-15 x its abs_sum, the 50-digit difference ~1e-30; 1e-9 as briefed.
constexpr double kPartialTolerance = 1e-9;
// Central-difference step in 50 digits: truncation h^2 f'''/6 ~ 1e-40, cancellation 1e-50/h ~ 1e-30.
const Real kDifferenceStep("1e-20");

constexpr int kRandomPoints = 2000;          // per family, on top of the breakpoint points
constexpr int kUlpsAroundBreakpoint = 3;     // the breakpoint's double and 3 doubles either side
constexpr int kBasesPerBreakpointPoint = 5;  // other variables drawn this many times (2-D families)
constexpr std::uint64_t kSeed = 0x0F15B1990ULL;
constexpr double kDegrad = 57.29577951;      // the listing's DEGRAD: deg -> rad as the model does

using Args = std::vector<double>;
using ReferenceFn = std::function<long double(const Args&)>;
// The fast form's literal table, re-expanded about each piece's middle (the families read it;
// see model/src/generated_families.hpp).
struct Tables {
    const double* E;
    const f15::model::AlphaPolynomials* alpha;  // the batch that NAME_h and NAME_hd read
};
using FastFn = std::function<double(const Tables&, const Args&)>;
using FastPartialFn = std::function<double(const Tables&, const Args&, double*)>;
using Sampler = std::function<Args(std::mt19937_64&)>;

// Wrappers of the forms' functions by arity (reference: templates taking const T&).
using L = long double;
ReferenceFn reference(L (*f)(const L&)) { return [f](const Args& a) { return f(a[0]); }; }
ReferenceFn reference(L (*f)(const L&, const L&)) { return [f](const Args& a) { return f(a[0], a[1]); }; }
ReferenceFn reference(L (*f)(const L&, const L&, const L&)) {
    return [f](const Args& a) { return f(a[0], a[1], a[2]); };
}
ReferenceFn reference(L (*f)(const L&, const L&, const L&, const L&)) {
    return [f](const Args& a) { return f(a[0], a[1], a[2], a[3]); };
}

struct FastForm {
    FastFn value;
    FastPartialFn partial;
};
using D = const double*;
FastForm fast(double (*v)(D, double), double (*d)(D, double, double*)) {
    return {[v](const Tables& t, const Args& a) { return v(t.E, a[0]); },
            [d](const Tables& t, const Args& a, double* out) { return d(t.E, a[0], out); }};
}
FastForm fast(double (*v)(D, double, double), double (*d)(D, double, double, double*)) {
    return {[v](const Tables& t, const Args& a) { return v(t.E, a[0], a[1]); },
            [d](const Tables& t, const Args& a, double* out) { return d(t.E, a[0], a[1], out); }};
}
FastForm fast(double (*v)(D, double, double, double), double (*d)(D, double, double, double, double*)) {
    return {[v](const Tables& t, const Args& a) { return v(t.E, a[0], a[1], a[2]); },
            [d](const Tables& t, const Args& a, double* out) { return d(t.E, a[0], a[1], a[2], out); }};
}
FastForm fast(double (*v)(D, double, double, double, double),
              double (*d)(D, double, double, double, double, double*)) {
    return {[v](const Tables& t, const Args& a) { return v(t.E, a[0], a[1], a[2], a[3]); },
            [d](const Tables& t, const Args& a, double* out) { return d(t.E, a[0], a[1], a[2], a[3], out); }};
}

// The batched forms NAME_h and NAME_hd, their alpha polynomials (and slopes) evaluated by
// AlphaPolynomials at RAL = args[0], as FastModel does.
template <class F, std::size_t... I, class... Pre>
double call_with_args(F f, const Args& a, std::index_sequence<I...>, Pre... pre) {
    return f(pre..., a[I]...);
}
template <class F, std::size_t... I>
double call_with_args_out(F f, const Args& a, std::index_sequence<I...>, D E, D H, D DH, double* out) {
    return f(E, H, DH, a[I]..., out);
}
template <class... A>
constexpr std::size_t arity(double (*)(D, D, A...)) { return sizeof...(A); }
template <class Fh, class Fhd>
FastForm batched(Fh h, Fhd hd) {
    using Seq = std::make_index_sequence<arity(Fh{})>;
    using f15::model::AlphaPolynomials;
    return {[h](const Tables& t, const Args& a) {
                alignas(64) double H[AlphaPolynomials::kValues];
                t.alpha->evaluate(a[0], H);
                return call_with_args(h, a, Seq{}, t.E, static_cast<D>(H));
            },
            [hd](const Tables& t, const Args& a, double* out) {
                alignas(64) double H[AlphaPolynomials::kValues], DH[AlphaPolynomials::kValues];
                t.alpha->evaluate_with_slopes(a[0], H, DH);
                return call_with_args_out(hd, a, Seq{}, t.E, H, DH, out);
            }};
}

struct FamilyForms {
    ReferenceFn reference;
    FastForm fast;  // empty for the special constructs: the fast form keeps CFX, CMMQ_NEW, CYRB,
                    // CNRB and CL private to fast_model.cpp, so only the reference is reachable here
    FastForm batched = {};  // the families with polynomials in RAL: NAME_h, NAME_hd
};

#define F15_GENERIC(NAME) {#NAME, {reference(&ref::NAME<L>), fast(&gen::NAME, &gen::NAME##_d)}}
#define F15_BATCHED(NAME) \
    {#NAME, {reference(&ref::NAME<L>), fast(&gen::NAME, &gen::NAME##_d), batched(&gen::NAME##_h, &gen::NAME##_hd)}}
const std::map<std::string, FamilyForms>& forms() {
    static const std::map<std::string, FamilyForms> table = {
        F15_BATCHED(CFZ1),  F15_GENERIC(CFX1),     F15_BATCHED(CFX2),   F15_BATCHED(CFY1),  F15_BATCHED(CFYP),
        F15_BATCHED(CFYR),  F15_BATCHED(CYDAD),    F15_BATCHED(CYDRD),  F15_BATCHED(CYDTD), F15_BATCHED(CML1),
        F15_BATCHED(CMLP),  F15_BATCHED(CMLR),     F15_BATCHED(CLDAD),  F15_BATCHED(CLDRD), F15_BATCHED(CLDTD),
        F15_BATCHED(DCLB),  F15_BATCHED(CMM1),     F15_BATCHED(CMMQ_OLD), F15_BATCHED(CMN1), F15_BATCHED(CNDRD),
        F15_BATCHED(CNDAD), F15_BATCHED(CMNP),     F15_BATCHED(CMNR),   F15_BATCHED(CNDTD), F15_GENERIC(EPA02S),
        F15_GENERIC(EPA02L),
        {"CL", {reference(&ref::CL_ARTIFACT<L>), {}}},
        {"CFX", {reference(&ref::CFX<L>), {}}},
        {"CMMQ_NEW", {reference(&ref::CMMQ_NEW<L>), {}}},
        {"CYRB", {reference(&ref::CYRB<L>), {}}},
        {"CNRB", {reference(&ref::CNRB<L>), {}}},
    };
    return table;
}
#undef F15_GENERIC
#undef F15_BATCHED

const SpecEvaluator& spec() {
    static const SpecEvaluator evaluator;
    return evaluator;
}

const Tables& slots() {
    static const f15::model::FastModel model;
    static const f15::model::AlphaPolynomials alpha(model.expanded_literals().data());
    static const Tables tables{model.expanded_literals().data(), &alpha};
    return tables;
}

// ------------------------------------------------------------------------------------------------
// Sampling, in each variable's own units (spec section 2).
// ------------------------------------------------------------------------------------------------
struct Range {
    double lo, hi;
};

Range range_of(const std::string& var) {
    if (var == "RAL") return {-20.0 / kDegrad, 90.0 / kDegrad};       // alpha, rad (signed)
    if (var == "A") return {-20.0, 90.0};                             // alpha, deg (CMMQ_NEW)
    if (var == "RBETA") return {-30.0 / kDegrad, 30.0 / kDegrad};     // beta, rad (signed)
    if (var == "RABET") return {0.0, 30.0 / kDegrad};                 // |beta|, rad
    if (var == "BETA") return {-30.0, 30.0};                          // beta, deg (EPA02S/L)
    if (var == "DELESR") return {-30.0 / kDegrad, 15.0 / kDegrad};    // elevator, rad (signed)
    if (var == "RARUD") return {0.0, 30.0 / kDegrad};                 // |rudder|, rad
    if (var == "DAILA") return {0.0, 30.0};                           // |aileron|, deg
    if (var == "CL") return {-0.03, 0.04};                            // CFZ1/57.29578 over the range
    if (var == "CFZ1") return {-0.03 * 57.29578, 0.04 * 57.29578};    // argument of the CL artifact
    FAIL("no sampling range for variable " << var);
    return {0, 0};
}

// Drawn from the raw 64-bit stream (not std::*_distribution, whose algorithms differ between
// standard libraries), so the points are the same everywhere.
double uniform(std::mt19937_64& rng, double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}
bool coin(std::mt19937_64& rng) { return (rng() >> 63) != 0; }
std::size_t pick(std::mt19937_64& rng, std::size_t n) { return static_cast<std::size_t>(rng() % n); }

// FNV-1a of the family name: a per-family seed offset independent of the standard library.
std::uint64_t name_hash(const std::string& s) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
    return h;
}

// Breakpoints of one variable of a family, as doubles, inside that variable's range.
std::vector<double> breakpoints_in_range(const std::string& family, const std::string& var) {
    std::vector<double> out;
    const Range r = range_of(var);
    for (const Breakpoint& b : spec().breakpoint_list(family)) {
        const double x = b.value.convert_to<double>();
        if (b.variable == var && x > r.lo && x < r.hi) out.push_back(x);
    }
    return out;
}

// Half the points uniform over the range; half uniform within a randomly chosen segment between
// breakpoints, so that narrow pieces (CFYR over -4..0 deg, EPA02S over +/-1 deg) get their share.
Sampler default_sampler(const std::string& family) {
    const std::vector<std::string> vars = spec().variables(family);
    std::vector<std::vector<double>> edges;
    for (const std::string& v : vars) {
        std::vector<double> e = breakpoints_in_range(family, v);
        e.insert(e.begin(), range_of(v).lo);
        e.push_back(range_of(v).hi);
        edges.push_back(std::move(e));
    }
    return [vars, edges](std::mt19937_64& rng) {
        const bool stratified = coin(rng);
        Args a;
        for (std::size_t i = 0; i < vars.size(); ++i) {
            const auto& e = edges[i];
            if (stratified && e.size() > 2) {
                const std::size_t s = pick(rng, e.size() - 1);
                a.push_back(uniform(rng, e[s], e[s + 1]));
            } else {
                a.push_back(uniform(rng, e.front(), e.back()));
            }
        }
        return a;
    };
}

// CYRB, CNRB: half the points inside the guards (where the bump is not 0), half over the range.
Sampler bump_sampler(const std::string& family) {
    const std::vector<std::string> vars = spec().variables(family);
    std::vector<Range> inside;
    for (const std::string& v : vars) {
        const std::vector<double> g = breakpoints_in_range(family, v);
        Range r = range_of(v);
        if (g.size() == 1) r.lo = g[0];  // alpha: no upper guard
        if (g.size() == 2) r = {g[0], g[1]};
        inside.push_back(r);
    }
    return [vars, inside](std::mt19937_64& rng) {
        const bool in = coin(rng);
        Args a;
        for (std::size_t i = 0; i < vars.size(); ++i) {
            const Range r = in ? inside[i] : range_of(vars[i]);
            a.push_back(uniform(rng, r.lo, r.hi));
        }
        return a;
    };
}

// CFX: alpha concentrated around the 20-30 deg blend; the two drag values are the spec's own
// CFX1(CL(CFZ1)) and CFX2 at a random elevator, rounded to double (all forms get the same inputs).
Sampler cfx_sampler() {
    return [](std::mt19937_64& rng) {
        const double ral = coin(rng) ? uniform(rng, 18.0 / kDegrad, 32.0 / kDegrad)
                               : uniform(rng, range_of("RAL").lo, range_of("RAL").hi);
        const Range de = range_of("DELESR");
        const Real delesr = uniform(rng, de.lo, de.hi);
        const Real cfz1 = spec().family("CFZ1", std::vector<Real>{Real(ral), delesr}).value;
        const Real cl = spec().family("CL", std::vector<Real>{cfz1}).value;
        const double cfx1 = spec().family("CFX1", std::vector<Real>{cl}).value.convert_to<double>();
        const double cfx2 = spec().family("CFX2", std::vector<Real>{Real(ral), delesr}).value.convert_to<double>();
        return Args{ral, cfx1, cfx2};
    };
}

Sampler sampler_for(const std::string& family) {
    if (family == "CFX") return cfx_sampler();
    if (family == "CYRB" || family == "CNRB") return bump_sampler(family);
    return default_sampler(family);
}

// The double nearest a breakpoint: strtod of the printed decimal (correctly rounded), else the
// 50-digit value converted (the +/-3 ulp neighbours cover any conversion slack).
double breakpoint_double(const Breakpoint& b) {
    const bool decimal = b.text.find('/') == std::string::npos;
    return decimal ? std::strtod(b.text.c_str(), nullptr) : b.value.convert_to<double>();
}

double step_ulps(double x, int k) {
    const double dir = k < 0 ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    for (int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, dir);
    return x;
}

struct Point {
    Args args;
    FamilyValue exact;
    bool breakpoint;  // at a breakpoint or one of its neighbouring doubles
};

std::vector<Real> to_real(const Args& a) { return {a.begin(), a.end()}; }

// All points of a family with their 50-digit values, built once and shared by the test cases.
const std::vector<Point>& points(const std::string& family) {
    static std::map<std::string, std::vector<Point>> cache;
    auto it = cache.find(family);
    if (it != cache.end()) return it->second;
    std::vector<Point> pts;
    std::mt19937_64 rng(kSeed ^ name_hash(family));
    const Sampler draw = sampler_for(family);
    const std::vector<std::string>& vars = spec().variables(family);
    for (const Breakpoint& b : spec().breakpoint_list(family)) {
        const std::size_t index = std::find(vars.begin(), vars.end(), b.variable) - vars.begin();
        const double centre = breakpoint_double(b);
        for (int k = -kUlpsAroundBreakpoint; k <= kUlpsAroundBreakpoint; ++k) {
            const int bases = vars.size() == 1 ? 1 : kBasesPerBreakpointPoint;
            for (int n = 0; n < bases; ++n) {
                Args a = draw(rng);
                a[index] = step_ulps(centre, k);
                pts.push_back({a, {}, true});
            }
        }
    }
    for (int n = 0; n < kRandomPoints; ++n) pts.push_back({draw(rng), {}, false});
    for (Point& p : pts) p.exact = spec().family(family, to_real(p.args));
    return cache.emplace(family, std::move(pts)).first->second;
}

std::string describe(const std::string& family, const Args& a) {
    std::ostringstream s;
    s << family << "(";
    const auto& vars = spec().variables(family);
    for (std::size_t i = 0; i < a.size(); ++i) {
        s << (i ? ", " : "") << vars[i] << " = " << std::setprecision(17) << a[i];
    }
    s << ")";
    return s.str();
}

// ------------------------------------------------------------------------------------------------
// Error statistics of one form over one family.
// ------------------------------------------------------------------------------------------------
struct ErrorStats {
    int points = 0, failures = 0;
    double worst_relative = 0;  // |form - exact| / |exact| over points with exact != 0
    double worst_scaled = 0;    // |form - exact| / abs_sum
    double max_condition = 0;   // abs_sum / |exact|
    std::string first_failure;

    void add(const std::string& family, const Point& p, const Real& form, double tolerance,
             const std::string& what = "value") {
        ++points;
        const Real err = abs(form - p.exact.value);
        if (p.exact.value != 0) {
            worst_relative = std::max(worst_relative, (err / abs(p.exact.value)).convert_to<double>());
            max_condition = std::max(max_condition, (p.exact.abs_sum / abs(p.exact.value)).convert_to<double>());
        }
        if (p.exact.abs_sum > 0) worst_scaled = std::max(worst_scaled, (err / p.exact.abs_sum).convert_to<double>());
        if (err > tolerance * p.exact.abs_sum) {
            if (failures++ == 0) {
                std::ostringstream s;
                s << describe(family, p.args) << " " << what << ": form " << std::setprecision(20) << form.convert_to<long double>()
                  << ", spec " << p.exact.value.str(25) << ", |error| " << err.str(3) << " > " << tolerance
                  << " * abs_sum " << p.exact.abs_sum.str(6);
                first_failure = s.str();
            }
        }
    }
};

void print_table(const std::string& title, const std::vector<std::pair<std::string, ErrorStats>>& rows) {
    std::cout << "\n" << title << "\n"
              << std::left << std::setw(10) << "family" << std::right << std::setw(7) << "points" << std::setw(12)
              << "max cond" << std::setw(14) << "worst rel" << std::setw(16) << "worst err/abs" << "\n";
    for (const auto& [name, s] : rows) {
        std::cout << std::left << std::setw(10) << name << std::right << std::setw(7) << s.points << std::scientific
                  << std::setprecision(2) << std::setw(12) << s.max_condition << std::setw(14) << s.worst_relative
                  << std::setw(16) << s.worst_scaled << std::defaultfloat << "\n";
    }
    std::cout << std::flush;
}

enum class Which { breakpoints, random };

bool selected(const Point& p, Which which) { return p.breakpoint == (which == Which::breakpoints); }

void check_reference(Which which, const std::string& title) {
    std::vector<std::pair<std::string, ErrorStats>> rows;
    for (const std::string& family : spec().all_names()) {
        const FamilyForms& f = forms().at(family);
        ErrorStats stats;
        for (const Point& p : points(family)) {
            if (!selected(p, which)) continue;
            stats.add(family, p, Real(f.reference(p.args)), kReferenceTolerance);
        }
        INFO(stats.first_failure);
        CHECK(stats.failures == 0);
        if (which == Which::random) CHECK(stats.points >= kRandomPoints);
        rows.emplace_back(family, stats);
    }
    print_table(title, rows);
}

void check_fast(Which which, const std::string& title) {
    std::vector<std::pair<std::string, ErrorStats>> rows;
    for (const std::string& family : spec().family_names()) {
        const FamilyForms& f = forms().at(family);
        ErrorStats stats;
        for (const Point& p : points(family)) {
            if (!selected(p, which)) continue;
            stats.add(family, p, Real(f.fast.value(slots(), p.args)), kFastTolerance);
        }
        INFO(stats.first_failure);
        CHECK(stats.failures == 0);
        if (which == Which::random) CHECK(stats.points >= kRandomPoints);
        rows.emplace_back(family, stats);
    }
    print_table(title, rows);
}

}  // namespace

TEST_CASE("every family of the spec has a 50-digit evaluation and a reference form", "[crosscheck][families]") {
    // The spec's polynomial and piecewise families, EPA02S/L and the special constructs.
    std::vector<std::string> expected = spec().all_names();
    std::vector<std::string> tested;
    for (const auto& [name, f] : forms()) tested.push_back(name);
    std::sort(expected.begin(), expected.end());
    CHECK(tested == expected);
    CHECK(spec().family_names().size() == 26);  // 24 polynomial families + EPA02S + EPA02L
    CHECK(spec().special_names().size() == 5);  // CL, CFX, CMMQ_NEW, CYRB, CNRB
    for (const std::string& name : spec().family_names()) {
        INFO(name);
        CHECK(static_cast<bool>(forms().at(name).fast.value));  // every generic family has a fast form
    }
}

TEST_CASE("the spec's intervals partition each variable exactly at every printed breakpoint",
          "[crosscheck][families]") {
    // At the exact 50-digit breakpoint exactly one piece must hold (the evaluator throws on a gap
    // or an overlap); the random and neighbouring points only ever test doubles.
    for (const std::string& family : spec().all_names()) {
        const auto& vars = spec().variables(family);
        for (const Breakpoint& b : spec().breakpoint_list(family)) {
            INFO(family << " at " << b.variable << " = " << b.text);
            std::vector<Real> args(vars.size(), Real(0));
            args[std::find(vars.begin(), vars.end(), b.variable) - vars.begin()] = b.value;
            CHECK_NOTHROW(spec().family(family, args));
        }
    }
}

TEST_CASE("reference form (long double) matches the 50-digit spec at every breakpoint and its neighbouring doubles",
          "[crosscheck][families][reference]") {
    check_reference(Which::breakpoints,
                    "[crosscheck] reference form (long double) vs 50-digit spec: breakpoints +/- 3 ulps");
}

TEST_CASE("reference form (long double) matches the 50-digit spec at 2000 random points per family",
          "[crosscheck][families][reference]") {
    check_reference(Which::random, "[crosscheck] reference form (long double) vs 50-digit spec: random points");
}

TEST_CASE("fast form (double) matches the 50-digit spec at every breakpoint and its neighbouring doubles",
          "[crosscheck][families][fast]") {
    check_fast(Which::breakpoints, "[crosscheck] fast form (double) vs 50-digit spec: breakpoints +/- 3 ulps");
}

TEST_CASE("fast form (double) matches the 50-digit spec at 2000 random points per family",
          "[crosscheck][families][fast]") {
    check_fast(Which::random, "[crosscheck] fast form (double) vs 50-digit spec: random points");
}

TEST_CASE("fast form partials match 50-digit central differences away from breakpoints",
          "[crosscheck][families][fast][partials]") {
    std::vector<std::pair<std::string, ErrorStats>> rows;
    for (const std::string& family : spec().family_names()) {
        const FamilyForms& f = forms().at(family);
        const std::size_t n = spec().variables(family).size();
        ErrorStats stats;
        int skipped = 0;
        for (const Point& p : points(family)) {
            std::vector<double> d(n, std::numeric_limits<double>::quiet_NaN());
            const double value = f.fast.partial(slots(), p.args, d.data());
            // The value returned beside the partials is the fast value itself.
            CHECK(value == f.fast.value(slots(), p.args));
            for (std::size_t j = 0; j < n; ++j) {
                const auto exact = spec().partial(family, to_real(p.args), j, kDifferenceStep);
                if (!exact) {  // the difference stencil straddles a breakpoint
                    ++skipped;
                    continue;
                }
                const Point dp{p.args, *exact, p.breakpoint};
                stats.add(family, dp, Real(d[j]), kPartialTolerance, "d/d" + spec().variables(family)[j]);
            }
        }
        INFO(stats.first_failure);
        CHECK(stats.failures == 0);
        CHECK(stats.points >= kRandomPoints);
        rows.emplace_back(family + (skipped ? "*" : ""), stats);
    }
    print_table("[crosscheck] fast form partials vs 50-digit central differences (* = points at a breakpoint "
                "skipped); columns refer to the derivative",
                rows);
}

TEST_CASE("the batched families (alpha polynomials evaluated together) equal the families bit for bit",
          "[crosscheck][families][fast][batch]") {
    // AlphaPolynomials runs the families' own Horner steps eight lanes at a time; NAME_h and
    // NAME_hd read them. Equality is exact: the same IEEE operations on the same doubles.
    int families = 0, compared = 0;
    for (const std::string& family : spec().family_names()) {
        const FamilyForms& f = forms().at(family);
        if (!f.batched.value) continue;
        ++families;
        const std::size_t n = spec().variables(family).size();
        for (const Point& p : points(family)) {
            INFO(describe(family, p.args));
            const double v = f.fast.value(slots(), p.args), vb = f.batched.value(slots(), p.args);
            std::vector<double> d(n), db(n);
            const double vd = f.fast.partial(slots(), p.args, d.data());
            const double vdb = f.batched.partial(slots(), p.args, db.data());
            CHECK(std::memcmp(&v, &vb, sizeof v) == 0);
            CHECK(std::memcmp(&vd, &vdb, sizeof vd) == 0);
            CHECK(std::memcmp(d.data(), db.data(), n * sizeof(double)) == 0);
            ++compared;
        }
    }
    CHECK(families == 23);  // every family with a polynomial in RAL (all but CFX1, EPA02S, EPA02L)
    std::cout << "\n[crosscheck] batched families: " << families << " families, " << compared
              << " points (breakpoints +/- 3 ulps and random), values and partials bit-identical\n";
}

TEST_CASE("one alpha interval search selects every piecewise family's piece as its own tests do",
          "[crosscheck][families][fast][batch]") {
    // The nine families piecewise in RAL alone read the lane of RAL's interval (kAlphaPieceLanes)
    // instead of testing their own pieces' bounds. Here every family at every interval start (the
    // other families' breakpoints too) and its 3 neighbouring doubles either side, at +-0 and
    // NaN: NAME_h and NAME_hd give NAME's and NAME_d's bits (NaN where they give NaN). Not at
    // +-inf, as for every lane of the batch: a piece of lower degree than its set of lanes starts
    // with zeros, and 0 * inf is NaN.
    std::vector<double> rals = {0.0, -0.0, std::numeric_limits<double>::quiet_NaN()};
    for (const double start : gen::kAlphaIntervalStarts)
        if (std::isfinite(start))
            for (int k = -kUlpsAroundBreakpoint; k <= kUlpsAroundBreakpoint; ++k) rals.push_back(step_ulps(start, k));
    auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; };
    int compared = 0;
    for (const char* family : gen::kAlphaIntervalFamilies) {
        const FamilyForms& f = forms().at(family);
        for (const double ral : rals) {
            INFO(family << " at RAL = " << std::setprecision(17) << ral);
            double d = 0, db = 0;
            CHECK(same(f.fast.value(slots(), {ral}), f.batched.value(slots(), {ral})));
            CHECK(same(f.fast.partial(slots(), {ral}, &d), f.batched.partial(slots(), {ral}, &db)));
            CHECK(same(d, db));
            ++compared;
        }
    }
    CHECK(compared == 9 * int(rals.size()));
    std::cout << "\n[crosscheck] alpha interval search: " << compared << " family points ("
              << gen::kAlphaIntervalFamilies.size() << " families, every interval start +/- 3 ulps, +-0, NaN), "
              << "values and partials bit-identical\n";
}

TEST_CASE("the alpha polynomial batch gives the same bits in every instruction set the CPU has",
          "[crosscheck][families][fast][batch]") {
    // FastModel uses the widest (AVX-512, else AVX, else SSE2): the test above holds that one to
    // the families; this one holds the narrower ones to it, so that a machine of another kind
    // computes the same model. At every RAL the families' points visit.
    using f15::model::AlphaPolynomials;
    using Isa = AlphaPolynomials::InstructionSet;
    const AlphaPolynomials& alpha = *slots().alpha;
    std::vector<double> rals;
    for (const std::string& family : spec().family_names()) {
        if (!forms().at(family).batched.value) continue;
        for (const Point& p : points(family)) rals.push_back(p.args[0]);
    }
    int sets = 0;
    for (const Isa isa : {Isa::sse2, Isa::avx, Isa::avx512}) {
        if (!AlphaPolynomials::cpu_supports(isa)) {
            CHECK_THROWS_AS(alpha.evaluate(0.1, std::vector<double>(AlphaPolynomials::kValues).data(), isa),
                            std::invalid_argument);
            continue;
        }
        ++sets;
        long mismatches = 0;
        for (const double ral : rals) {
            alignas(64) double H[AlphaPolynomials::kValues], DH[AlphaPolynomials::kValues];
            alignas(64) double Hi[AlphaPolynomials::kValues], Hs[AlphaPolynomials::kValues], DHs[AlphaPolynomials::kValues];
            alpha.evaluate_with_slopes(ral, H, DH);
            alpha.evaluate(ral, Hi, isa);
            alpha.evaluate_with_slopes(ral, Hs, DHs, isa);
            // The lanes, and the pieces that RAL's interval selects.
            for (const auto& [first, count] : {std::pair{std::size_t{0}, gen::kAlphaLaneCount},
                                              std::pair{gen::kAlphaPieceValues, gen::kAlphaIntervalFamilyCount}}) {
                const std::size_t bytes = count * sizeof(double);
                mismatches += std::memcmp(H + first, Hi + first, bytes) != 0;
                mismatches += std::memcmp(H + first, Hs + first, bytes) != 0;
                mismatches += std::memcmp(DH + first, DHs + first, bytes) != 0;
            }
        }
        INFO("instruction set " << static_cast<int>(isa));
        CHECK(mismatches == 0);
    }
    CHECK(sets >= 1);  // SSE2 is x86-64's baseline
    std::cout << "\n[crosscheck] alpha polynomial batch: " << sets << " instruction sets, " << rals.size()
              << " values of RAL, values and slopes bit-identical\n";
}

TEST_CASE("the fast CMMQ_NEW (re-expanded, double) matches the 50-digit spec", "[crosscheck][families][fast]") {
    // Re-expanded about the middle of each fit's range, double Horner errs by about 1e-16 times
    // the sum of |terms| about that middle (at most 2.4e3, F1 at -20 deg): 1e-12 absolute leaves
    // a factor of about 4 on that bound. The printed form's sum of |terms| reaches 5e5 (F2 at
    // 45 deg), so the family tolerance (1e-12 x abs_sum) would be far looser than this.
    ErrorStats stats;
    double worst_abs = 0, worst_at = 0, worst_slope = 0;
    for (const Point& p : points("CMMQ_NEW")) {
        const double A = p.args[0];
        double slope = 0;
        const double v = f15::model::pitch_damping_new::value(A);
        CHECK(f15::model::pitch_damping_new::value_and_slope(A, slope) == v);
        const double err = abs(Real(v) - p.exact.value).convert_to<double>();
        if (err > worst_abs) worst_abs = err, worst_at = A;
        stats.add("CMMQ_NEW", p, Real(v), kFastTolerance);
        CHECK(err <= 1e-12);
        // The slope against a central difference in 50 digits, away from the blend ends.
        if (!p.breakpoint) {
            const Real a(A);
            const Real up = spec().family("CMMQ_NEW", std::vector<Real>{a + kDifferenceStep}).value;
            const Real down = spec().family("CMMQ_NEW", std::vector<Real>{a - kDifferenceStep}).value;
            const Real exact_slope = (up - down) / (2 * kDifferenceStep);
            const double e = abs(Real(slope) - exact_slope).convert_to<double>() / (1.0 + std::abs(slope));
            worst_slope = std::max(worst_slope, e);
            CHECK(e <= kPartialTolerance);
        }
    }
    CHECK(stats.failures == 0);
    CHECK(stats.points >= kRandomPoints);
    std::cout << "\n[crosscheck] fast CMMQ_NEW vs 50-digit spec: " << stats.points << " points, worst |error| "
              << worst_abs << " at A = " << worst_at << " deg, worst relative slope error " << worst_slope << "\n";
}
