#pragma once
// What the fast form was evaluated at, recorded on the calling thread: the hull of every alpha
// at which FastModel::rhs or rhs_and_jacobians ran (Newton iterates and rejected steps
// included: every call counts) and the pitch-damping fits it read. A computation whose record
// misses the region where a model edit changes the model (edit_region.hpp) evaluated the
// edited model to the same bits at every point, so it computes the same thing under the edit.
//
// Why at the evaluation and not in the callers: no caller can then be missed. It costs the fast
// RHS eight instructions (a min, a max and an add into thread-local memory, indexed by the fit):
// docs/performance.md.
#include <limits>

namespace f15::model {

struct EvaluationRecord {
    static constexpr int kFits = 2;  // PitchDampingFit's values, the index of each array
    // Per fit: the hull of the alphas (deg, as U[kAlphaDeg] came in) at which models with that
    // fit were evaluated, and their sum: not finite once one was NaN or infinite (a NaN compares
    // false with everything and would slip past the hull), and then the record counts as
    // everywhere.
    double alpha_lo[kFits] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    double alpha_hi[kFits] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    double alpha_sum[kFits] = {0.0, 0.0};

    bool evaluated(int fit) const { return !(alpha_lo[fit] > alpha_hi[fit]) || alpha_sum[fit] != 0.0; }
    bool empty() const { return !evaluated(0) && !evaluated(1); }
    void merge(const EvaluationRecord& o) {
        for (int f = 0; f < kFits; ++f) {
            alpha_lo[f] = o.alpha_lo[f] < alpha_lo[f] ? o.alpha_lo[f] : alpha_lo[f];
            alpha_hi[f] = o.alpha_hi[f] > alpha_hi[f] ? o.alpha_hi[f] : alpha_hi[f];
            alpha_sum[f] += o.alpha_sum[f];
        }
    }
};

namespace detail {
// The record in force on this thread (the fast form adds to it at every evaluation).
extern constinit thread_local EvaluationRecord thread_evaluations;

// One evaluation at alpha (deg) of a model with the pitch-damping fit `fit` (PitchDampingFit).
[[gnu::always_inline]] inline void note_evaluation(double alpha_deg, int fit) {
    EvaluationRecord& r = thread_evaluations;
    r.alpha_lo[fit] = alpha_deg < r.alpha_lo[fit] ? alpha_deg : r.alpha_lo[fit];
    r.alpha_hi[fit] = alpha_deg > r.alpha_hi[fit] ? alpha_deg : r.alpha_hi[fit];
    r.alpha_sum[fit] += alpha_deg;
}
}  // namespace detail

// Records the evaluations on this thread while it lives, apart from those before: record() is
// what was evaluated since it began. When it ends they count in the enclosing record too, so
// records nest (a run computed inside a measurement counts in both).
class ScopedEvaluationRecord {
public:
    ScopedEvaluationRecord() : enclosing_(detail::thread_evaluations) { detail::thread_evaluations = {}; }
    ~ScopedEvaluationRecord() {
        enclosing_.merge(detail::thread_evaluations);
        detail::thread_evaluations = enclosing_;
    }
    ScopedEvaluationRecord(const ScopedEvaluationRecord&) = delete;
    ScopedEvaluationRecord& operator=(const ScopedEvaluationRecord&) = delete;
    const EvaluationRecord& record() const { return detail::thread_evaluations; }

private:
    EvaluationRecord enclosing_;
};

// Adds a record made elsewhere (a cached result's) to the one in force on this thread: reading
// a result counts as the evaluations that computed it.
inline void count_evaluations(const EvaluationRecord& r) { detail::thread_evaluations.merge(r); }

}  // namespace f15::model
