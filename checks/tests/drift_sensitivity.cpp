// The transcription sensitivity's reuse (f15/golden/transcription_sensitivity.hpp): taking from
// the model as written every measurement a candidate cannot change gives the rows, and every
// measured value, of measuring everything again under every candidate; and the thesis runs'
// cache keeps what each run evaluated the model at.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>

#include "f15/golden/run_kinds.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "f15/golden/transcription_sensitivity.hpp"
#include "f15/model/evaluation_record.hpp"
#include "f15/model/variant.hpp"

using namespace f15;

namespace {

void run(golden::TranscriptionSensitivity& study) {
    std::vector<std::vector<std::size_t>> needs;
    for (std::size_t i = 0; i < study.jobs(); ++i) needs.push_back(study.needs(i));
    golden::run_jobs(golden::default_jobs(), study.jobs(), [&](std::size_t i) { study.job(i); }, needs);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

}  // namespace

TEST_CASE("a thesis run's cached result counts the evaluations that computed it", "[drift]") {
    model::EvaluationRecord first, again;
    {
        const model::ScopedEvaluationRecord r;
        golden::thesis_run("low_alpha_elevator");
        first = r.record();
    }
    {
        const model::ScopedEvaluationRecord r;
        golden::thesis_run("low_alpha_elevator");  // from the cache: the same record
        again = r.record();
    }
    REQUIRE_FALSE(first.empty());
    const int fit = static_cast<int>(model::PitchDampingFit::mcdonnell_new);
    CHECK(first.alpha_lo[fit] == again.alpha_lo[fit]);
    CHECK(first.alpha_hi[fit] == again.alpha_hi[fit]);
    CHECK(first.alpha_sum[fit] == again.alpha_sum[fit]);
    CHECK_FALSE(first.evaluated(static_cast<int>(model::PitchDampingFit::baumann_old)));
    // Every point of the run was an evaluation.
    for (const auto& p : golden::all_points(golden::thesis_run("low_alpha_elevator"))) {
        CHECK(p.u[model::kAlphaDeg] >= first.alpha_lo[fit]);
        CHECK(p.u[model::kAlphaDeg] <= first.alpha_hi[fit]);
    }
}

TEST_CASE("an edit that changes nothing a run reads takes the run as written", "[drift]") {
    const auto& old_written = golden::thesis_run("low_alpha_elevator_old_cmq");
    const auto& written = golden::thesis_run("low_alpha_elevator");
    {
        // The old Cmq fit: the run already on it is the same computation.
        const golden::ScopedModelEdit edit([](model::ModelVariant& v) { v.cmq = model::PitchDampingFit::baumann_old; }, "old fit");
        CHECK(&golden::thesis_run("low_alpha_elevator_old_cmq") == &old_written);
    }
    {
        // A-32 (CMMQ_OLD, read under the old fit only) with its region: the new-fit run is the
        // as-written one with the candidate's variant; the old-fit run is computed again.
        const auto region = std::make_shared<const model::EditRegion>(model::candidate_region("A-32", "Z"));
        const golden::ScopedModelEdit edit([](model::ModelVariant& v) { v.use_candidate("A-32", "Z"); }, "A-32:Z", region);
        const auto& r = golden::thesis_run("low_alpha_elevator");
        CHECK(&r != &written);
        CHECK(r.spec.variant.overrides.size() == 1);
        REQUIRE(r.branches.size() == written.branches.size());
        for (std::size_t b = 0; b < r.branches.size(); ++b) CHECK(r.branches[b].branch.points.size() == written.branches[b].branch.points.size());
        CHECK(golden::all_points(r).back().u == golden::all_points(written).back().u);
        CHECK(golden::thesis_run("low_alpha_elevator_old_cmq").spec.variant.overrides.size() == 1);
    }
}

TEST_CASE("the transcription sensitivity's reuse gives the values of measuring everything again", "[drift]") {
    golden::TranscriptionSensitivity reused(true), full(false);
    run(reused);
    run(full);
    const auto& a = reused.measured();
    const auto& b = full.measured();
    REQUIRE(a.size() == b.size());
    int checks = 0, differ = 0;
    for (std::size_t job = 0; job < a.size(); ++job) {
        REQUIRE(a[job].size() == b[job].size());
        for (std::size_t i = 0; i < a[job].size(); ++i) {
            REQUIRE(a[job][i].checks.size() == b[job][i].checks.size());
            for (std::size_t j = 0; j < a[job][i].checks.size(); ++j) {
                const auto& x = a[job][i].checks[j];
                const auto& y = b[job][i].checks[j];
                ++checks;
                const bool same = same_bits(x.measured, y.measured) && same_bits(x.tolerance, y.tolerance) &&
                                  x.status == y.status && x.cause == y.cause && x.alternatives.size() == y.alternatives.size();
                bool alternatives_same = same;
                for (std::size_t k = 0; same && k < x.alternatives.size(); ++k)
                    alternatives_same = alternatives_same && same_bits(x.alternatives[k].measured, y.alternatives[k].measured) &&
                                        x.alternatives[k].status == y.alternatives[k].status;
                if (!alternatives_same) {
                    ++differ;
                    std::cout << "  job " << job << ": " << x.measure << ": " << x.measured << " reused, " << y.measured << " measured\n";
                }
            }
        }
    }
    CHECK(differ == 0);
    const auto ra = reused.rows(), rb = full.rows();
    REQUIRE(ra.size() == rb.size());
    int taken = 0;
    for (std::size_t k = 0; k < ra.size(); ++k) {
        CHECK(ra[k].checks_moved == rb[k].checks_moved);
        CHECK(same_bits(ra[k].largest_move_over_tolerance, rb[k].largest_move_over_tolerance));
        CHECK(ra[k].largest_move_check == rb[k].largest_move_check);
        CHECK(ra[k].status_changes == rb[k].status_changes);
        const auto& u = reused.reuse()[k];
        taken += u.taken;
        std::cout << "[reuse] " << ra[k].ambiguity << ":" << ra[k].source << ": " << u.computed << " measured again, "
                  << u.taken << " taken (" << u.region.describe() << ")\n";
    }
    std::cout << "[reuse] " << checks << " checks in " << a.size() << " jobs, all the same bits\n";
    CHECK(taken > 0);  // the reuse does take measurements
    for (const auto& u : full.reuse()) CHECK(u.taken == 0);
}
