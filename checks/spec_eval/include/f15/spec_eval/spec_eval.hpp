#pragma once
// A third evaluation of the model, straight from model/spec/coefficients.json in 50-digit
// arithmetic: every monomial summed term by term from its printed text, no Horner, no generated
// code. It shares nothing with the two model forms but the data, so it catches slips in either.
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace f15::spec_eval {

using Real = boost::multiprecision::cpp_bin_float_50;

// The value of a family and the condition number of that evaluation, sum |term| / |sum|
// (infinite where the value is 0 and some term is not).
//
// For the polynomial families abs_sum is exactly the sum of |coefficient * monomial| over the
// active piece. For the special constructs (CFX blend, CMMQ_NEW ramps, CYRB/CNRB bumps, CL) it is
// the same running magnitude carried through their formulas: |leaf| for every literal and input,
// a+b and a-b add magnitudes, a*b multiplies them, a/b gives m_a/|b| + |a| m_b/b^2, so that a
// floating-point evaluation of the formula as printed errs by at most about u * (operation count)
// * abs_sum.
struct FamilyValue {
    Real value;
    Real abs_sum;  // sum of |coefficient * monomial|
};

// One breakpoint of a family: where the piece (or guard) changes, as printed and as a 50-digit
// value (for CFX the printed text is the expression "20.0/DEGRAD").
struct Breakpoint {
    std::string variable;
    std::string text;
    Real value;
};

// Parses a number as printed: "0.52359998", ".9689713119", "-2.5E-4", "3.350088890D-04" (Fortran
// D exponent). Throws std::invalid_argument for anything else.
Real parse_decimal(std::string_view text);

// Evaluates a printed arithmetic expression ("37000/32.174", "90.0/DEGRAD", "(K2+K3)/(1-K3)",
// "BA*RAL^3 + BB*RAL^2"): + - * /, ^ or ** with a whole exponent, parentheses, decimal literals and
// names looked up in `names`. Throws std::invalid_argument on a syntax error or an unknown name.
Real evaluate_expression(std::string_view text, const std::map<std::string, Real>& names);
// The same, carrying the running magnitude (see FamilyValue) from the named values' own.
FamilyValue evaluate_expression_tracked(std::string_view text, const std::map<std::string, FamilyValue>& names);

class SpecEvaluator {
public:
    SpecEvaluator();  // parses the embedded spec JSON (f15::model::spec_json())

    // Names of the families evaluated generically (polynomial and piecewise polynomial families,
    // EPA02S, EPA02L) and each one's variable names, in the spec's order.
    const std::vector<std::string>& family_names() const { return names_; }
    // The special constructs, evaluated from their JSON descriptions: "CL" (variable CFZ1), "CFX"
    // (RAL, CFX1, CFX2: the blend of the two drag values), "CMMQ_NEW" (A, degrees), "CYRB" and
    // "CNRB" (RAL, RBETA).
    const std::vector<std::string>& special_names() const { return special_names_; }
    // Generic and special names together.
    std::vector<std::string> all_names() const;
    const std::vector<std::string>& variables(const std::string& family) const;

    // Evaluates a family (generic or special) at the given variables (by name, in the units of the
    // spec). Names not among the family's variables are ignored; a missing one throws.
    FamilyValue family(const std::string& name, const std::map<std::string, Real>& vars) const;
    // The same with the variables in the order of variables(name).
    FamilyValue family(const std::string& name, const std::vector<Real>& args) const;

    // Index of the piece of a generic family that holds at args (exact 50-digit interval tests).
    // Throws std::logic_error when no piece or more than one holds (the spec says they partition).
    std::size_t piece_index(const std::string& name, const std::vector<Real>& args) const;

    // d family / d args[index] of a generic family by a central difference of step h in 50 digits,
    // with abs_sum = sum over the monomials of |d term / d args[index]| plus that derivative's
    // sensitivity to each printed shift s, |d^2 term / (d x d s)| |s| (the scale of the
    // derivative's own evaluation: near x = s the derivative 2 c (x - s) is all rounding of s in
    // any binary format). nullopt when x - h, x or x + h lie in different pieces.
    std::optional<FamilyValue> partial(const std::string& name, const std::vector<Real>& args, std::size_t index,
                                       const Real& h) const;

    // Breakpoints of a piecewise family (the interval ends printed in the spec), as decimals; for
    // the special constructs the piece or guard boundaries (CFX: "20.0/DEGRAD", "30.0/DEGRAD").
    std::vector<std::string> breakpoints(const std::string& family) const;
    // The same with the variable and the 50-digit value, sorted by variable then value.
    std::vector<Breakpoint> breakpoint_list(const std::string& family) const;

    // The constants of the spec's "constants" table, each evaluated from its text in 50 digits
    // (RMASS = 37000/32.174, DY_ENGINE = 25.5/12.0, ...).
    const std::map<std::string, Real>& constants() const { return constants_; }

    struct Impl;  // the parsed spec (defined in spec_eval.cpp)

private:
    std::shared_ptr<const Impl> impl_;
    std::vector<std::string> names_;
    std::vector<std::string> special_names_;
    std::map<std::string, Real> constants_;
};

}  // namespace f15::spec_eval
