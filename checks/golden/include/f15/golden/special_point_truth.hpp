#pragma once
// A machine-independent truth for the pinned special points (issue #20): each LP and HB of an
// equilibrium run is refined by Newton on its defining system in 50-digit arithmetic
// (boost::multiprecision::cpp_bin_float_50) with the reference form, the derivatives in the same
// precision (see special_point_truth.cpp), and the baselines keep that value with the double
// pipeline's measured error against it.
#include <array>
#include <nlohmann/json.hpp>
#include <string>

namespace f15::aircraft {
struct RunResult;
}
namespace f15::engine {
struct SpecialPoint;
}

namespace f15::golden {

struct SpecialPointTruth {
    std::string skipped;  // why the point has no truth ("" when it has one)
    double parameter = 0.0, frequency = 0.0;  // frequency: HB only
    double parameter_low = 0.0;  // the truth's parameter - parameter (its digits beyond double)
    std::array<double, 8> state{};
    // The double pipeline's error against it: |parameter|, max |state_k| / (1 + |truth_k|),
    // |frequency| / (1 + truth).
    double parameter_error = 0.0, state_error = 0.0, frequency_error = 0.0;
    double last_correction = 0.0;  // the last Newton correction (max norm, relative to 1 + |x|)
    int iterations = 0;
};

// relative_step: the central-difference step of the Jacobian, relative to max(1, |x|).
SpecialPointTruth special_point_truth(const aircraft::RunResult& run, const engine::SpecialPoint& point,
                                      double relative_step = 1e-13);

// Adds "truth" ({parameter, state, frequency, error: {parameter, state, frequency}, iterations})
// or "truth_skipped" (the reason) to every LP, HB and BP of every equilibrium run of `baselines`
// (the runs of the model as is, from thesis_run's cache).
void add_special_point_truth(nlohmann::json& baselines);

}  // namespace f15::golden
