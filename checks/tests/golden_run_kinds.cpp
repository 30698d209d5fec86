// The run-kind registry (f15/golden/run_kinds.hpp): every kind the run-file schema allows is
// registered once, and the thesis's runs computed on two threads give the bits of one thread.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unistd.h>

#include "f15/golden/baselines.hpp"
#include "f15/golden/run_kinds.hpp"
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
    f15::golden::set_model_edit({}, "");  // clears every cache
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
