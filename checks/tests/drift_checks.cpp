// Drift against the pinned baselines (label `drift`): the unchanged model reproduces
// golden/baselines.json exactly (the suite is deterministic); a model edit moves what it should
// and nothing else.
#include <catch2/catch.hpp>
#include <iostream>
#include <set>

#include "f15/golden/baselines.hpp"
#include "f15/golden/scorecard.hpp"
#include "f15/golden/thesis_runs.hpp"

namespace {

std::set<std::string> runs_moved(const std::vector<f15::golden::DriftItem>& items) {
    std::set<std::string> runs;
    for (const auto& d : items) runs.insert(d.what.substr(0, d.what.find(':')));
    return runs;
}

}  // namespace

TEST_CASE("the unchanged model has no drift against golden/baselines.json", "[drift]") {
    f15::golden::set_model_edit({}, "");
    const auto baselines = f15::golden::load_baselines();
    const auto items = f15::golden::compare_baselines(baselines, f15::golden::compute_baselines(), f15::golden::load_claims());
    for (const auto& d : items) std::cout << "[drift] moved: " << d.what << " " << d.old_value << " -> " << d.new_value << " " << d.note << "\n";
    // Exact reproduction is a property of one sine and cosine kernel: on a machine with another
    // (a CPU without AVX2 gets libmvec's SSE4 kernel) last-bit differences move some pinned
    // quantities (38 when this machine was made to use the SSE4 kernel), which says nothing of a
    // model edit. There the moves are printed and the test is reported as skipped (CTest's
    // SKIP_REGULAR_EXPRESSION on the line below, checks/tests/CMakeLists.txt), never as passed.
    const std::string mismatch = f15::golden::trigonometry_mismatch(baselines);
    if (!mismatch.empty()) {
        std::cout << "[drift] exact reproduction SKIPPED (not comparable here): " << mismatch << "\n";
        return;
    }
    CHECK(items.empty());
}

TEST_CASE("the Cn-delta-r correction moves the rudder runs and nothing else", "[drift]") {
    // CNDRD multiplies the rudder deflection: every run and simulation with the rudder at 0 must
    // stay bit for bit; the rudder sweeps and the rudder recoveries must move (claim M1).
    f15::golden::set_model_edit([](f15::model::ModelVariant& v) { v.cndr_corrected = true; }, "cndr_corrected");
    const auto items = f15::golden::compare_baselines(f15::golden::load_baselines(), f15::golden::compute_baselines(),
                                                      f15::golden::load_claims());
    f15::golden::set_model_edit({}, "");
    const auto moved = runs_moved(items);
    for (const auto& r : moved) std::cout << "[drift] cndr_corrected moves " << r << "\n";
    CHECK(moved == std::set<std::string>{"spin_rudder", "spin_rudder_old_cmq", "spin_rudder_full_elevator", "spin_rudder_full_elevator_old_cmq",
                                         "spin_rudder_antispin", "spin_rudder_prospin"});
}

TEST_CASE("a literal's rejected candidate moves the claims it should", "[drift]") {
    // A-27 (CMLR piece 1, RAL^4: the seed's -15.8 for -45.8) changes the rolling moment due to yaw
    // rate below 45 deg, so the low-alpha branch and its wing-rock Hopf point move.
    f15::golden::set_model_edit([](f15::model::ModelVariant& v) { v.use_candidate("A-27", "seed"); }, "A-27:seed");
    const auto items = f15::golden::compare_baselines(f15::golden::load_baselines(), f15::golden::compute_baselines(),
                                                      f15::golden::load_claims());
    f15::golden::set_model_edit({}, "");
    CHECK(runs_moved(items).count("low_alpha_elevator") == 1);
    bool touches_e1 = false;
    for (const auto& d : items)
        for (const auto& c : d.claims) touches_e1 = touches_e1 || c == "E1";
    CHECK(touches_e1);
}
