// The calibration of drift (label `drift`, issue #20; the test is the product's specification):
// under last-bit noise drift reports 0 moves (literal noise with seeds other than bless's here,
// libmvec's other kernel in its own process below, the other compiler in CI's clang build), and
// an edit of substance to one coefficient family moves exactly the pinned quantities whose
// sensitivity exceeds their tolerance. The detection table is printed and written to
// drift_calibration.json in the build tree (golden::detection_table returns it).
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "f15/aircraft/equilibrium_run.hpp"
#include "f15/golden/baselines.hpp"
#include "f15/golden/calibration.hpp"
#include "f15/golden/scorecard.hpp"
#include "f15/golden/special_point_truth.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "f15/model/fast_model.hpp"

namespace {

using nlohmann::json;

void print(const std::string& what, const f15::golden::DriftComparison& c) {
    std::cout << "[calibration] " << what << ": " << c.moves.size() << " moves, " << c.fragile.size() << " fragile items\n";
    for (const auto& d : c.moves)
        std::cout << "[calibration]   moved " << d.what << ": " << d.old_value << " -> " << d.new_value << " (tolerance " << d.tolerance
                  << ") " << d.note << "\n";
    for (const auto& d : c.fragile) std::cout << "[calibration]   fragile " << d.what << ": " << d.note << " (" << d.fragile_reason << ")\n";
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE("last-bit literal noise with seeds other than bless's moves nothing", "[drift][calibration]") {
    const json pinned = f15::golden::load_baselines();
    const json claims = f15::golden::load_claims();
    REQUIRE(pinned.contains("calibration"));
    for (const unsigned seed : {11u, 12u}) {
        for (const unsigned s : f15::golden::kBlessNoiseSeeds) REQUIRE(seed != s);
        const auto t0 = std::chrono::steady_clock::now();
        // Labelled "" (no model edit): the 50-digit truth is compared too.
        f15::golden::set_model_edit(f15::golden::literal_noise(seed), "");
        const auto c = f15::golden::compare_with_baselines(pinned, f15::golden::compute_baselines(), claims);
        print("literal noise seed " + std::to_string(seed) + " (" + std::to_string(seconds_since(t0)) + " s)", c);
        CHECK(c.moves.empty());
    }
    f15::golden::set_model_edit({}, "");
}

// Run by CTest with F15_TRIGONOMETRY=sse4 (checks/tests/CMakeLists.txt): the kernel is chosen
// once per process, so this case is hidden from the ordinary discovery.
TEST_CASE("libmvec's other kernel (SSE4) moves nothing", "[.][sse4]") {
    if (f15::model::trigonometry_kernel() != "libmvec SSE4") {
        std::cout << "[calibration] SSE4 kernel SKIPPED: this process runs '" << f15::model::trigonometry_kernel() << "'\n";
        return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    f15::golden::set_model_edit({}, "");
    const auto c = f15::golden::compare_with_baselines(f15::golden::load_baselines(), f15::golden::compute_baselines(),
                                                       f15::golden::load_claims());
    print("libmvec SSE4 kernel (" + std::to_string(seconds_since(t0)) + " s)", c);
    CHECK(c.moves.empty());
}

TEST_CASE("an edit of substance to each coefficient family moves exactly what is sensitive to it", "[drift][calibration]") {
    // Each family's literals times 1 + 1e-3 alone. The sensitivity of every pinned quantity is the
    // independent difference of two runs computed here (the edited minus the unedited), each
    // quantity against its pinned tolerance; drift (compare_with_baselines against the pinned
    // file) must report every quantity whose sensitivity exceeds its tolerance, and nothing else.
    // Equilibria, two-parameter curves and simulations (the cycle families, the same rule on
    // other fields, would cost about 26 x 5 s).
    const auto t0 = std::chrono::steady_clock::now();
    const json pinned = f15::golden::load_baselines();
    const json claims = f15::golden::load_claims();
    f15::golden::set_model_edit({}, "");
    json unedited = json::object();
    unedited["equilibria"] = json::object();
    unedited["curves"] = json::object();
    unedited["simulations"] = json::object();
    for (const auto& name : f15::golden::thesis_simulation_names())
        unedited["simulations"][name] = f15::golden::simulation_baseline(f15::golden::thesis_simulation(name));
    for (const auto& name : f15::golden::thesis_run_names())
        unedited["equilibria"][name] = f15::golden::equilibrium_baseline(f15::golden::thesis_run(name));
    for (const auto& name : f15::golden::thesis_curve_names())
        unedited["curves"][name] = f15::golden::curve_baseline(f15::golden::thesis_curve(name));
    const json table = f15::golden::detection_table(pinned, unedited, 1e-3, f15::golden::coefficient_families(), claims);
    // The table: family x quantity kind, "sensitive/reported".
    std::vector<std::string> kinds = table["kinds"];
    std::printf("[calibration] detection table (edit 1e-3 of one family; sensitive/reported per kind):\n%-10s", "family");
    for (const auto& k : kinds) std::printf(" %12s", k.c_str());
    std::printf("\n");
    for (const auto& row : table["families"]) {
        std::printf("%-10s", row["family"].get<std::string>().c_str());
        for (const auto& k : kinds) {
            if (!row["kinds"].contains(k)) {
                std::printf(" %12s", "0/0");
                continue;
            }
            const auto& cell = row["kinds"][k];
            std::printf(" %12s", (std::to_string(cell["sensitive"].get<int>()) + "/" + std::to_string(cell["reported"].get<int>())).c_str());
        }
        std::printf("\n");
    }
    std::fflush(stdout);
    std::ofstream(F15_DRIFT_CALIBRATION_JSON) << table.dump(1) << "\n";
    std::cout << "[calibration] detection table written to " << F15_DRIFT_CALIBRATION_JSON << " (" << seconds_since(t0) << " s)\n";
    for (const auto& row : table["families"])
        for (const auto& [k, cell] : row["kinds"].items()) {
            INFO(row["family"].get<std::string>() << " " << k);
            CHECK(cell["sensitive"] == cell["reported"]);
        }
    // The families whose 1e-3 edit moves no pinned quantity beyond its tolerance (as measured:
    // the side force from aileron and from thrust vectoring, small terms where the runs use those
    // controls at all): named, and pinned.
    std::vector<std::string> silent;
    for (const auto& row : table["families"])
        if (row["moves"].get<int>() == 0) silent.push_back(row["family"]);
    for (const auto& f : silent) std::cout << "[calibration] an edit of " << f << " moves nothing pinned\n";
    CHECK(silent == std::vector<std::string>{"CYDAD", "CYDTD"});
}

TEST_CASE("the 50-digit truth is good to 25 digits and the double pipeline's error is small", "[drift][calibration]") {
    // Two points refined with two difference steps (1e-13 and 1e-14): the truths agree to < 1e-24;
    // and every pinned truth's error is within the double pipeline's tolerance.
    f15::golden::set_model_edit({}, "");
    const auto& run = f15::golden::thesis_run("spin_elevator");
    int checked = 0;
    for (const auto& b : run.branches)
        for (const auto& sp : b.branch.special) {
            if (checked >= 2 || (sp.type != f15::engine::PointType::HB && sp.type != f15::engine::PointType::LP)) continue;
            const auto a = f15::golden::special_point_truth(run, sp, 1e-13);
            const auto c = f15::golden::special_point_truth(run, sp, 1e-14);
            REQUIRE(a.skipped.empty());
            REQUIRE(c.skipped.empty());
            const double d = std::abs((a.parameter - c.parameter) + (a.parameter_low - c.parameter_low));
            std::cout << "[calibration] truth of spin_elevator " << f15::engine::to_string(sp.type) << " at " << a.parameter
                      << ": steps 1e-13 and 1e-14 agree to " << d << ", double error " << a.parameter_error << "\n";
            CHECK(d <= 1e-24 * (1 + std::abs(a.parameter)));
            ++checked;
        }
    CHECK(checked == 2);
    const json pinned = f15::golden::load_baselines();
    int truths = 0;
    for (const auto& [name, r] : pinned["equilibria"].items())
        for (const auto& p : r.value("special_points", json::array()))
            if (p.contains("truth")) {
                ++truths;
                INFO(name << " " << p["type"] << " at " << p["parameter"]);
                CHECK(p["truth"]["error"]["parameter"].get<double>() <= f15::golden::floor_tolerance("equilibria", "parameter"));
            }
    CHECK(truths > 150);
}
