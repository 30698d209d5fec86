// The 50-digit spec evaluator. Everything it knows comes from the embedded coefficients.json:
// coefficients from their printed "text", breakpoints and shifts from the JSON number text exactly
// as written in the file (captured with a SAX pass, so no double rounding sits between the print
// and the 50-digit value), the special constructs from their JSON formulas.
#include "f15/spec_eval/spec_eval.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <nlohmann/json.hpp>
#include <regex>
#include <stdexcept>
#include <utility>

#include "f15/model/spec_json.hpp"

namespace f15::spec_eval {
namespace {

using Json = nlohmann::ordered_json;  // keeps the spec's order (families in listing order)
using boost::multiprecision::abs;

// ------------------------------------------------------------------------------------------------
// Running-magnitude arithmetic (see FamilyValue): value and magnitude travel together.
// ------------------------------------------------------------------------------------------------
FamilyValue leaf(const Real& x) { return {x, abs(x)}; }
FamilyValue operator+(const FamilyValue& a, const FamilyValue& b) { return {a.value + b.value, a.abs_sum + b.abs_sum}; }
FamilyValue operator-(const FamilyValue& a, const FamilyValue& b) { return {a.value - b.value, a.abs_sum + b.abs_sum}; }
FamilyValue operator-(const FamilyValue& a) { return {-a.value, a.abs_sum}; }
FamilyValue operator*(const FamilyValue& a, const FamilyValue& b) { return {a.value * b.value, a.abs_sum * b.abs_sum}; }
FamilyValue operator/(const FamilyValue& a, const FamilyValue& b) {
    // First-order relative errors add: |a/b| (m_a/|a| + m_b/|b|), written without dividing by a.
    return {a.value / b.value, a.abs_sum / abs(b.value) + abs(a.value) * b.abs_sum / (b.value * b.value)};
}
FamilyValue power(const FamilyValue& a, unsigned n) {
    FamilyValue r{Real(1), Real(1)};
    for (unsigned i = 0; i < n; ++i) r = r * a;
    return r;
}

// ------------------------------------------------------------------------------------------------
// Printed numbers and expressions.
// ------------------------------------------------------------------------------------------------
const std::regex kDecimal(R"(^[-+]?(\d+\.?\d*|\.\d+)([eEdD][-+]?\d+)?$)");

bool is_decimal(std::string_view text) { return std::regex_match(text.begin(), text.end(), kDecimal); }

using Env = std::map<std::string, FamilyValue, std::less<>>;

// A parsed expression tree; parsed once, evaluated many times.
class Expression {
public:
    Expression() = default;
    static Expression parse(std::string_view text) {
        Parser p{text, 0};
        Expression e;
        e.text_ = std::string(text);
        e.root_ = p.expr();
        p.skip();
        if (p.pos != text.size()) p.fail("unexpected character");
        return e;
    }
    FamilyValue eval(const Env& env) const { return eval(*root_, env); }
    const std::string& text() const { return text_; }
    // Names in order of first appearance.
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        collect(*root_, out);
        return out;
    }

private:
    struct Node {
        char op = 0;  // 'n' number, 'v' name, '~' negation, '+', '-', '*', '/', '^'
        Real number;
        std::string name;
        unsigned exponent = 0;
        std::shared_ptr<const Node> a, b;
    };
    using NodeP = std::shared_ptr<const Node>;

    struct Parser {
        std::string_view s;
        std::size_t pos;
        [[noreturn]] void fail(const char* what) const {
            throw std::invalid_argument("expression '" + std::string(s) + "': " + what + " at " + std::to_string(pos));
        }
        void skip() {
            while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
        }
        bool eat(std::string_view tok) {
            skip();
            if (s.substr(pos, tok.size()) == tok) {
                pos += tok.size();
                return true;
            }
            return false;
        }
        static NodeP binary(char op, NodeP a, NodeP b) {
            auto n = std::make_shared<Node>();
            n->op = op;
            n->a = std::move(a);
            n->b = std::move(b);
            return n;
        }
        NodeP expr() {
            NodeP left = term();
            for (;;) {
                if (eat("+")) left = binary('+', left, term());
                else if (eat("-")) left = binary('-', left, term());
                else return left;
            }
        }
        NodeP term() {
            NodeP left = unary();
            for (;;) {
                skip();
                if (s.substr(pos, 2) == "**") return left;  // handled in power()
                if (eat("*")) left = binary('*', left, unary());
                else if (eat("/")) left = binary('/', left, unary());
                else return left;
            }
        }
        NodeP unary() {
            if (eat("-")) {
                auto n = std::make_shared<Node>();
                n->op = '~';
                n->a = unary();
                return n;
            }
            if (eat("+")) return unary();
            return powered();
        }
        NodeP powered() {
            NodeP base = primary();
            if (eat("^") || eat("**")) {
                skip();
                const std::size_t start = pos;
                while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) ++pos;
                if (pos == start) fail("expected a whole exponent");
                auto n = std::make_shared<Node>();
                n->op = '^';
                n->exponent = static_cast<unsigned>(std::stoul(std::string(s.substr(start, pos - start))));
                n->a = std::move(base);
                return n;
            }
            return base;
        }
        NodeP primary() {
            skip();
            if (pos >= s.size()) fail("unexpected end");
            if (eat("(")) {
                NodeP inner = expr();
                if (!eat(")")) fail("expected ')'");
                return inner;
            }
            const unsigned char c = static_cast<unsigned char>(s[pos]);
            auto n = std::make_shared<Node>();
            if (std::isdigit(c) || c == '.') {
                const std::size_t start = pos;
                while (pos < s.size() && (std::isdigit(static_cast<unsigned char>(s[pos])) || s[pos] == '.')) ++pos;
                if (pos < s.size() && std::strchr("eEdD", s[pos]) != nullptr) {
                    std::size_t p = pos + 1;
                    if (p < s.size() && (s[p] == '+' || s[p] == '-')) ++p;
                    if (p < s.size() && std::isdigit(static_cast<unsigned char>(s[p]))) {
                        pos = p;
                        while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) ++pos;
                    }
                }
                n->op = 'n';
                n->number = parse_decimal(s.substr(start, pos - start));
                return n;
            }
            if (std::isalpha(c) || c == '_') {
                const std::size_t start = pos;
                while (pos < s.size() && (std::isalnum(static_cast<unsigned char>(s[pos])) || s[pos] == '_')) ++pos;
                n->op = 'v';
                n->name = std::string(s.substr(start, pos - start));
                return n;
            }
            fail("unexpected character");
        }
    };

    static FamilyValue eval(const Node& n, const Env& env) {
        switch (n.op) {
            case 'n': return leaf(n.number);
            case 'v': {
                const auto it = env.find(n.name);
                if (it == env.end()) throw std::invalid_argument("expression: unknown name '" + n.name + "'");
                return it->second;
            }
            case '~': return -eval(*n.a, env);
            case '+': return eval(*n.a, env) + eval(*n.b, env);
            case '-': return eval(*n.a, env) - eval(*n.b, env);
            case '*': return eval(*n.a, env) * eval(*n.b, env);
            case '/': return eval(*n.a, env) / eval(*n.b, env);
            case '^': return power(eval(*n.a, env), n.exponent);
        }
        throw std::logic_error("expression: bad node");
    }
    static void collect(const Node& n, std::vector<std::string>& out) {
        if (n.op == 'v' && std::find(out.begin(), out.end(), n.name) == out.end()) out.push_back(n.name);
        if (n.a) collect(*n.a, out);
        if (n.b) collect(*n.b, out);
    }

    std::shared_ptr<const Node> root_;
    std::string text_;
};

// ------------------------------------------------------------------------------------------------
// The JSON number texts as written in the file, by JSON pointer (nlohmann's DOM keeps only the
// double; its SAX interface hands over the raw token).
// ------------------------------------------------------------------------------------------------
std::string pointer_token(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}
std::string child(const std::string& path, const std::string& key) { return path + "/" + pointer_token(key); }
std::string child(const std::string& path, std::size_t index) { return path + "/" + std::to_string(index); }

class RawNumberTexts final : public nlohmann::json_sax<Json> {
public:
    std::map<std::string, std::string> texts;

    bool null() override { return value_done(); }
    bool boolean(bool) override { return value_done(); }
    bool number_integer(number_integer_t v) override { return record(std::to_string(v)); }
    bool number_unsigned(number_unsigned_t v) override { return record(std::to_string(v)); }
    bool number_float(number_float_t, const string_t& raw) override { return record(raw); }
    bool string(string_t&) override { return value_done(); }
    bool binary(binary_t&) override { return value_done(); }
    bool start_object(std::size_t) override { return open(false); }
    bool key(string_t& k) override {
        frames_.back().key = k;
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(true); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& ex) override {
        throw std::runtime_error(std::string("spec JSON: ") + ex.what());
    }

private:
    struct Frame {
        bool array;
        std::size_t index;
        std::string key, path;
    };
    std::vector<Frame> frames_;

    std::string here() const {
        if (frames_.empty()) return "";
        const Frame& f = frames_.back();
        return f.array ? child(f.path, f.index) : child(f.path, f.key);
    }
    bool value_done() {
        if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
        return true;
    }
    bool record(const std::string& raw) {
        texts[here()] = raw;
        return value_done();
    }
    bool open(bool array) {
        frames_.push_back({array, 0, "", here()});
        return true;
    }
    bool close() {
        frames_.pop_back();
        return value_done();
    }
};

// ------------------------------------------------------------------------------------------------
// Pieces and polynomials.
// ------------------------------------------------------------------------------------------------
struct Bound {
    bool present = false, closed = false;
    Real value;
    std::string text;
};

struct Interval {
    int variable = 0;  // index into the family's variables
    Bound lower, upper;
    bool contains(const Real& x) const {
        if (lower.present && !(lower.closed ? x >= lower.value : x > lower.value)) return false;
        if (upper.present && !(upper.closed ? x <= upper.value : x < upper.value)) return false;
        return true;
    }
};

struct Term {
    Real coefficient;
    std::vector<std::pair<int, int>> powers;  // (variable index, exponent > 0)
};

// sum of coefficient * prod (x_v - shift_v)^p, term by term.
struct Polynomial {
    std::vector<Real> shift;    // per variable, 0 when unshifted
    std::vector<int> max_power; // per variable
    std::vector<Term> terms;

    std::vector<std::vector<Real>> power_table(const std::vector<Real>& x) const {
        std::vector<std::vector<Real>> pw(x.size());
        for (std::size_t v = 0; v < x.size(); ++v) {
            pw[v].resize(static_cast<std::size_t>(max_power[v]) + 1);
            pw[v][0] = 1;
            const Real base = x[v] - shift[v];
            for (int k = 1; k <= max_power[v]; ++k) pw[v][k] = pw[v][k - 1] * base;
        }
        return pw;
    }
    FamilyValue eval(const std::vector<Real>& x) const {
        const auto pw = power_table(x);
        FamilyValue r{Real(0), Real(0)};
        for (const Term& t : terms) {
            Real term = t.coefficient;
            for (const auto& [v, p] : t.powers) term *= pw[v][p];
            r.value += term;
            r.abs_sum += abs(term);
        }
        return r;
    }
    // sum |d term / d x_j|, plus |d^2 term / (d x_j d s_k)| |s_k| for every shifted variable k:
    // the derivative's sensitivity to the printed shifts, which no binary format holds exactly
    // (near x = s the derivative 2 c2 (x - s) is all rounding of s in any floating evaluation).
    Real partial_abs_sum(const std::vector<Real>& x, int j) const {
        const auto pw = power_table(x);
        // |d/d base_a (d/d base_b)| of the term's product of |base|^p (b < 0: no second factor).
        auto magnitude = [&](const Term& t, int a, int b) {
            Real m = abs(t.coefficient);
            for (const auto& [v, p] : t.powers) {
                int e = p;
                Real f = 1;
                for (int w : {a, b}) {
                    if (w == v) {
                        f *= e;
                        --e;
                    }
                }
                if (e < 0) return Real(0);
                m *= f * abs(pw[v][e]);
            }
            return m;
        };
        Real s = 0;
        for (const Term& t : terms) {
            const bool has_j = std::any_of(t.powers.begin(), t.powers.end(), [j](const auto& vp) { return vp.first == j; });
            if (!has_j) continue;
            s += magnitude(t, j, -1);
            for (const auto& [k, p] : t.powers) {
                if (shift[k] != 0) s += magnitude(t, j, k) * abs(shift[k]);
            }
        }
        return s;
    }
};

struct GenericFamily {
    std::vector<std::string> variables;
    std::vector<Interval> intervals;
    std::vector<Polynomial> pieces;

    std::size_t select(const std::string& name, const std::vector<Real>& x) const {
        std::size_t found = pieces.size(), count = 0;
        for (std::size_t i = 0; i < intervals.size(); ++i) {
            if (intervals[i].contains(x[intervals[i].variable])) {
                found = i;
                ++count;
            }
        }
        if (count != 1) {
            throw std::logic_error(name + ": " + std::to_string(count) + " pieces hold at " +
                                   variables[intervals.front().variable] + " = " +
                                   x[intervals.front().variable].str(25));
        }
        return found;
    }
};

// A piece of a special construct whose value is an expression of named parts.
struct ExpressionPiece {
    Interval interval;
    Expression value;
};

struct CfxSpec {
    std::vector<std::string> variables;  // RAL, then the operands of the blend (CFX1, CFX2)
    Env parameters;                      // A1, A2, A12, BA, BB, BC, BD (running magnitudes)
    std::vector<std::pair<std::string, Expression>> weights;  // F1, F2 in RAL
    std::vector<ExpressionPiece> pieces;
    std::vector<Breakpoint> breakpoints;
};

struct CmmqSpec {
    std::vector<std::string> variables;  // A
    std::vector<std::pair<std::string, Polynomial>> polynomials;  // F1, F2, F3, R1, R3
    std::vector<std::pair<std::string, Expression>> derived;      // R2 = 1 - R1, R4 = 1 - R3
    std::vector<ExpressionPiece> pieces;
};

struct Guard {
    int variable;
    std::string op;  // LT, LE, GT, GE
    Real value;
    std::string text;
    bool holds(const Real& x) const {
        if (op == "LT") return x < value;
        if (op == "LE") return x <= value;
        if (op == "GT") return x > value;
        return x >= value;
    }
};

struct Shape {
    int variable;
    FamilyValue v1, v2, vs;
};

struct BumpSpec {
    std::vector<std::string> variables;
    FamilyValue amplitude;
    std::vector<Shape> shapes;
    std::vector<Guard> guards;  // the value is 0 when any holds
};

// S(v; v1, v2, vs) = (5 z^2 - 4 z x - 1)(x^2 - 1)^2/(z^2 - 1)^3 (the spec's shape_function).
FamilyValue bump_shape(const FamilyValue& v, const Shape& s) {
    const FamilyValue one = leaf(1), two = leaf(2), four = leaf(4), five = leaf(5);
    const FamilyValue x = (two * v - (s.v1 + s.v2)) / (s.v2 - s.v1);
    const FamilyValue z = (two * s.vs - (s.v1 + s.v2)) / (s.v2 - s.v1);
    return (five * z * z - four * z * x - one) * power(x * x - one, 2) / power(z * z - one, 3);
}

const char* const kShapeDefinition =
    "S(v; v1, v2, vs) = (5*z^2 - 4*z*x - 1) * (x^2 - 1)^2 / (z^2 - 1)^3, x = (2*v - (v1 + v2))/(v2 - v1), "
    "z = (2*vs - (v1 + v2))/(v2 - v1)";

}  // namespace

// ------------------------------------------------------------------------------------------------
// Free functions.
// ------------------------------------------------------------------------------------------------
Real parse_decimal(std::string_view text) {
    if (!is_decimal(text)) throw std::invalid_argument("not a printed decimal: '" + std::string(text) + "'");
    std::string t(text);
    std::replace(t.begin(), t.end(), 'D', 'e');  // Fortran double-precision exponent
    std::replace(t.begin(), t.end(), 'd', 'e');
    const std::size_t digits = (t[0] == '-' || t[0] == '+') ? 1 : 0;
    if (t[digits] == '.') t.insert(digits, "0");  // ".9689713119"
    return Real(t);
}

Real evaluate_expression(std::string_view text, const std::map<std::string, Real>& names) {
    Env env;
    for (const auto& [k, v] : names) env[k] = leaf(v);
    return Expression::parse(text).eval(env).value;
}

FamilyValue evaluate_expression_tracked(std::string_view text, const std::map<std::string, FamilyValue>& names) {
    Env env(names.begin(), names.end());
    return Expression::parse(text).eval(env);
}

// ------------------------------------------------------------------------------------------------
// The parsed spec.
// ------------------------------------------------------------------------------------------------
struct SpecEvaluator::Impl {
    std::map<std::string, GenericFamily> generic;
    Expression cl;  // special.CL: CFZ1 / 57.29578
    CfxSpec cfx;
    CmmqSpec cmmq;
    std::map<std::string, BumpSpec> bumps;
    std::map<std::string, std::vector<std::string>> variables;  // every family's variables

    Json spec;
    std::map<std::string, std::string> raw;  // JSON pointer -> number text as printed
    std::map<std::string, Real> constants;

    // The number at `path` as printed in the file.
    std::string number_text(const std::string& path) const {
        const auto it = raw.find(path);
        if (it == raw.end()) throw std::logic_error("spec JSON: no number at " + path);
        return it->second;
    }
    // A coefficient from its printed text: a decimal, or an expression of decimals and constants
    // ("-7.5/62.5", "90.0/DEGRAD").
    Real from_text(const std::string& text) const {
        return is_decimal(text) ? parse_decimal(text) : evaluate_expression(text, constants);
    }
    static int index_of(const std::vector<std::string>& vars, const std::string& name, const std::string& where) {
        const auto it = std::find(vars.begin(), vars.end(), name);
        if (it == vars.end()) throw std::logic_error(where + ": '" + name + "' is not a variable");
        return static_cast<int>(it - vars.begin());
    }

    Bound bound(const Json& iv, const std::string& path, const char* which) const {
        Bound b;
        if (iv.at(which).is_null()) return b;
        b.present = true;
        b.closed = iv.at(std::string(which) + "_closed").get<bool>();
        b.text = number_text(child(path, which));
        b.value = parse_decimal(b.text);
        return b;
    }
    Interval interval(const Json& iv, const std::string& path, const std::vector<std::string>& vars) const {
        Interval out;
        out.lower = bound(iv, path, "lower");
        out.upper = bound(iv, path, "upper");
        // An unbounded interval tests nothing; its variable may even be foreign to the family
        // (CFX1's single piece names RAL, though CFX1 is a polynomial in CL).
        out.variable = out.lower.present || out.upper.present
                           ? index_of(vars, iv.at("variable").get<std::string>(), path)
                           : 0;
        return out;
    }

    // Monomials (and the shift map) of a piece or polynomial at `path`.
    Polynomial polynomial(const Json& node, const std::string& path, const std::vector<std::string>& vars) const {
        Polynomial poly;
        poly.shift.assign(vars.size(), Real(0));
        poly.max_power.assign(vars.size(), 0);
        std::vector<std::string> shift_text(vars.size());
        if (node.contains("shift")) {
            for (const auto& [var, value] : node.at("shift").items()) {
                const int v = index_of(vars, var, path);
                shift_text[v] = number_text(child(child(path, "shift"), var));
                poly.shift[v] = parse_decimal(shift_text[v]);
            }
        }
        const std::string mpath = child(path, "monomials");
        std::size_t k = 0;
        for (const Json& m : node.at("monomials")) {
            const std::string here = child(mpath, k++);
            Term t;
            const std::string text = m.at("text").get<std::string>();
            t.coefficient = from_text(text);
            // The printed text and the JSON number must be the same literal (catches a slip in
            // either; the number is a double, so equality to within its rounding).
            const Real number(m.at("coefficient").get<double>());
            if (abs(number - t.coefficient) > abs(t.coefficient) * Real(2.3e-16)) {
                throw std::logic_error(here + ": text '" + text + "' disagrees with its number");
            }
            for (const auto& [var, p] : m.at("powers").items()) {
                const int v = index_of(vars, var, here);
                const int e = p.get<int>();
                if (e < 0) throw std::logic_error(here + ": negative power");
                if (e == 0) continue;
                t.powers.emplace_back(v, e);
                poly.max_power[v] = std::max(poly.max_power[v], e);
                // A shifted power may repeat the piece's shift as an offset; they must agree.
                if (m.contains("offsets") && m.at("offsets").contains(var) &&
                    (shift_text[v].empty() ||
                     parse_decimal(number_text(child(child(here, "offsets"), var))) != poly.shift[v])) {
                    throw std::logic_error(here + ": offsets disagree with the piece's shift");
                }
            }
            poly.terms.push_back(std::move(t));
        }
        return poly;
    }

    GenericFamily generic_family(const Json& fam, const std::string& path) const {
        GenericFamily f;
        f.variables = fam.at("variables").get<std::vector<std::string>>();
        const std::string ppath = child(path, "pieces");
        std::size_t k = 0;
        for (const Json& piece : fam.at("pieces")) {
            const std::string here = child(ppath, k++);
            f.intervals.push_back(interval(piece.at("interval"), child(here, "interval"), f.variables));
            f.pieces.push_back(polynomial(piece, here, f.variables));
        }
        return f;
    }

    void parse_cfx() {
        const std::string path = "/special/CFX";
        const Json& node = spec.at("special").at("CFX");
        Env env;
        for (const auto& [k, v] : constants) env[k] = leaf(v);
        // Parameters and blend coefficients from their formulas (A1 = 20.0/DEGRAD, BA = ...).
        std::map<std::string, std::string> by_value_text;  // JSON value text -> parameter name
        for (const char* group : {"parameters", "coefficients"}) {
            for (const auto& [name, p] : node.at(group).items()) {
                const FamilyValue v = Expression::parse(p.at("expression").get<std::string>()).eval(env);
                env[name] = v;
                cfx.parameters[name] = v;
                by_value_text[number_text(child(child(child(path, group), name), "value"))] = name;
            }
        }
        for (const char* w : {"F1", "F2"}) {
            cfx.weights.emplace_back(w, Expression::parse(node.at(w).at("expression").get<std::string>()));
        }
        cfx.variables = node.at("variables").get<std::vector<std::string>>();
        std::size_t k = 0;
        for (const Json& piece : node.at("pieces")) {
            const std::string here = child(child(path, "pieces"), k++);
            ExpressionPiece ep;
            ep.value = Expression::parse(piece.at("value").get<std::string>());
            for (const std::string& n : ep.value.names()) {  // operands that are neither weights nor parameters
                if (n != "F1" && n != "F2" && !cfx.parameters.count(n) &&
                    std::find(cfx.variables.begin(), cfx.variables.end(), n) == cfx.variables.end()) {
                    cfx.variables.push_back(n);
                }
            }
            const Json& iv = piece.at("interval");
            ep.interval.variable = index_of(cfx.variables, iv.at("variable").get<std::string>(), here);
            // The JSON bound is the double of a parameter (A1, A2); use that parameter's 50-digit
            // value from its formula instead.
            for (const char* which : {"lower", "upper"}) {
                if (iv.at(which).is_null()) continue;
                const std::string text = number_text(child(child(here, "interval"), which));
                const auto it = by_value_text.find(text);
                if (it == by_value_text.end()) throw std::logic_error(here + ": bound " + text + " is no parameter");
                Bound& b = std::string(which) == "lower" ? ep.interval.lower : ep.interval.upper;
                b.present = true;
                b.closed = iv.at(std::string(which) + "_closed").get<bool>();
                b.value = cfx.parameters.at(it->second).value;
                b.text = node.at("parameters").at(it->second).at("expression").get<std::string>();
                const bool known = std::any_of(cfx.breakpoints.begin(), cfx.breakpoints.end(),
                                               [&](const Breakpoint& bp) { return bp.value == b.value; });
                if (!known) cfx.breakpoints.push_back({iv.at("variable").get<std::string>(), b.text, b.value});
            }
            cfx.pieces.push_back(std::move(ep));
        }
    }

    void parse_cmmq() {
        const std::string path = "/families/CMMQ_NEW";
        const Json& node = spec.at("families").at("CMMQ_NEW");
        cmmq.variables = node.at("variables").get<std::vector<std::string>>();
        for (const auto& [name, p] : node.at("polynomials").items()) {
            cmmq.polynomials.emplace_back(name, polynomial(p, child(child(path, "polynomials"), name), cmmq.variables));
        }
        for (const auto& [name, r] : node.at("ramps").items()) {
            const std::string here = child(child(path, "ramps"), name);
            if (r.contains("expression")) {
                cmmq.derived.emplace_back(name, Expression::parse(r.at("expression").get<std::string>()));
            } else {
                cmmq.polynomials.emplace_back(name, polynomial(r, here, cmmq.variables));
            }
        }
        std::size_t k = 0;
        for (const Json& piece : node.at("pieces")) {
            const std::string here = child(child(path, "pieces"), k++);
            cmmq.pieces.push_back({interval(piece.at("interval"), child(here, "interval"), cmmq.variables),
                                   Expression::parse(piece.at("value").get<std::string>())});
        }
    }

    BumpSpec parse_bump(const std::string& name) const {
        const Json& node = spec.at("families").at(name);
        BumpSpec b;
        b.variables = node.at("variables").get<std::vector<std::string>>();
        if (node.at("shape_function").at("definition").get<std::string>() != kShapeDefinition) {
            throw std::logic_error(name + ": the shape function is not the one this evaluator implements");
        }
        Env params;
        for (const auto& [pname, p] : node.at("parameters").items()) {
            params[pname] = leaf(from_text(p.at("text").get<std::string>()));
        }
        for (const auto& [pname, p] : node.at("parameters").items()) {
            if (!is_decimal(p.at("text").get<std::string>())) {  // e.g. 90.0/DEGRAD: carry its magnitude
                Env env;
                for (const auto& [k, v] : constants) env[k] = leaf(v);
                params[pname] = Expression::parse(p.at("text").get<std::string>()).eval(env);
            }
        }
        // "AY * S(RAL; RALY1, RALY2, ASTARY) * S(RBETA; RBETY1, RBETY2, BSTARY)"
        const std::string value = node.at("value").get<std::string>();
        static const std::regex amp(R"(^\s*(\w+)\s*\*)");
        static const std::regex call(R"(S\(\s*(\w+)\s*;\s*(\w+)\s*,\s*(\w+)\s*,\s*(\w+)\s*\))");
        std::smatch m;
        if (!std::regex_search(value, m, amp)) throw std::logic_error(name + ": no amplitude in '" + value + "'");
        b.amplitude = params.at(m[1].str());
        for (auto it = std::sregex_iterator(value.begin(), value.end(), call); it != std::sregex_iterator(); ++it) {
            const auto& c = *it;
            b.shapes.push_back({index_of(b.variables, c[1].str(), name), params.at(c[2].str()), params.at(c[3].str()),
                                params.at(c[4].str())});
        }
        if (b.shapes.size() != b.variables.size()) throw std::logic_error(name + ": expected one shape per variable");
        // zero_when: Fortran tests joined by .OR. ("(RBETA .LT. -0.0872665) .OR. (RBETA .GT. 0.1745329)").
        static const std::regex cmp(R"((\w+)\s*\.(LT|LE|GT|GE)\.\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][-+]?\d+)?))");
        for (const Json& z : node.at("zero_when")) {
            const std::string test = z.at("listing_test").get<std::string>();
            const std::string rest = std::regex_replace(test, cmp, "");
            if (rest.find_first_not_of(" ().OR") != std::string::npos) {
                throw std::logic_error(name + ": cannot read guard '" + test + "'");
            }
            for (auto it = std::sregex_iterator(test.begin(), test.end(), cmp); it != std::sregex_iterator(); ++it) {
                const auto& c = *it;
                b.guards.push_back({index_of(b.variables, c[1].str(), name), c[2].str(), parse_decimal(c[3].str()), c[3].str()});
            }
        }
        return b;
    }

    FamilyValue eval_cmmq(const std::vector<Real>& x) const {
        Env env;
        for (const auto& [name, poly] : cmmq.polynomials) env[name] = poly.eval(x);
        for (const auto& [name, e] : cmmq.derived) env[name] = e.eval(env);
        return select(cmmq.pieces, x, "CMMQ_NEW").value.eval(env);
    }
    FamilyValue eval_cfx(const std::vector<Real>& x) const {
        Env env = cfx.parameters;
        for (std::size_t i = 0; i < cfx.variables.size(); ++i) env[cfx.variables[i]] = leaf(x[i]);
        for (const auto& [name, e] : cfx.weights) env[name] = e.eval(env);
        return select(cfx.pieces, x, "CFX").value.eval(env);
    }
    static FamilyValue eval_bump(const BumpSpec& b, const std::vector<Real>& x) {
        for (const Guard& g : b.guards) {
            if (g.holds(x[g.variable])) return {Real(0), Real(0)};
        }
        FamilyValue r = b.amplitude;
        for (const Shape& s : b.shapes) r = r * bump_shape(leaf(x[s.variable]), s);
        return r;
    }
    static const ExpressionPiece& select(const std::vector<ExpressionPiece>& pieces, const std::vector<Real>& x,
                                         const char* name) {
        const ExpressionPiece* found = nullptr;
        for (const ExpressionPiece& p : pieces) {
            if (p.interval.contains(x[p.interval.variable])) {
                if (found) throw std::logic_error(std::string(name) + ": overlapping pieces");
                found = &p;
            }
        }
        if (!found) throw std::logic_error(std::string(name) + ": no piece holds");
        return *found;
    }
};

// ------------------------------------------------------------------------------------------------
// SpecEvaluator.
// ------------------------------------------------------------------------------------------------
SpecEvaluator::SpecEvaluator() {
    auto impl = std::make_shared<Impl>();
    const std::string_view text = f15::model::spec_json();
    impl->spec = Json::parse(text.begin(), text.end());
    RawNumberTexts raw;
    Json::sax_parse(text.begin(), text.end(), &raw);
    impl->raw = std::move(raw.texts);
    const Json& spec = impl->spec;

    // Constants in the spec's order (a text may be an expression of numbers: RMASS = 37000/32.174).
    for (const auto& [name, c] : spec.at("constants").items()) {
        impl->constants[name] = evaluate_expression(c.at("text").get<std::string>(), impl->constants);
    }
    constants_ = impl->constants;

    for (const auto& [name, fam] : spec.at("families").items()) {
        const std::string kind = fam.at("kind").get<std::string>();
        if (kind == "polynomial" || kind == "piecewise_polynomial") {
            impl->generic[name] = impl->generic_family(fam, child("/families", name));
            names_.push_back(name);
        }
    }
    for (const char* name : {"EPA02S", "EPA02L"}) {
        impl->generic[name] = impl->generic_family(spec.at("special").at(name), child("/special", name));
        names_.push_back(name);
    }
    for (const auto& [name, f] : impl->generic) impl->variables[name] = f.variables;

    impl->cl = Expression::parse(spec.at("special").at("CL").at("expression").get<std::string>());
    impl->variables["CL"] = impl->cl.names();
    impl->parse_cfx();
    impl->variables["CFX"] = impl->cfx.variables;
    impl->parse_cmmq();
    impl->variables["CMMQ_NEW"] = impl->cmmq.variables;
    special_names_ = {"CL", "CFX", "CMMQ_NEW"};
    for (const auto& [name, fam] : spec.at("families").items()) {
        const std::string kind = fam.at("kind").get<std::string>();
        if (kind == "compact_support_bump") {
            impl->bumps[name] = impl->parse_bump(name);
            impl->variables[name] = impl->bumps[name].variables;
            special_names_.push_back(name);
        } else if (kind != "polynomial" && kind != "piecewise_polynomial" && name != "CMMQ_NEW") {
            throw std::logic_error("spec evaluator: family " + name + " of unknown kind " + kind);
        }
    }
    impl_ = std::move(impl);
}

std::vector<std::string> SpecEvaluator::all_names() const {
    std::vector<std::string> out = names_;
    out.insert(out.end(), special_names_.begin(), special_names_.end());
    return out;
}

const std::vector<std::string>& SpecEvaluator::variables(const std::string& family) const {
    const auto it = impl_->variables.find(family);
    if (it == impl_->variables.end()) throw std::invalid_argument("spec evaluator: unknown family '" + family + "'");
    return it->second;
}

FamilyValue SpecEvaluator::family(const std::string& name, const std::map<std::string, Real>& vars) const {
    std::vector<Real> args;
    for (const std::string& v : variables(name)) {
        const auto it = vars.find(v);
        if (it == vars.end()) throw std::invalid_argument(name + ": variable " + v + " missing");
        args.push_back(it->second);
    }
    return family(name, args);
}

FamilyValue SpecEvaluator::family(const std::string& name, const std::vector<Real>& args) const {
    if (args.size() != variables(name).size()) {
        throw std::invalid_argument(name + ": expected " + std::to_string(variables(name).size()) + " arguments");
    }
    if (const auto it = impl_->generic.find(name); it != impl_->generic.end()) {
        return it->second.pieces[it->second.select(name, args)].eval(args);
    }
    if (name == "CL") return impl_->cl.eval(Env{{impl_->variables.at("CL").front(), leaf(args[0])}});
    if (name == "CFX") return impl_->eval_cfx(args);
    if (name == "CMMQ_NEW") return impl_->eval_cmmq(args);
    return Impl::eval_bump(impl_->bumps.at(name), args);
}

std::size_t SpecEvaluator::piece_index(const std::string& name, const std::vector<Real>& args) const {
    const auto it = impl_->generic.find(name);
    if (it == impl_->generic.end()) throw std::invalid_argument("piece_index: not a generic family: " + name);
    return it->second.select(name, args);
}

std::optional<FamilyValue> SpecEvaluator::partial(const std::string& name, const std::vector<Real>& args,
                                                  std::size_t index, const Real& h) const {
    const auto it = impl_->generic.find(name);
    if (it == impl_->generic.end()) throw std::invalid_argument("partial: not a generic family: " + name);
    const GenericFamily& f = it->second;
    std::vector<Real> lo = args, hi = args;
    lo.at(index) -= h;
    hi.at(index) += h;
    const std::size_t piece = f.select(name, args);
    if (f.select(name, lo) != piece || f.select(name, hi) != piece) return std::nullopt;
    const Real slope = (f.pieces[piece].eval(hi).value - f.pieces[piece].eval(lo).value) / (2 * h);
    return FamilyValue{slope, f.pieces[piece].partial_abs_sum(args, static_cast<int>(index))};
}

std::vector<Breakpoint> SpecEvaluator::breakpoint_list(const std::string& family) const {
    std::vector<Breakpoint> out;
    auto add = [&out](const std::string& var, const std::string& text, const Real& value) {
        for (const Breakpoint& b : out) {
            if (b.variable == var && b.value == value) return;
        }
        out.push_back({var, text, value});
    };
    auto add_intervals = [&](const std::vector<std::string>& vars, const auto& intervals) {
        for (const Interval& iv : intervals) {
            for (const Bound* b : {&iv.lower, &iv.upper}) {
                if (b->present) add(vars[iv.variable], b->text, b->value);
            }
        }
    };
    const std::vector<std::string>& vars = variables(family);
    if (const auto it = impl_->generic.find(family); it != impl_->generic.end()) {
        add_intervals(vars, it->second.intervals);
    } else if (family == "CFX") {
        out = impl_->cfx.breakpoints;
    } else if (family == "CMMQ_NEW") {
        std::vector<Interval> ivs;
        for (const auto& p : impl_->cmmq.pieces) ivs.push_back(p.interval);
        add_intervals(vars, ivs);
    } else if (const auto b = impl_->bumps.find(family); b != impl_->bumps.end()) {
        for (const Guard& g : b->second.guards) add(vars[g.variable], g.text, g.value);
    }
    std::sort(out.begin(), out.end(), [](const Breakpoint& a, const Breakpoint& b) {
        return a.variable != b.variable ? a.variable < b.variable : a.value < b.value;
    });
    return out;
}

std::vector<std::string> SpecEvaluator::breakpoints(const std::string& family) const {
    std::vector<std::string> out;
    for (const Breakpoint& b : breakpoint_list(family)) out.push_back(b.text);
    return out;
}

}  // namespace f15::spec_eval
