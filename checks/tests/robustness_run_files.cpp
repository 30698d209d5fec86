// Malformed inputs to `f15check run`, `simulate`, `drift` and `report` (label `robustness`): each
// exits 2 with one line naming the file and the field, and writes nothing.
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>

#include "robustness_helpers.hpp"

namespace fs = std::filesystem;

namespace {

using robustness::one_line;
using robustness::shell_status;
using robustness::slurp;
using robustness::snapshot;

struct Outcome {
    int status;
    std::string err;
    bool wrote_output;
};

Outcome run_tool(const std::string& args_before_file, const std::string& content) {
    static int n = 0;
    const fs::path dir = fs::temp_directory_path() / ("f15check_robust_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    fs::create_directories(dir);
    std::ofstream(dir / "in.json") << content;
    const fs::path out = dir / "out";
    const std::string cmd = std::string(F15CHECK_EXE) + " " + args_before_file + " " + (dir / "in.json").string() + " --out " +
                            out.string() + " > /dev/null 2> " + (dir / "err").string();
    const int rc = std::system(cmd.c_str());
    std::ifstream e(dir / "err");
    std::stringstream s;
    s << e.rdbuf();
    Outcome o{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, s.str(), fs::exists(out) && !fs::is_empty(out)};
    fs::remove_all(dir);
    return o;
}

const std::string kGoodStart = R"("start": {"state": [72.44, -4.68, 0.612, -0.0875, 1.932, -17.56, -2.59, 0.2329], "params": [-19.14, 0, 0, 4.15, 4.15, 0, 0, 8.3]})";

std::string run_file(const std::string& extra, const std::string& start = kGoodStart, const std::string& parameter = "\"elevator\"",
                     const std::string& range = "[-30, 15]") {
    return "{\"schema\": \"f15check-run/1\", \"name\": \"t\", \"kind\": \"equilibrium\", " + start + ", \"parameter\": " + parameter +
           ", \"range\": " + range + (extra.empty() ? "" : ", " + extra) + "}";
}
std::string sim_file(const std::string& extra, const std::string& start = kGoodStart) {
    return "{\"schema\": \"f15check-run/1\", \"name\": \"t\", \"kind\": \"simulation\", " + start + ", \"duration\": 1" +
           (extra.empty() ? "" : ", " + extra) + "}";
}

// Which check rejected an input, read off the one-line message: the JSON parser, the JSON Schema
// (the message ends "(schema ID at /pointer)"), the loaders' model-dependent checks, the numerics,
// or the file system.
std::string error_class(const std::string& err) {
    if (err.find(": not valid JSON") != std::string::npos || err.find(": duplicate key") != std::string::npos) return "json";
    if (err.find("(schema f15check-") != std::string::npos) return "schema";
    if (err.find("did not converge") != std::string::npos) return "numerical";
    if (err.find("cannot be opened") != std::string::npos) return "io";
    return "semantic";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    return s.replace(s.find(from), from.size(), to);
}


// A copy of the repository's inputs (run files, simulation files, golden data) to break.
fs::path temporary_repository(const std::string& tag) {
    const fs::path dir = fs::temp_directory_path() / ("f15check_repo_" + std::to_string(::getpid()) + "_" + tag);
    const fs::path src = F15_SOURCE_DIR;
    fs::remove_all(dir);
    fs::create_directories(dir / "golden");
    fs::create_directories(dir / "checks/f15");
    for (const char* f : {"thesis_claims.json", "baselines.json"}) fs::copy_file(src / "golden" / f, dir / "golden" / f);
    for (const char* d : {"runs", "simulations"}) fs::copy(src / "checks/f15" / d, dir / "checks/f15" / d, fs::copy_options::recursive);
    return dir;
}


// A malformed file, the class of check that must reject it and a part of the message.
struct Case {
    std::string what, content, cls, expected;
};

// Each case given to `f15check SUBCOMMAND` exits 2 with the expected class and message on one
// line, and writes nothing.
void expect_rejected(const std::string& subcommand, const std::vector<Case>& cases) {
    for (const auto& c : cases) {
        INFO(c.what << ": " << c.content);
        const auto o = run_tool(subcommand, c.content);
        CHECK(o.status == 2);
        CHECK(error_class(o.err) == c.cls);
        if (c.cls != "numerical") CHECK(one_line(o.err));  // a run that starts prints its header line first
        CHECK(o.err.find(c.expected) != std::string::npos);
        CHECK_FALSE(o.wrote_output);
    }
}

// A malformed file that starts from an equilibrium run, and a part of the message.
struct BesideCase {
    std::string what, content, expected;
};

// Each case, written beside a copy of spin_elevator.json (the run it starts from) and given to
// `f15check run`, exits 2 naming the file and the field, and writes nothing.
void expect_rejected_beside_spin_elevator(const std::vector<BesideCase>& cases) {
    const std::string root = F15_SOURCE_DIR;
    for (const auto& c : cases) {
        INFO(c.what << ": " << c.content);
        const fs::path dir = fs::temp_directory_path() / ("f15check_robust_beside_" + std::to_string(::getpid()));
        fs::create_directories(dir);
        fs::copy_file(root + "/checks/f15/runs/spin_elevator.json", dir / "spin_elevator.json", fs::copy_options::overwrite_existing);
        std::ofstream(dir / "in.json") << c.content;
        const int rc = std::system((std::string(F15CHECK_EXE) + " run " + (dir / "in.json").string() + " --out " + (dir / "out").string() +
                                    " > /dev/null 2> " + (dir / "err").string()).c_str());
        std::ifstream e(dir / "err");
        std::stringstream err;
        err << e.rdbuf();
        INFO(err.str());
        CHECK((WIFEXITED(rc) ? WEXITSTATUS(rc) : -1) == 2);
        CHECK(err.str().find(c.expected) != std::string::npos);
        CHECK(err.str().find("in.json") != std::string::npos);  // the file is named
        CHECK_FALSE((fs::exists(dir / "out") && !fs::is_empty(dir / "out")));
        fs::remove_all(dir);
    }
}

}  // namespace

TEST_CASE("malformed run files are rejected with the field named, and nothing is written", "[robustness]") {
    const std::vector<Case> cases = {
        {"not JSON", "{\"schema\": ", "json", "not valid JSON"},
        {"top level array", "[1, 2]", "schema", "(top level): must be a JSON object"},
        {"wrong schema", "{\"schema\": \"f15check-run/9\", \"name\": \"t\"}", "schema", "schema: must be \"f15check-run/1\""},
        {"unknown field", run_file("\"colour\": 3"), "schema", "colour: unknown field (allowed: kind, name, schema, allow_outside_physical_range, branch_switching, claims, description, direction"},
        {"missing name", "{\"schema\": \"f15check-run/1\", \"kind\": \"equilibrium\"}", "schema", "name: missing (schema f15check-run/1 at /name)"},
        {"missing kind", "{\"schema\": \"f15check-run/1\", \"name\": \"t\"}", "schema", "kind: missing"},
        {"empty name", replaced(run_file(""), "\"name\": \"t\"", "\"name\": \"\""), "schema", "name: must be a non-empty string"},
        {"unknown kind (left to the loader, which lists the kinds it runs)", "{\"schema\": \"f15check-run/1\", \"name\": \"t\", \"kind\": \"cycles\"}",
         "semantic", "kind: \"cycles\" is not supported (allowed: equilibrium, periodic, two_parameter, simulation)"},
        {"unknown parameter", run_file("", kGoodStart, "\"flaps\""), "semantic", "unknown parameter 'flaps'"},
        {"parameter not a string", run_file("", kGoodStart, "3"), "schema", "parameter: must be a string"},
        {"range reversed", run_file("", kGoodStart, "\"elevator\"", "[15, -30]"), "semantic", "range: min must be below max"},
        {"range not an array", run_file("", kGoodStart, "\"elevator\"", "5"), "schema", "range: must be [min, max] (schema f15check-run/1 at /range)"},
        {"range of three", run_file("", kGoodStart, "\"elevator\"", "[1, 2, 3]"), "schema", "range: must be [min, max]"},
        {"range bound a string", run_file("", kGoodStart, "\"elevator\"", "[-30, \"15\"]"), "schema", "range[1]: must be a number (schema f15check-run/1 at /range/1)"},
        {"start outside range", run_file("", kGoodStart, "\"elevator\"", "[0, 15]"), "semantic", "lies outside the range"},
        {"state too short", run_file("", R"("start": {"state": [1, 2, 3], "params": [0, 0, 0, 4, 4, 0, 0, 8]})"), "schema", "start.state: must be an array of 8 numbers"},
        {"params too long", run_file("", R"("start": {"state": [10, 0, 0, 0, 0, 0, 0, 0.3], "params": [0, 0, 0, 4, 4, 0, 0, 8, 9]})"), "schema",
         "start.params: must be an array of 8 numbers (schema f15check-run/1 at /start/params)"},
        {"start with both forms", run_file("", R"("start": {"trim": {"speed_fps": 600, "params": [0, 0, 0, 4, 4, 0, 0, 8]}, "state": [10, 0, 0, 0, 0, 0, 0, 0.3]})"),
         "schema", "start.state: unknown field (allowed: trim)"},
        {"start without state", run_file("", R"("start": {"params": [0, 0, 0, 4, 4, 0, 0, 8]})"), "schema", "start.state: missing"},
        {"trim without params", run_file("", R"("start": {"trim": {"speed_fps": 600}})"), "schema", "start.trim.params: missing"},
        {"trim speed out of range", run_file("", R"("start": {"trim": {"speed_fps": 5000, "params": [-19.14, 0, 0, 4, 4, 0, 0, 8]}})"), "schema",
         "start.trim.speed_fps: 5000 is outside the allowed range [0.001, 2000] (schema f15check-run/1 at /start/trim/speed_fps)"},
        {"trim bank a string", run_file("", R"("start": {"trim": {"speed_fps": 600, "bank_deg": "level", "params": [-19.14, 0, 0, 4, 4, 0, 0, 8]}})"), "schema",
         "start.trim.bank_deg: must be a number in [-85, 85]"},
        {"trim free control unknown", run_file("", R"("start": {"trim": {"speed_fps": 600, "params": [-19.14, 0, 0, 4, 4, 0, 0, 8], "free_controls": ["flaps"]}})"),
         "semantic", "start.trim.free_controls[0]: unknown parameter 'flaps'"},
        {"alpha outside the fits", run_file("", R"("start": {"state": [95, 0, 0, 0, 0, 0, 0, 0.3], "params": [-19.14, 0, 0, 4, 4, 0, 0, 8]})", "\"elevator\""),
         "semantic", "start.state[0] (alpha) = 95 is outside the model: allowed -20 <= alpha <= 90 deg"},
        {"V zero", run_file("", R"("start": {"state": [10, 0, 0, 0, 0, 0, 0, 0], "params": [-19.14, 0, 0, 4, 4, 0, 0, 8]})"), "semantic", "start.state[7] (V/1000)"},
        {"theta 90", run_file("", R"("start": {"state": [10, 0, 0, 0, 0, 90, 0, 0.3], "params": [-19.14, 0, 0, 4, 4, 0, 0, 8]})"), "semantic", "start.state[5] (theta)"},
        {"non-finite number", run_file("", R"("start": {"state": [10, 0, 0, 0, 0, 0, 0, 1e999], "params": [-19.14, 0, 0, 4, 4, 0, 0, 8]})"), "json", "not valid JSON"},
        {"string in params", run_file("", R"("start": {"state": [10, 0, 0, 0, 0, 0, 0, 0.3], "params": [-19.14, "x", 0, 4, 4, 0, 0, 8]})"), "schema",
         "start.params[1]: must be a number in [-30, 30] (schema f15check-run/1 at /start/params/1)"},
        {"claims not strings", run_file("\"claims\": [\"E1\", 2]"), "schema", "claims[1]: must be a string"},
        {"unknown variant", run_file("\"variant\": \"f14a\""), "semantic", "variant: variant: unknown name 'f14a'"},
        {"bad override", run_file("\"overrides\": [{\"ambiguity\": \"A-01\", \"source\": \"Q\"}]"), "semantic", "overrides[0]: literal override: no numeric candidate 'Q'"},
        {"override without source", run_file("\"overrides\": [{\"ambiguity\": \"A-27\"}]"), "schema", "overrides[0].source: missing"},
        {"override not an object", run_file("\"overrides\": [\"A-27:seed\"]"), "schema", "overrides[0]: must be {\"ambiguity\": ..., \"source\": ...}"},
        {"ds out of range", run_file("\"settings\": {\"ds\": -1}"), "schema", "settings.ds: -1 is outside the allowed range [1e-09, 100]"},
        {"ds_min above ds", run_file("\"settings\": {\"ds\": 0.01, \"ds_min\": 0.1}"), "semantic", "settings: need ds_min <= ds <= ds_max"},
        {"max_points not an integer", run_file("\"settings\": {\"max_points\": 2.5}"), "schema", "settings.max_points: must be an integer in [2, 1e+06]"},
        {"unknown setting", run_file("\"settings\": {\"speed\": 2}"), "schema", "settings.speed: unknown field (allowed: ds, ds_max, ds_min, max_points)"},
        {"bad direction", run_file("\"direction\": \"sideways\""), "schema",
         "direction: \"sideways\" is not allowed (allowed: both, increasing, decreasing) (schema f15check-run/1 at /direction)"},
        {"branch_switching not bool", run_file("\"branch_switching\": 1"), "schema", "branch_switching: must be true or false"},
        {"max_branches zero", run_file("\"max_branches\": 0"), "schema", "max_branches: 0 is outside the allowed range [1, 100]"},
        {"simulation field in an equilibrium run", run_file("\"duration\": 5"), "schema", "duration: unknown field"},
        {"start that does not converge", run_file("", R"("start": {"state": [40, 10, 2, 1, -2, 30, 40, 0.9], "params": [-19.14, 0, 0, 4, 4, 0, 0, 8]})"),
         "numerical", "Newton did not converge"},
        {"simulation file given to run", sim_file(""), "semantic", "kind: \"simulation\" files are integrated by `f15check simulate"},
        {"duplicate key", run_file("\"direction\": \"both\", \"direction\": \"increasing\""), "json", "direction: duplicate key"},
        {"duplicate nested key", run_file("", R"("start": {"state": [72.44, -4.68, 0.612, -0.0875, 1.932, -17.56, -2.59, 0.2329], "params": [-19.14, 0, 0, 4.15, 4.15, 0, 0, 8.3], "params": [0, 0, 0, 4, 4, 0, 0, 8]})"),
         "json", "start.params: duplicate key"},
        {"points beyond the memory limit", run_file("\"settings\": {\"ds\": 1e-9, \"ds_max\": 1e-9, \"ds_min\": 1e-14, \"max_points\": 1000000}"), "semantic",
         "settings.max_points: 6e+06 points (max_points 1000000 x 6 branches) would need about 36 GB of memory; the limit is 2 GB"},
        {"elevator beyond its travel", run_file("", R"("start": {"state": [72.44, -4.68, 0.612, -0.0875, 1.932, -17.56, -2.59, 0.2329], "params": [-1.2e39, 0, 0, 4.15, 4.15, 0, 0, 8.3]})",
                                                "\"rudder\"", "[-30, 30]"),
         "schema", "start.params[0]: -1.2e+39 is outside the allowed range [-30, 15] (the physical range of elevator, deg; \"allow_outside_physical_range\": true goes beyond)"},
        {"range beyond the physical range", run_file("", kGoodStart, "\"elevator\"", "[-30, 50]"), "semantic",
         "range[1]: 50 is outside the physical range [-30, 15] deg of elevator"},
        {"physical-range opt-out not a boolean", run_file("\"allow_outside_physical_range\": 1"), "schema", "allow_outside_physical_range: must be true or false"},
    };
    expect_rejected("run", cases);
}

TEST_CASE("malformed two-parameter run files are rejected with the field named, and nothing is written", "[robustness]") {
    // Each file lies beside a copy of the equilibrium run it starts from (spin_elevator: two HB
    // points, no LP, parameter elevator, 8.3 klbf split evenly).
    auto curve = [](const std::string& start, const std::string& second, const std::string& second_range, const std::string& extra = "") {
        return "{\"schema\": \"f15check-run/1\", \"name\": \"t\", \"kind\": \"two_parameter\", \"start\": " + start +
               ", \"range\": [-30, 15]" + (second.empty() ? "" : ", \"second_parameter\": " + second) +
               ", \"second_range\": " + second_range + (extra.empty() ? "" : ", " + extra) + "}";
    };
    const std::string hb = R"({"run": "spin_elevator", "type": "HB", "near": -15.8})";
    const std::vector<BesideCase> cases = {
        {"missing second parameter", curve(hb, "", "[0, 30]"), "second_parameter: missing"},
        {"unknown second parameter", curve(hb, "\"flaps\"", "[0, 30]"), "unknown parameter 'flaps' (allowed: elevator"},
        {"start type not LP or HB", curve(R"({"run": "spin_elevator", "type": "BP", "near": -15.8})", "\"total_thrust\"", "[0, 30]"),
         "start.type: \"BP\" is not allowed (allowed: LP, HB)"},
        {"start run as a path", curve(R"({"run": "../spin_elevator", "type": "HB", "near": -15.8})", "\"total_thrust\"", "[0, 30]"),
         "start.run: \"../spin_elevator\" must be the plain name"},
        {"start run missing", curve(R"({"run": "nope", "type": "HB", "near": -15.8})", "\"total_thrust\"", "[0, 30]"),
         "start.run: no equilibrium run file"},
        {"no such special point", curve(R"({"run": "spin_elevator", "type": "LP", "near": -15.8})", "\"total_thrust\"", "[0, 30]"),
         "start.type: the run 'spin_elevator' has no LP point"},
        {"second parameter the same as the first", curve(hb, "\"elevator\"", "[-30, 15]"), "is not independent of the start run's parameter elevator"},
        {"start outside the second range", curve(hb, "\"total_thrust\"", "[10, 30]"), "second_range: the start value 8.3"},
        {"second range reversed", curve(hb, "\"total_thrust\"", "[30, 0]"), "second_range: min must be below max"},
        {"near outside the range", curve(R"({"run": "spin_elevator", "type": "HB", "near": 40})", "\"total_thrust\"", "[0, 30]"),
         "start.near: 40.000000 lies outside range"},
        {"unknown field", curve(hb, "\"total_thrust\"", "[0, 30]", "\"colour\": 1"), "colour: unknown field"},
        {"bad setting", curve(hb, "\"total_thrust\"", "[0, 30]", "\"settings\": {\"ds\": 0}"), "settings.ds: 0 is outside the allowed range"},
        {"second range beyond the physical range", curve(hb, "\"total_thrust\"", "[-1e300, 1e300]", "\"settings\": {\"max_points\": 1000000}"),
         "second_range[0]: -1e+300 is outside the physical range [0, 60] klbf of total_thrust"},
        {"curve points beyond the memory limit", curve(hb, "\"total_thrust\"", "[0, 30]", "\"settings\": {\"max_points\": 1000000}"),
         "settings.max_points: 2e+06 points (max_points 1000000 x 2 curves) would need about"},
        {"max_points not an integer", curve(hb, "\"total_thrust\"", "[0, 30]", "\"settings\": {\"max_points\": 20.5}"),
         "settings.max_points: must be an integer"},
    };
    expect_rejected_beside_spin_elevator(cases);
}

TEST_CASE("malformed periodic-orbit run files are rejected with the field named, and nothing is written", "[robustness]") {
    // Each file lies beside a copy of the equilibrium run it starts from (spin_elevator: Hopf
    // points at elevator -21.40 and -15.78).
    auto cycles = [](const std::string& start, const std::string& extra = "") {
        return "{\"schema\": \"f15check-run/1\", \"name\": \"t\", \"kind\": \"periodic\"" +
               (start.empty() ? "" : ", \"start\": " + start) + (extra.empty() ? "" : ", " + extra) + "}";
    };
    const std::string hb = R"({"run": "spin_elevator", "type": "HB", "near": -15.8})";
    const std::vector<BesideCase> cases = {
        {"missing start", cycles(""), "start: missing"},
        {"start type not HB", cycles(R"({"run": "spin_elevator", "type": "LP", "near": -15.8})"), "start.type: \"LP\" is not allowed (allowed: HB, PD, BPC, limit_cycle)"},
        {"side on a Hopf start", cycles(R"({"run": "spin_elevator", "type": "HB", "near": -15.8, "side": 1})"), "start.side: applies only to a BPC start"},
        {"side neither +1 nor -1", cycles(R"({"run": "spin_elevator", "type": "BPC", "near": -15.8, "side": 2})"), "start.side: "},
        {"PD start from an equilibrium run", cycles(R"({"run": "spin_elevator", "type": "PD", "near": -15.8})"),
         "start.run: \"spin_elevator\" is a run of kind equilibrium; a PD start needs a periodic run"},
        {"BPC start from itself (a loop)", cycles(R"({"run": "in", "type": "BPC", "near": -15.8})"),
         "start.run: \"in\" is already in the chain of periodic starts that leads here (a loop)"},
        {"start run as a path", cycles(R"({"run": "../runs/spin_elevator", "type": "HB", "near": -15.8})"), "must be the plain name"},
        {"start run missing", cycles(R"({"run": "nope", "type": "HB", "near": -15.8})"), "start.run: no equilibrium run file"},
        {"near outside the range", cycles(R"({"run": "spin_elevator", "type": "HB", "near": 40})"), "start.near: 40.000000 lies outside range"},
        {"no Hopf point near", cycles(R"({"run": "spin_elevator", "type": "HB", "near": 0})"), "start.near: no HB point of 'spin_elevator' within 0.5"},
        {"range reversed", cycles(hb, "\"range\": [15, -30]"), "range: min must be below max"},
        {"unknown field", cycles(hb, "\"colour\": 1"), "colour: unknown field"},
        {"ntst too small", cycles(hb, "\"settings\": {\"ntst\": 2}"), "settings.ntst: 2 is outside the allowed range"},
        {"ncol too large", cycles(hb, "\"settings\": {\"ncol\": 9}"), "settings.ncol: 9 is outside the allowed range"},
        {"unknown setting", cycles(hb, "\"settings\": {\"nmx\": 9}"), "settings.nmx: unknown field"},
        {"ds above ds_max", cycles(hb, "\"settings\": {\"ds\": 5, \"ds_max\": 1}"), "settings: need ds_min <= ds <= ds_max"},
        {"ntst not an integer", cycles(hb, "\"settings\": {\"ntst\": 4.9}"), "settings.ntst: must be an integer in [4, 1000]"},
        {"orbits beyond the memory limit", cycles(hb, "\"settings\": {\"max_points\": 100000, \"ntst\": 1000, \"ncol\": 7}"),
         "settings.max_points: 7e+08 collocation nodes (max_points 100000 orbits of ntst*ncol+1 = 7001) would need about"},
        {"start run names a periodic file (this one)", cycles(R"({"run": "in", "type": "HB", "near": -15.8})"),
         "start.run: the equilibrium run cannot be used: "},
        {"start run names a periodic file: the kind is named", cycles(R"({"run": "in", "type": "HB", "near": -15.8})"),
         "kind: \"periodic\" is not an equilibrium run"},
        {"limit_cycle start without direction", cycles(R"({"type": "limit_cycle", "simulation": "s.json", "parameter": "rudder"})"),
         "start.direction: missing"},
        {"limit_cycle start from a missing simulation",
         cycles(R"({"type": "limit_cycle", "simulation": "nope.json", "parameter": "rudder", "direction": "decreasing"})"),
         "start.simulation: no simulation file"},
        {"limit_cycle start from an equilibrium run file",
         cycles(R"({"type": "limit_cycle", "simulation": "spin_elevator.json", "parameter": "rudder", "direction": "decreasing"})"),
         "start.simulation: the simulation cannot be used: "},
        {"limit_cycle start in an unknown parameter",
         cycles(R"({"type": "limit_cycle", "simulation": "spin_elevator.json", "parameter": "flaps", "direction": "decreasing"})"),
         "start.simulation: the simulation cannot be used: "},
        {"limit_cycle start with a run field", cycles(R"({"type": "limit_cycle", "run": "spin_elevator", "near": 1})"),
         "unknown field (allowed: direction, parameter, simulation, type)"},
    };
    expect_rejected_beside_spin_elevator(cases);
}

TEST_CASE("malformed simulation files are rejected with the field named, and nothing is written", "[robustness]") {
    const std::vector<Case> cases = {
        {"equilibrium file given to simulate", run_file(""), "semantic", "kind: \"equilibrium\" files are computed by `f15check run"},
        {"missing duration", "{\"schema\": \"f15check-run/1\", \"name\": \"t\", \"kind\": \"simulation\", " + kGoodStart + "}", "schema", "duration: missing"},
        {"negative duration", sim_file("").replace(sim_file("").find("\"duration\": 1"), 13, "\"duration\": -5"), "schema", "duration: -5 is outside the allowed range [1e-06, 100000]"},
        {"duration a string", sim_file("").replace(sim_file("").find("\"duration\": 1"), 13, "\"duration\": \"1\""), "schema", "duration: must be a number in [1e-06, 100000]"},
        {"output step above the duration", sim_file("\"output_step\": 2"), "semantic", "output_step: 2 is outside the allowed range [0.0001, 1]"},
        {"controls out of order", sim_file("\"controls\": [{\"at\": 2, \"set\": {\"rudder\": 1}}, {\"at\": 1, \"set\": {\"rudder\": 2}}]"), "semantic", "controls[1].at: steps must be in time order"},
        {"unknown control", sim_file("\"controls\": [{\"at\": 0, \"set\": {\"flaps\": 1}}]"), "semantic", "unknown parameter 'flaps'"},
        {"control value a string", sim_file("\"controls\": [{\"at\": 0, \"set\": {\"rudder\": \"full\"}}]"), "schema",
         "controls[0].set.rudder: must be a number in [-30, 30] (schema f15check-run/1 at /controls/0/set/rudder)"},
        {"empty set", sim_file("\"controls\": [{\"at\": 0, \"set\": {}}]"), "schema", "controls[0].set: must be an object of parameter: value"},
        {"control step without time", sim_file("\"controls\": [{\"set\": {\"rudder\": 1}}]"), "schema", "controls[0].at: missing"},
        {"perturbation too short", sim_file("\"perturbation\": [1]"), "schema", "perturbation: must be an array of 8 numbers"},
        {"start equilibrium not bool", replaced(sim_file(""), "0, 0, 8.3]}", "0, 0, 8.3], \"equilibrium\": \"yes\"}"), "schema", "start.equilibrium: must be true or false"},
        {"trim start in a simulation", "{\"schema\": \"f15check-run/1\", \"name\": \"t\", \"kind\": \"simulation\", \"start\": {\"trim\": {}}, \"duration\": 1}", "schema",
         "start.trim: unknown field (allowed: equilibrium, params, state)"},
        {"equilibrium field in a simulation", sim_file("\"parameter\": \"elevator\""), "schema", "parameter: unknown field"},
        {"bad tolerance", sim_file("\"tolerance\": {\"absolute\": 1}"), "schema", "tolerance.absolute: 1 is outside the allowed range [1e-14, 0.01]"},
        {"unknown recovery field", sim_file("\"recovery\": {\"beta\": 1}"), "schema", "recovery.beta: unknown field (allowed: alpha_below_deg, hold_s, yaw_rate_below)"},
        {"extrapolation past alpha 180", sim_file("\"alpha_extrapolation_deg\": 100"), "schema", "alpha_extrapolation_deg: 100 is outside the allowed range [0, 90]"},
        {"start outside the model", sim_file("", R"("start": {"state": [10, 0, 0, 0, 0, 0, 0, 20], "params": [-19.14, 0, 0, 4, 4, 0, 0, 8]})"), "semantic", "start.state[7] (V/1000)"},
        {"a billion output rows", replaced(sim_file("\"output_step\": 1e-4"), "\"duration\": 1", "\"duration\": 1e5"), "semantic",
         "output_step: duration 100000 s / output_step 0.0001 s = 1e+09 output rows; the limit is 1e+06"},
        {"rudder of 1e300", sim_file("\"controls\": [{\"at\": 0, \"set\": {\"rudder\": 1e300}}]"), "schema",
         "controls[0].set.rudder: 1e+300 is outside the allowed range [-30, 30] (the physical range of rudder, deg;"},
        {"thrust beyond the physical range at the start", sim_file("", R"("start": {"state": [72.44, -4.68, 0.612, -0.0875, 1.932, -17.56, -2.59, 0.2329], "params": [-19.14, 0, 0, 4.15, 99, 0, 0, 8.3]})"),
         "schema", "start.params[4]: 99 is outside the allowed range [-5, 30] (the physical range of thrust_right, klbf;"},
    };
    expect_rejected("simulate", cases);
}

TEST_CASE("the same run twice gives bit-identical output files, whatever the thread count", "[robustness][determinism]") {
    // The computation is single-threaded: no std::thread, no OpenMP (not compiled with -fopenmp,
    // so Eigen runs on the calling thread only), and the numerics are deterministic. A rerun must
    // reproduce every byte (the drift check against the pinned baselines relies on it), and the
    // thread-count settings a user may have (OMP_NUM_THREADS, read by OpenMP, and so by Eigen when
    // built with it) must change nothing.
#ifdef _OPENMP
    FAIL("built with OpenMP: the outputs could depend on the thread count");
#endif
    CHECK(Eigen::nbThreads() == 1);
    const fs::path dir = fs::temp_directory_path() / ("f15check_determinism_" + std::to_string(::getpid()));
    const std::string root = F15_SOURCE_DIR;
    const std::vector<std::pair<std::string, std::string>> passes = {
        {"a", "OMP_NUM_THREADS=1"}, {"b", "OMP_NUM_THREADS=1"}, {"c", "OMP_NUM_THREADS=2"}, {"d", "OMP_NUM_THREADS=8"}};
    for (const auto& [pass, env] : passes) {
        CHECK(shell_status("env " + env + " " + F15CHECK_EXE + " run " + root + "/checks/f15/runs/low_alpha_elevator.json --out " +
                           (dir / pass / "run").string() + " 2> /dev/null") == 0);
        CHECK(shell_status("env " + env + " " + F15CHECK_EXE + " simulate " + root + "/checks/f15/simulations/spin_rudder_antispin.json --out " +
                           (dir / pass / "sim").string() + " 2> /dev/null") == 0);
        CHECK(shell_status("env " + env + " " + F15CHECK_EXE + " run " + root + "/checks/f15/runs/curve_spin_hopf_upper_total_thrust.json --out " +
                           (dir / pass / "curve").string() + " 2> /dev/null") == 0);
        CHECK(shell_status("env " + env + " " + F15CHECK_EXE + " run " + root + "/checks/f15/runs/left_spin_cycles.json --out " +
                           (dir / pass / "cycles").string() + " 2> /dev/null") == 0);
    }
    for (const char* f : {"run/branch.json", "run/special_points.json", "run/branch.csv", "sim/history.csv", "sim/events.json",
                          "curve/curve.json", "curve/special_points.json", "curve/curve.csv", "cycles/orbits.json",
                          "cycles/special_points.json", "cycles/orbits.csv"}) {
        INFO(f);
        const std::string a = slurp(dir / "a" / f);
        CHECK(a.size() > 100);
        for (const char* p : {"b", "c", "d"}) {
            INFO("pass " << p);
            CHECK(slurp(dir / p / f) == a);
        }
    }
    fs::remove_all(dir);
}

TEST_CASE("malformed golden files are rejected by their JSON Schema with the field named, and nothing is written", "[robustness]") {
    using nlohmann::json;
    struct Case {
        std::string what, file;
        std::function<void(json&)> edit;
        std::string expected;
    };
    const std::vector<Case> cases = {
        {"claim check with an unknown expectation", "thesis_claims.json", [](json& d) { d["claims"][0]["checks"][0]["expect"] = "maybe"; },
         "claims[0].checks[0].expect: \"maybe\" is not allowed (allowed: reproduced, reproduced-within-tolerance, discrepant) "
         "(schema f15check-thesis-claims/1 at /claims/0/checks/0/expect)"},
        {"claim without its statement", "thesis_claims.json", [](json& d) { d["claims"][2].erase("statement"); }, "claims[2].statement: missing"},
        {"negative tolerance", "thesis_claims.json", [](json& d) { d["claims"][0]["checks"][0]["tolerance"] = -1; },
         "claims[0].checks[0].tolerance: -1 is outside the allowed range [0, inf]"},
        {"claim id not an id", "thesis_claims.json", [](json& d) { d["claims"][1]["id"] = "e2"; }, "claims[1].id: must be a claim id such as E1"},
        {"thesis value a string", "thesis_claims.json", [](json& d) { d["claims"][0]["checks"][0]["thesis"] = "-19.3"; },
         "claims[0].checks[0].thesis: must be a number"},
        {"overlay on an unknown axis", "thesis_claims.json", [](json& d) { d["claims"][0]["checks"][0]["overlay"]["axis"] = "beta"; },
         "claims[0].checks[0].overlay.axis: \"beta\" is not allowed (allowed: parameter, alpha)"},
        {"special point state of 7", "baselines.json", [](json& d) { d["equilibria"]["spin_elevator"]["special_points"][0]["state"].erase(0); },
         "equilibria.spin_elevator.special_points[0].state: must be an array of 8 numbers (schema f15check-baselines/1 at "
         "/equilibria/spin_elevator/special_points/0/state)"},
        {"eigenvalue not a pair", "baselines.json", [](json& d) { d["equilibria"]["spin_elevator"]["special_points"][0]["eigenvalues"][3] = json::array({1}); },
         "equilibria.spin_elevator.special_points[0].eigenvalues[3]: must be [re, im]"},
        {"unknown special point type", "baselines.json", [](json& d) { d["equilibria"]["spin_elevator"]["special_points"][0]["type"] = "PD"; },
         "equilibria.spin_elevator.special_points[0].type: \"PD\" is not allowed (allowed: LP, BP, HB, NS-fit, EP)"},
        {"unknown event type", "baselines.json", [](json& d) { d["simulations"]["spin_rudder_antispin"]["events"][0]["type"] = "crash"; },
         "simulations.spin_rudder_antispin.events[0].type: \"crash\" is not allowed"},
        {"unknown top-level field", "baselines.json", [](json& d) { d["notes"] = "hand edit"; },
         "notes: unknown field (allowed: calibration, curves, cycles, equilibria, model_edit, schema, simulations, trigonometry, written_by)"},
        {"simulations missing", "baselines.json", [](json& d) { d.erase("simulations"); }, "simulations: missing"},
    };
    const fs::path repo = temporary_repository("golden");
    for (const auto& c : cases) {
        INFO(c.what);
        const fs::path file = repo / "golden" / c.file;
        const std::string original = slurp(file);
        json doc = json::parse(original);
        c.edit(doc);
        std::ofstream(file, std::ios::binary | std::ios::trunc) << doc.dump(1);
        const auto before = snapshot(repo);
        const fs::path err = repo.parent_path() / (repo.filename().string() + ".err");
        const int status = shell_status(std::string(F15CHECK_EXE) + " drift --repo " + repo.string() + " > /dev/null 2> " + err.string());
        const std::string e = slurp(err);
        INFO(e);
        CHECK(status == 2);
        CHECK(error_class(e) == "schema");
        CHECK(one_line(e));
        CHECK(e.find((repo / "golden" / c.file).string() + ": " + c.expected) != std::string::npos);
        CHECK(snapshot(repo) == before);
        std::ofstream(file, std::ios::binary | std::ios::trunc) << original;
        fs::remove(err);
    }
    // The unbroken copy passes the schemas (drift itself then runs and finds nothing moved).
    CHECK(shell_status(std::string(F15CHECK_EXE) + " drift --repo " + repo.string() + " > /dev/null 2>&1") == 0);
    fs::remove_all(repo);
}

TEST_CASE("a failed bless leaves the old baselines byte-identical and no temporary file behind", "[robustness][bless]") {
    const fs::path repo = temporary_repository("bless");
    // One run and one simulation are enough to fail or succeed: a bless computes the baselines
    // five times (the model, the 50-digit truth, three literal-noise seeds, the other sine
    // kernel), 90 s for the thesis's 64 runs and simulations on this machine.
    for (const char* d : {"runs", "simulations"})
        for (const auto& e : fs::directory_iterator(repo / "checks/f15" / d))
            if (e.path().filename() != "spin_elevator.json" && e.path().filename() != "spin_rudder_antispin.json") fs::remove(e.path());
    const fs::path baselines = repo / "golden/baselines.json";
    // The old baselines differ from what a bless writes (a changed note), so a bless that wrote
    // anything would show.
    auto old_doc = nlohmann::json::parse(slurp(baselines));
    old_doc["written_by"] = "the old baselines of this test";
    std::ofstream(baselines, std::ios::binary | std::ios::trunc) << old_doc.dump(1) << "\n";
    const auto before = snapshot(repo / "golden");
    const std::string bless = std::string(F15CHECK_EXE) + " bless --repo " + repo.string();
    const fs::path err = repo / "err.txt";

    SECTION("one run fails: nothing is written") {
        // A run whose start does not converge (valid as a file: it fails in the numerics).
        std::ofstream(repo / "checks/f15/runs/zz_broken.json")
            << R"({"schema": "f15check-run/1", "name": "zz_broken", "kind": "equilibrium",
                  "start": {"state": [40, 10, 2, 1, -2, 30, 40, 0.9], "params": [-19.14, 0, 0, 4, 4, 0, 0, 8]},
                  "parameter": "elevator", "range": [-30, 15]})";
        CHECK(shell_status(bless + " > /dev/null 2> " + err.string()) == 2);
        const std::string e = slurp(err);
        INFO(e);
        CHECK(e.find("runs failed, nothing written") != std::string::npos);
        CHECK(e.find("zz_broken: ") != std::string::npos);
        CHECK(e.find("the old baselines are untouched") != std::string::npos);
        CHECK(snapshot(repo / "golden") == before);
    }
    SECTION("the write fails mid-way (file-size limit): the old file stays, the temporary is removed") {
        // ulimit -f (4 KB: the two-run baselines are larger) makes the write of the temporary fail
        // part-way with EFBIG (SIGXFSZ ignored);
        // the file system's permissions cannot do it here, the tests may run as root.
        CHECK(shell_status("trap '' XFSZ; ulimit -f 8; " + bless + " > /dev/null 2> " + err.string()) == 2);
        const std::string e = slurp(err);
        INFO(e);
        CHECK(e.find("write failed") != std::string::npos);
        CHECK(snapshot(repo / "golden") == before);
    }
    SECTION("the claims file is malformed: nothing is written") {
        auto claims = nlohmann::json::parse(slurp(repo / "golden/thesis_claims.json"));
        claims["claims"][0]["checks"][0]["expect"] = "maybe";
        std::ofstream(repo / "golden/thesis_claims.json", std::ios::binary | std::ios::trunc) << claims.dump(1);
        const auto broken = snapshot(repo / "golden");
        CHECK(shell_status(bless + " > /dev/null 2> " + err.string()) == 2);
        CHECK(slurp(err).find("claims[0].checks[0].expect") != std::string::npos);
        CHECK(snapshot(repo / "golden") == broken);
    }
    SECTION("the same bless without the failure does rewrite the file (the check above can fail)") {
        CHECK(shell_status(bless + " > /dev/null 2> " + err.string()) == 0);
        const auto after = snapshot(repo / "golden");
        CHECK(after.size() == before.size());  // no temporary left
        CHECK(after.at("baselines.json") != before.at("baselines.json"));
        CHECK(nlohmann::json::parse(after.at("baselines.json"))["written_by"] != old_doc["written_by"]);
    }
    fs::remove_all(repo);
}
