#pragma once
// The transcription-sensitivity study: each numeric rejected candidate of the spec's ambiguity
// table put into the model alone, and what it does to the claims' checks.
//
// A candidate changes the model only on a region (model/edit_region.hpp: some alpha intervals,
// perhaps one pitch-damping fit). The model as written is measured first, recording for every
// measurement the hull of the points its computation evaluated the model at (the runs it reads
// included: model/evaluation_record.hpp). A measurement whose record misses a candidate's region
// evaluated the edited model to the as-written bits at every point, so under the candidate it
// is the same computation with the same value: that value is taken, not computed again. The rows
// are those of measuring everything again, bit for bit (checks/tests: drift_sensitivity.cpp).
#include <cstddef>
#include <exception>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "f15/golden/scorecard.hpp"
#include "f15/model/edit_region.hpp"
#include "f15/model/evaluation_record.hpp"

namespace f15::golden {

// One row of the transcription-sensitivity table: a rejected candidate of an ambiguous literal
// put in, and what it does to the claims' checks.
struct SensitivityRow {
    std::string ambiguity, source, text;
    int checks_moved = 0;                       // checks whose measured value changed beyond 1e-6 relative
    double largest_move_over_tolerance = 0.0;   // max |change| / tolerance over the checks
    std::string largest_move_check;
    std::vector<std::string> status_changes;    // "E4.stable_spin_upper: discrepant -> reproduced"
};
// One row per candidate, in the ambiguity table's order, each candidate alone on the model as
// written (whatever edit is in force on the calling thread). The candidates are independent jobs
// on default_jobs() threads (run_kinds.hpp: run_jobs), each on one thread with its own model
// edit, so the rows are those of a one-thread computation, bit for bit.
std::vector<SensitivityRow> transcription_sensitivity();

// The same study as jobs, to run beside other work (the report): job(i) for every i below jobs(),
// each on one thread alone (run_jobs), once the jobs needs(i) are done; then rows(), which
// rethrows the error of the lowest-numbered job that failed.
class TranscriptionSensitivity {
public:
    // reuse: take from the model as written what a candidate cannot change (above); false:
    // measure everything under every candidate (the test of the reuse).
    explicit TranscriptionSensitivity(bool reuse = true);  // reads golden/thesis_claims.json
    std::size_t jobs() const { return measured_.size(); }
    // Job 0 measures the model as written; every other job reads its records.
    std::vector<std::size_t> needs(std::size_t i) const;
    void job(std::size_t i);
    std::vector<SensitivityRow> rows() const;

    // After the jobs: the measured values, the model as written first, then each candidate's (in
    // the table's order).
    const std::vector<std::vector<ClaimResult>>& measured() const { return measured_; }
    // Per candidate (the table's order): its region, and how many measurements were computed
    // again and how many taken from the model as written.
    struct Reuse {
        model::EditRegion region;
        int computed = 0, taken = 0;
    };
    const std::vector<Reuse>& reuse() const { return reuse_; }

private:
    double measure(std::size_t candidate, const std::string& name, const std::function<double()>& compute);

    bool reuse_enabled_;
    nlohmann::json claims_;
    std::vector<std::pair<std::string, std::string>> keys_;  // (ambiguity, source), in the table's order
    std::map<std::pair<std::string, std::string>, std::string> texts_;
    std::vector<std::vector<ClaimResult>> measured_;  // the model as written, then each candidate
    std::vector<std::exception_ptr> errors_;
    // The model as written's measurements: each value and what computing it evaluated.
    struct Recorded {
        double value;
        model::EvaluationRecord evaluations;
    };
    std::map<std::string, Recorded> as_written_;
    std::vector<Reuse> reuse_;
    // Job k + 1 computes candidate order_[k]: those with the most to compute again first, so that
    // the last jobs on a pool's threads are short (set by job 0).
    std::vector<std::size_t> order_;
};

}  // namespace f15::golden
