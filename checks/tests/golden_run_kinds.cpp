// The run-kind registry (f15/golden/run_kinds.hpp): every kind the run-file schema allows is
// registered once, and the thesis's runs computed on two threads give the bits of one thread, as
// do model edits studied as jobs on two threads (each job with its own edit: the report's variants
// and transcription sensitivity).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <cstdio>
#include <map>
#include <mutex>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unistd.h>

#include "f15/golden/baselines.hpp"
#include "f15/golden/run_kinds.hpp"
#include "f15/golden/scorecard.hpp"
#include "f15/golden/thesis_runs.hpp"

namespace fs = std::filesystem;

namespace {

// Every file under dir, by relative path, with its bytes.
std::map<std::string, std::string> tree(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) {
            std::ifstream in(e.path(), std::ios::binary);
            std::ostringstream s;
            s << in.rdbuf();
            files[fs::relative(e.path(), dir).string()] = s.str();
        }
    return files;
}

// Every thesis run computed on `threads` threads, its outputs written under dir; the baselines.
std::string compute_and_write(int threads, const fs::path& dir) {
    f15::golden::clear_thesis_results();  // every run computed afresh
    f15::golden::compute_thesis_runs(threads);
    for (const auto* kind : f15::golden::run_kinds())
        for (const auto& name : f15::golden::thesis_names(*kind)) kind->write(name, dir / kind->outputs() / name);
    return f15::golden::compute_baselines().dump();
}

}  // namespace

TEST_CASE("every kind the run-file schema allows is registered once, with its own section and folders", "[golden]") {
    std::ifstream in(std::string(F15_SOURCE_DIR) + "/checks/f15/schema/run.schema.json");
    const auto schema = nlohmann::json::parse(in);
    std::set<std::string> in_schema;
    for (const auto& [name, def] : schema.at("definitions").items())
        if (def.contains("properties") && def["properties"].contains("kind") && def["properties"]["kind"].contains("const"))
            in_schema.insert(def["properties"]["kind"]["const"].get<std::string>());
    std::set<std::string> registered, sections, outputs;
    for (const auto* k : f15::golden::run_kinds()) {
        CHECK(registered.insert(k->name()).second);
        CHECK(sections.insert(k->section()).second);
        CHECK(outputs.insert(k->outputs()).second);
        CHECK((k->subcommand() == "run" || k->subcommand() == "simulate"));
        CHECK(&f15::golden::run_kind(k->name()) == k);
        CHECK_FALSE(f15::golden::thesis_names(*k).empty());
    }
    CHECK(registered == in_schema);
    CHECK_THROWS_WITH(f15::golden::run_kind_of(nlohmann::json::parse(R"({"schema": "f15check-run/1", "name": "t", "kind": "orbits"})"), "t.json"),
                      Catch::Contains("t.json: kind: \"orbits\" is not supported (allowed: equilibrium, periodic, two_parameter, simulation)"));
}

TEST_CASE("the thesis's runs computed on two threads give the outputs and baselines of one thread, bit for bit", "[golden]") {
    const fs::path root = fs::temp_directory_path() / ("f15_parallel_runs_" + std::to_string(::getpid()));
    fs::remove_all(root);
    const std::string one = compute_and_write(1, root / "one");
    const std::string two = compute_and_write(2, root / "two");
    const auto a = tree(root / "one"), b = tree(root / "two");
    fs::remove_all(root);
    CHECK(one == two);
    REQUIRE(a.size() == b.size());
    std::size_t differ = 0;
    for (const auto& [path, bytes] : a) {
        const auto it = b.find(path);
        if (it == b.end() || it->second != bytes) {
            ++differ;
            UNSCOPED_INFO("differs: " << path);
        }
    }
    CHECK(differ == 0);
    CHECK(a.size() > 100);  // every kind wrote its files
}

namespace {

// The bits of a double, for comparisons that NaN and -0 cannot fool.
std::string bits(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%a", x);
    return buf;
}

const nlohmann::json& claims() {
    static const nlohmann::json c = f15::golden::load_claims();
    return c;
}

// Under the calling thread's edit: the equilibria, curves and simulations (their baselines) and
// every claim check measured on them, as text.
std::string study() {
    std::string s = f15::golden::compute_baselines({"equilibrium", "two_parameter", "simulation"}).dump();
    for (const auto& c : f15::golden::evaluate_claims(claims(), /*tolerate_failures=*/true, /*skip_cycle_families=*/true))
        for (const auto& k : c.checks) s += "\n" + k.measure + " " + bits(k.measured) + " " + k.status;
    return s;
}

// Each edit's study as one job of run_jobs on `threads` threads, every run computed afresh.
std::vector<std::string> studies(int threads, const std::vector<std::pair<f15::golden::ModelEdit, std::string>>& edits) {
    f15::golden::clear_thesis_results();
    claims();  // read here, not in a job
    std::vector<std::string> out(edits.size());
    std::vector<int> jobs_inside(edits.size(), 0);
    f15::golden::run_jobs(threads, edits.size(), [&](std::size_t i) {
        const f15::golden::ScopedModelEdit edit(edits[i].first, edits[i].second);
        jobs_inside[i] = f15::golden::default_jobs();
        out[i] = study();
    });
    // What a job computes stays on its thread (Catch's assertions are checked here, on the test's).
    CHECK(jobs_inside == std::vector<int>(edits.size(), 1));
    return out;
}

}  // namespace

TEST_CASE("model edits studied as jobs on two threads, each with its own edit, give the bits of one thread", "[golden]") {
    using f15::model::ModelVariant;
    // The runs as written and rejected candidates (transcription sensitivity), and the same
    // candidate twice: its second job reads nothing of the first's.
    const std::vector<std::pair<f15::golden::ModelEdit, std::string>> edits = {
        {{}, ""},
        {[](ModelVariant& v) { v.use_candidate("A-27", "seed"); }, "A-27:seed"},
        {[](ModelVariant& v) { v.use_candidate("A-22", "D"); }, "A-22:D"},
        {[](ModelVariant& v) { v.use_candidate("A-27", "seed"); }, "A-27:seed"},
    };
    const auto one = studies(1, edits);
    const auto two = studies(2, edits);
    REQUIRE(one.size() == two.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
        INFO("edit " << i << " (" << edits[i].second << ")");
        CHECK(one[i] == two[i]);
    }
    // Each edit took effect (a cache shared between edits would give the first's results).
    CHECK(one[1] != one[0]);
    CHECK(one[2] != one[0]);
    CHECK(one[2] != one[1]);
    CHECK(one[3] == one[1]);
    // The caller's edit is the runs as written again.
    CHECK(f15::golden::model_edit_label().empty());
    CHECK_FALSE(f15::golden::model_edit());
    // The threads compute_thesis_runs starts take the caller's edit (as drift --candidate's do).
    const f15::golden::ScopedModelEdit edit(edits[1].first, edits[1].second);
    f15::golden::compute_thesis_runs(2, {"equilibrium", "two_parameter", "simulation"});
    CHECK(study() == one[1]);
}

TEST_CASE("run_jobs: needs first, every job once, the lowest-numbered job's exception rethrown after all ended", "[golden]") {
    for (const int threads : {1, 2, 3}) {
        std::mutex m;
        std::vector<std::size_t> order;
        std::vector<int> runs(6, 0);
        // Job 0 needs 4 and 5; job 2 needs 0.
        const std::vector<std::vector<std::size_t>> needs = {{4, 5}, {}, {0}};
        CHECK_THROWS_WITH(f15::golden::run_jobs(threads, runs.size(), [&](std::size_t i) {
            {
                std::lock_guard<std::mutex> lock(m);
                order.push_back(i);
                ++runs[i];
            }
            if (i == 3 || i == 1) throw std::runtime_error("job " + std::to_string(i));
        }, needs), "job 1");
        CHECK(runs == std::vector<int>(6, 1));
        auto at = [&](std::size_t i) { return std::find(order.begin(), order.end(), i) - order.begin(); };
        CHECK(at(4) < at(0));
        CHECK(at(5) < at(0));
        CHECK(at(0) < at(2));
    }
    CHECK(f15::golden::default_jobs() >= 1);
}
