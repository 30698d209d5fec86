// `f15check eval` is a public interface: users' scripts read its output. These checks pin its
// input and output format and its errors (exit 2, one line naming the field, nothing on stdout).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "f15/model/variant.hpp"

namespace {

struct Run {
    int status;
    std::string out, err;
};

Run run_eval(const std::string& input) {
    namespace fs = std::filesystem;
    static int counter = 0;
    const fs::path dir = fs::temp_directory_path() / ("f15check_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(dir);
    std::ofstream(dir / "in.json") << input;
    const std::string cmd = std::string(F15CHECK_EXE) + " eval < " + (dir / "in.json").string() + " > " +
                            (dir / "out").string() + " 2> " + (dir / "err").string();
    const int rc = std::system(cmd.c_str());
    auto slurp = [](const fs::path& p) {
        std::ifstream f(p);
        std::stringstream s;
        s << f.rdbuf();
        return s.str();
    };
    Run r{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(dir / "out"), slurp(dir / "err")};
    fs::remove_all(dir);
    return r;
}

const std::string kSpinState =
    "[72.43843412478859, -4.675371345589031, 0.6120368284381247, -0.08750059351416796, "
    "1.932091299093236, -17.559971492681406, -2.593040719284811, 0.23292346721337218]";
const std::string kSpinParams = "[-19.14, 0, 0, 4.15, 4.15, 0, 0, 8.3]";

}  // namespace

TEST_CASE("eval prints f, coefficients and both Jacobians for the fast form", "[cli][eval]") {
    const auto r = run_eval("{\"form\": \"fast\", \"state\": " + kSpinState + ", \"params\": " + kSpinParams + "}");
    REQUIRE(r.status == 0);
    CHECK(r.err.empty());
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j.is_object());
    CHECK(j.at("f").size() == 8);
    for (const char* k : {"CX", "CY", "CZ", "CLM", "CMM", "CNM"}) CHECK(j.at("coefficients").contains(k));
    REQUIRE(j.at("jacobian").size() == 8);
    CHECK(j.at("jacobian")[0].size() == 8);
    CHECK(j.at("jacobian_params").size() == 8);
    // dF(1)/dq = DEGRAD exactly (alpha-dot = DEGRAD*(q + ...)), a fixed point of the format.
    CHECK(j.at("jacobian")[0][3].get<double>() == Approx(57.29577951).epsilon(1e-6));
}

TEST_CASE("eval numbers carry 17 significant digits", "[cli][eval]") {
    const auto r = run_eval("{\"state\": " + kSpinState + ", \"params\": " + kSpinParams + "}");
    REQUIRE(r.status == 0);
    // CX at the spin is about 0.4186...: 17 significant digits after "0.".
    const auto pos = r.out.find("\"CX\": ");
    REQUIRE(pos != std::string::npos);
    const std::string num = r.out.substr(pos + 6, r.out.find(',', pos) - pos - 6);
    CHECK(num.size() == std::string("0.41861761483173926").size());
}

TEST_CASE("eval takes an array and answers with an array in the same order", "[cli][eval]") {
    const std::string one = "{\"form\": \"reference\", \"state\": " + kSpinState + ", \"params\": " + kSpinParams + "}";
    const std::string two = "{\"form\": \"fast\", \"variant\": \"baumann_old_cmq\", \"state\": " + kSpinState +
                            ", \"params\": " + kSpinParams + "}";
    const auto r = run_eval("[" + one + ", " + two + "]");
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j.is_array());
    REQUIRE(j.size() == 2);
    CHECK_FALSE(j[0].contains("jacobian"));  // the reference form has no Jacobian
    CHECK(j[1].contains("jacobian"));
    // The old Cmq changes CMM at the spin (q != 0), nothing else in the coefficients.
    CHECK(j[0]["coefficients"]["CMM"].get<double>() != j[1]["coefficients"]["CMM"].get<double>());
    CHECK(j[0]["coefficients"]["CX"].get<double>() == Approx(j[1]["coefficients"]["CX"].get<double>()).epsilon(1e-14));
}

TEST_CASE("eval's reference form honours mcdonnell_1990_real_literals", "[cli][eval]") {
    // The literals rounded to single move the coefficients by ~1e-8 relative; the two forms agree
    // to ~1e-14 (crosscheck [rhs]): the reference's rounded CX must sit with the fast form's, away
    // from the reference's printed one.
    auto eval = [](const std::string& form, const std::string& variant) {
        const auto r = run_eval("{\"form\": \"" + form + "\", \"variant\": \"" + variant + "\", \"state\": " + kSpinState +
                                ", \"params\": " + kSpinParams + "}");
        REQUIRE(r.status == 0);
        return nlohmann::json::parse(r.out)["coefficients"]["CX"].get<double>();
    };
    const double ref_plain = eval("reference", "mcdonnell_1990");
    const double ref_single = eval("reference", "mcdonnell_1990_real_literals");
    const double fast_single = eval("fast", "mcdonnell_1990_real_literals");
    CHECK(std::abs(ref_single - fast_single) <= 1e-12);
    CHECK(std::abs(ref_single - ref_plain) > 1e-10);
}

TEST_CASE("eval applies a literal override of the ambiguity table", "[cli][eval]") {
    // A-27 (CMLR piece 1, RAL^4): the seed's -15.83 instead of -45.83 changes CLM below 45 deg.
    const std::string state = "[30, 2, 0.1, 0, 0.2, 5, 0, 0.4]";
    const std::string params = "[-10, 0, 0, 4.15, 4.15, 0, 0, 8.3]";
    const auto base = run_eval("{\"state\": " + state + ", \"params\": " + params + "}");
    const auto over = run_eval("{\"state\": " + state + ", \"params\": " + params +
                               ", \"overrides\": [{\"ambiguity\": \"A-27\", \"source\": \"seed\"}]}");
    REQUIRE(base.status == 0);
    REQUIRE(over.status == 0);
    const auto b = nlohmann::json::parse(base.out), o = nlohmann::json::parse(over.out);
    CHECK(b["coefficients"]["CLM"].get<double>() != o["coefficients"]["CLM"].get<double>());
    CHECK(b["coefficients"]["CMM"].get<double>() == o["coefficients"]["CMM"].get<double>());
}

TEST_CASE("eval rejects bad input with the field and the allowed range", "[cli][eval][robustness]") {
    const std::string ok_params = "\"params\": [0, 0, 0, 4.15, 4.15, 0, 0, 8.3]";
    auto with_state = [&](const std::string& s) { return "{\"state\": " + s + ", " + ok_params + "}"; };
    struct Case {
        std::string input, expected;
    };
    const std::vector<Case> cases = {
        {with_state("[90.5, 0, 0, 0, 0, 0, 0, 0.3]"), "state[0] (alpha) = 90.5 is outside the model: allowed -20 <= alpha <= 90 deg"},
        {with_state("[-20.5, 0, 0, 0, 0, 0, 0, 0.3]"), "state[0] (alpha)"},
        {with_state("[10, 0, 0, 0, 0, 0, 0, 0]"), "state[7] (V/1000) = 0 is outside the model: allowed 0.001 <= V/1000 <= 10 (1 to 10,000 ft/s)"},
        {with_state("[10, 0, 0, 0, 0, 0, 0, -0.2]"), "state[7] (V/1000)"},
        {with_state("[10, 0, 0, 0, 0, 90, 0, 0.3]"), "state[5] (theta) = 90"},
        {with_state("[10, 0, 0, 0, 0, -90, 0, 0.3]"), "state[5] (theta)"},
        {with_state("[10, 0, 0, 0, 0, 0, 0, 1e999]"), "not finite"},
        {with_state("[10, 0, 0, 0, 0, 0, 0]"), "input.state: must be an array of 8 numbers"},
        {with_state("[10, \"a\", 0, 0, 0, 0, 0, 0.3]"), "input.state[1]: must be a number"},
        {"{" + ok_params + "}", "input.state: missing"},
        {"{\"state\": [10, 0, 0, 0, 0, 0, 0, 0.3], \"params\": [0, 0, 0, 0, 0, 0, 0, 1e400]}", "not finite"},
        {"{\"form\": \"slow\", \"state\": [10, 0, 0, 0, 0, 0, 0, 0.3], " + ok_params + "}", "input.form: \"slow\" is not allowed; allowed: \"fast\", \"reference\""},
        {"{\"variant\": \"f14\", \"state\": [10, 0, 0, 0, 0, 0, 0, 0.3], " + ok_params + "}", "variant: unknown name 'f14'; allowed: mcdonnell_1990, baumann_old_cmq, cndr_corrected, mcdonnell_1990_real_literals"},
        {"{\"thrust_input\": \"half\", \"state\": [10, 0, 0, 0, 0, 0, 0, 0.3], " + ok_params + "}", "input.thrust_input"},
        {"{\"stat\": [10, 0, 0, 0, 0, 0, 0, 0.3], " + ok_params + "}", "input.stat: unknown field"},
        {"{\"overrides\": [{\"ambiguity\": \"A-99\", \"source\": \"seed\"}], \"state\": [10, 0, 0, 0, 0, 0, 0, 0.3], " + ok_params + "}", "input.overrides[0]: literal override: no numeric candidate"},
        {"[{\"state\": [10, 0, 0, 0, 0, 0, 0, 0.3], " + ok_params + "}, 5]", "input[1]: must be an object"},
        {"{\"state\": [10, 0, 0, 0, ", "not valid JSON"},
    };
    for (const auto& c : cases) {
        INFO(c.input);
        const auto r = run_eval(c.input);
        CHECK(r.status == 2);
        CHECK(r.out.empty());  // nothing half-written
        CHECK(r.err.find(c.expected) != std::string::npos);
    }
}

TEST_CASE("eval --help lists every named variant of the model's table", "[cli][eval]") {
    namespace fs = std::filesystem;
    const fs::path out = fs::temp_directory_path() / ("f15check_cli_help_" + std::to_string(::getpid()));
    const int rc = std::system((std::string(F15CHECK_EXE) + " eval --help > " + out.string() + " 2>&1").c_str());
    REQUIRE(WIFEXITED(rc));
    CHECK(WEXITSTATUS(rc) == 0);
    std::ifstream f(out);
    std::stringstream s;
    s << f.rdbuf();
    fs::remove(out);
    REQUIRE(f15::model::named_variants().size() >= 4);
    for (const auto& v : f15::model::named_variants()) {
        INFO(v.name);
        // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on the inlined
        // operator+ of a literal and a temporary here.
        const std::string quoted = std::string("\"").append(v.name).append("\"");
        CHECK(s.str().find(quoted) != std::string::npos);
    }
}
