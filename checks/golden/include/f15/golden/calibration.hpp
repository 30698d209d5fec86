#pragma once
// Drift tolerances calibrated against last-bit noise (issue #20). A perturbation of the model's
// literals by one ulp changes the true answer, so no bit-reproducible kernel can make drift
// quiet under it: each pinned quantity carries a tolerance measured from its sensitivity.
// `f15check bless` computes the baselines of the model as is and under a few last-bit noise
// perturbations (literal noise with fixed seeds, and libmvec's other kernel in a child process),
// and records per pinned quantity the spread seen (`noise_spread`) and its tolerance
// (`tolerances`) = max(the numerics' own floor, kSafetyFactor x the spread); a point whose type
// or existence changed under the noise is marked `fragile` with the reason, a count that
// changed likewise in its run's `fragile`. The 50-digit truth of every pinned LP and HB is added
// (special_point_truth.hpp).
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "f15/golden/thesis_runs.hpp"

namespace f15::golden {

// The calibrated tolerance: kSafetyFactor times the largest spread seen at bless.
inline constexpr double kSafetyFactor = 10.0;
// Bless's literal-noise seeds (the calibration test uses others).
inline const std::vector<unsigned> kBlessNoiseSeeds = {1, 2, 3, 4, 5};

// Every literal of the fits (the variant's literal table), as a double, times 1 + k 2^-52 with k
// in -2..2 drawn from std::mt19937(seed) (k = draw % 5 - 2: the same on every standard library).
ModelEdit literal_noise(unsigned seed);
// Every literal of one coefficient family (generated::kSlotInfo's family, e.g. "CML1") times
// 1 + relative.
ModelEdit family_edit(const std::string& family, double relative);
// The coefficient families of the literal table, in slot order.
std::vector<std::string> coefficient_families();

// `base` with the calibration of every pinned quantity against the baselines computed under each
// noise (label: what the noise was): tolerances, noise spreads and fragile marks, and the
// document's "calibration" (the noise, the factor, the floors).
nlohmann::json calibrate(nlohmann::json base, const std::vector<std::pair<std::string, nlohmann::json>>& noise);

// What `f15check bless` writes: the baselines of the model as is (handed to `check` first, which
// may throw to stop the bless), with the 50-digit truth of the special points, calibrated against
// literal noise with kBlessNoiseSeeds and against what `more_noise` returns once those are done
// (e.g. the baselines a child process computed with libmvec's other kernel meanwhile). seconds,
// if given, receives the time of each part.
nlohmann::json blessed_baselines(const std::function<void(const nlohmann::json&)>& check,
                                 const std::function<std::vector<std::pair<std::string, nlohmann::json>>()>& more_noise,
                                 std::vector<std::pair<std::string, double>>* seconds = nullptr);

// The detection table of the calibration (issue #20): for each coefficient family, an edit of
// relative size `relative` to that family alone; against baselines `pinned` (with their
// calibrated tolerances), per quantity kind: how many pinned quantities are sensitive (their
// independent change, edited run minus unedited run, exceeds their tolerance), how many of those
// drift reports, and how many drift reports that are not sensitive. `unedited`: the baselines of
// the unedited model computed here (compute_baselines with the same sections).
// {"relative_edit": r, "families": [{"family": F, "kinds": {KIND: {"sensitive": n, "detected": m,
// "false_alarms": k}}, "moves": total}], "kinds": [...]}
nlohmann::json detection_table(const nlohmann::json& pinned, const nlohmann::json& unedited, double relative,
                               const std::vector<std::string>& families, const nlohmann::json& claims);

}  // namespace f15::golden
