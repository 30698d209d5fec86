#include "f15/golden/transcription_sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "f15/golden/run_kinds.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "f15/model/generated_slots.hpp"

namespace f15::golden {

TranscriptionSensitivity::TranscriptionSensitivity(bool reuse) : reuse_enabled_(reuse), claims_(load_claims()) {
    // The candidates, one row per (ambiguity, source); a candidate may replace several literals.
    for (const auto& c : model::generated::kLiteralCandidates) {
        const auto key = std::make_pair(std::string(c.ambiguity), std::string(c.source));
        if (!texts_.count(key)) keys_.push_back(key);
        texts_[key] += (texts_[key].empty() ? "" : ", ") + std::string(c.text);
    }
    keys_.push_back({"A-22", "D"});
    texts_[{"A-22", "D"}] = "-0.0872665";
    measured_.resize(keys_.size() + 1);
    errors_.resize(measured_.size());
    for (const auto& key : keys_) reuse_.push_back({model::candidate_region(key.first, key.second), 0, 0});
    order_.resize(keys_.size());
    std::iota(order_.begin(), order_.end(), std::size_t{0});
}

std::vector<std::size_t> TranscriptionSensitivity::needs(std::size_t i) const {
    return i == 0 ? std::vector<std::size_t>{} : std::vector<std::size_t>{0};
}

// Under the model as written (candidate == keys_.size()): measured and recorded. Under a
// candidate: the as-written value where its computation evaluated nothing in the region.
double TranscriptionSensitivity::measure(std::size_t candidate, const std::string& name, const std::function<double()>& compute) {
    if (candidate == keys_.size()) {
        const model::ScopedEvaluationRecord record;
        const double v = compute();
        as_written_.try_emplace(name, Recorded{v, record.record()});
        return v;
    }
    Reuse& r = reuse_[candidate];
    const auto it = as_written_.find(name);
    if (reuse_enabled_ && it != as_written_.end() && !model::may_differ(r.region, it->second.evaluations)) {
        ++r.taken;
        return it->second.value;
    }
    ++r.computed;
    return compute();
}

// Job 0: the model as written; job k + 1: candidate order_[k], each with its own edit.
void TranscriptionSensitivity::job(std::size_t i) {
    const std::size_t slot = i == 0 ? 0 : order_.at(i - 1) + 1;
    try {
        if (i == 0) {
            const ScopedModelEdit as_written({}, "");
            measured_[0] = evaluate_claims(claims_, false, /*skip_cycle_families=*/true,
                                           [this](const std::string& n, const std::function<double()>& c) { return measure(keys_.size(), n, c); });
            // The candidates with the most measurements to compute again first.
            std::vector<int> again(keys_.size(), 0);
            for (std::size_t k = 0; k < keys_.size(); ++k)
                for (const auto& [name, rec] : as_written_) again[k] += model::may_differ(reuse_[k].region, rec.evaluations);
            std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return again[a] > again[b]; });
            return;
        }
        const std::size_t k = slot - 1;
        const auto& key = keys_.at(k);
        // With its region, the thesis runs it cannot change are taken as written too (thesis_runs.hpp).
        const ScopedModelEdit edit([key](model::ModelVariant& v) { v.use_candidate(key.first, key.second); }, key.first + ":" + key.second,
                                   reuse_enabled_ ? std::make_shared<const model::EditRegion>(reuse_[k].region) : nullptr);
        measured_[slot] = evaluate_claims(claims_, /*tolerate_failures=*/true, /*skip_cycle_families=*/true,
                                          [this, k](const std::string& n, const std::function<double()>& c) { return measure(k, n, c); });
    } catch (...) {
        errors_.at(slot) = std::current_exception();
    }
}

std::vector<SensitivityRow> TranscriptionSensitivity::rows() const {
    for (const auto& e : errors_)
        if (e) std::rethrow_exception(e);
    const auto& base = measured_[0];
    std::vector<SensitivityRow> rows;
    for (std::size_t k = 0; k < keys_.size(); ++k) {
        const auto& key = keys_[k];
        const auto& moved = measured_[k + 1];
        SensitivityRow row{key.first, key.second, texts_.at(key), 0, 0.0, "", {}};
        for (std::size_t i = 0; i < base.size(); ++i)
            for (std::size_t j = 0; j < base[i].checks.size(); ++j) {
                const auto& a = base[i].checks[j];
                const auto& b = moved[i].checks[j];
                const double d = std::abs(a.measured - b.measured);
                const bool nan_change = std::isnan(a.measured) != std::isnan(b.measured);
                if (nan_change || d > 1e-6 * (1.0 + std::abs(a.measured))) {
                    ++row.checks_moved;
                    const double r = nan_change ? INFINITY : (a.tolerance > 0 ? d / a.tolerance : INFINITY);
                    if (r > row.largest_move_over_tolerance) {
                        row.largest_move_over_tolerance = r;
                        row.largest_move_check = a.measure;
                    }
                }
                if (a.status != b.status) row.status_changes.push_back(a.measure + ": " + a.status + " -> " + b.status);
            }
        rows.push_back(std::move(row));
    }
    return rows;
}

std::vector<SensitivityRow> transcription_sensitivity() {
    TranscriptionSensitivity study;
    std::vector<std::vector<std::size_t>> needs;
    for (std::size_t i = 0; i < study.jobs(); ++i) needs.push_back(study.needs(i));
    run_jobs(default_jobs(), study.jobs(), [&](std::size_t i) { study.job(i); }, needs);
    return study.rows();
}

}  // namespace f15::golden
