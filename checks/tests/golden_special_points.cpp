// Special points of the thesis's equilibrium runs that a wrong test function once mislabelled
// (label `golden`): Hopf points are Hopf points, and NS-fit is used only at a named breakpoint.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "f15/golden/thesis_runs.hpp"

namespace {

using f15::engine::PointType;

struct ExpectedHopf {
    const char* run;
    double parameter, frequency;  // from an independent computation of the same model (issue #21)
};

}  // namespace

TEST_CASE("the spin's Hopf points beside a stable pair of nearly equal frequency are HB", "[golden][hopf]") {
    // Both were reported as NS-fit (2.558 and -1.223) when the locate followed the pair nearest
    // the mean of the step ends' frequencies onto a stable pair at 3.039 rad/s. The independent
    // values carry three decimals: agreement to 2e-3 in the parameter and frequency.
    for (const ExpectedHopf& e : {ExpectedHopf{"spin_thrust_right", 2.592, 3.016},
                                  ExpectedHopf{"spin_yaw_vector_8p3", -1.172, 3.029}}) {
        INFO(e.run);
        const auto& r = f15::golden::thesis_run(e.run);
        int found = 0;
        for (const auto& b : r.branches)
            for (const auto& sp : b.branch.special) {
                if (sp.type != PointType::HB || std::abs(sp.lambda - e.parameter) > 2e-3) continue;
                ++found;
                CHECK(sp.frequency == Approx(e.frequency).margin(2e-3));
            }
        CHECK(found >= 1);
    }
}

TEST_CASE("no run has an NS-fit point without a named breakpoint, nor an unexplained change of stability",
          "[golden][hopf]") {
    for (const auto& name : f15::golden::thesis_run_names()) {
        INFO(name);
        const auto& r = f15::golden::thesis_run(name);
        for (const auto& b : r.branches) {
            INFO(b.origin);
            for (const auto& w : b.branch.warnings) FAIL_CHECK(w);
            for (const auto& sp : b.branch.special) {
                if (sp.type != PointType::NS_fit) continue;
                INFO(sp.note);
                // describe_breakpoint names the variable, its value and the fit: "alpha = 45 deg (CFYP)".
                CHECK(sp.note.find("stability changes across ") == 0);
                CHECK(sp.note.find(" deg (") != std::string::npos);
                CHECK(sp.eigenvalues_before.size() == 8);
                CHECK(sp.eigenvalues_after.size() == 8);
            }
        }
    }
}
