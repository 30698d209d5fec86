#pragma once
// A third evaluation of the model, straight from model/spec/coefficients.json in 50-digit
// arithmetic: every monomial summed term by term from its printed text, no Horner, no generated
// code. It shares nothing with the two model forms but the data, so it catches slips in either.
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <map>
#include <string>
#include <vector>

namespace f15::spec_eval {

using Real = boost::multiprecision::cpp_bin_float_50;

// The value of a family and the condition number of that evaluation, sum |term| / |sum|
// (infinite where the value is 0 and some term is not).
struct FamilyValue {
    Real value;
    Real abs_sum;  // sum of |coefficient * monomial|
};

class SpecEvaluator {
public:
    SpecEvaluator();  // parses the embedded spec JSON

    // Names of the families evaluated generically (polynomial and piecewise polynomial families,
    // EPA02S, EPA02L) and each one's variable names, in the spec's order.
    const std::vector<std::string>& family_names() const { return names_; }
    const std::vector<std::string>& variables(const std::string& family) const;

    // Evaluates a family at the given variables (by name, in the units of the spec).
    FamilyValue family(const std::string& name, const std::map<std::string, Real>& vars) const;

    // Breakpoints of a piecewise family (the interval ends printed in the spec), as decimals.
    std::vector<std::string> breakpoints(const std::string& family) const;

private:
    struct Monomial {
        Real coefficient;
        std::map<std::string, int> powers;
    };
    struct Piece {
        std::string variable;
        bool has_lower = false, lower_closed = false, has_upper = false, upper_closed = false;
        Real lower, upper;
        std::string lower_text, upper_text;
        std::map<std::string, Real> shift;
        std::vector<Monomial> monomials;
    };
    struct Family {
        std::vector<std::string> variables;
        std::vector<Piece> pieces;
    };
    std::map<std::string, Family> families_;
    std::vector<std::string> names_;
};

}  // namespace f15::spec_eval
