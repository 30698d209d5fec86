#pragma once
// The computed thesis runs of one kind, by name: each computed once (a failure too, rethrown at
// every use), safe to fill from several threads for different names. Entries never move, so a
// reference handed out stays valid while the model edit it belongs to lives (until
// clear_thesis_results() for the runs as written). Each entry keeps what computing it evaluated
// the model at (f15/model/evaluation_record.hpp), and every use counts that on the reading
// thread: a result read counts as the evaluations behind it, wherever it was computed.
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <utility>

#include "f15/model/edit_region.hpp"
#include "f15/model/evaluation_record.hpp"

namespace f15::golden {

template <class Result>
class ThesisCache {
public:
    // compute() returns the Result, or a std::shared_ptr<const Result> (one taken from the runs
    // as written: as_written_result below).
    template <class Compute>
    const Result& get(const std::string& name, Compute&& compute) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (auto it = entries_.find(name); it != entries_.end()) {
                model::count_evaluations(it->second.evaluations);
                return value(it->second);
            }
        }
        // Computed outside the lock: other runs go on meanwhile (the runs this one starts from
        // come from their own caches). The record's end counts its evaluations on this thread.
        Entry e;
        {
            const model::ScopedEvaluationRecord record;
            try {
                if constexpr (std::is_same_v<std::decay_t<decltype(compute())>, std::shared_ptr<const Result>>)
                    e.result = compute();
                else
                    e.result = std::make_shared<const Result>(compute());
            } catch (...) {
                e.error = std::current_exception();
            }
            e.evaluations = record.record();
        }
        std::lock_guard<std::mutex> lock(mutex_);
        return value(entries_.try_emplace(name, std::move(e)).first->second);
    }
    // The result of `name` if computed without failing (else null), and what computing it evaluated.
    std::pair<std::shared_ptr<const Result>, model::EvaluationRecord> find(const std::string& name) {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = entries_.find(name);
        if (it == entries_.end()) return {};
        return {it->second.result, it->second.evaluations};
    }

private:
    struct Entry {
        std::shared_ptr<const Result> result;
        std::exception_ptr error;
        model::EvaluationRecord evaluations;  // what computing it evaluated the model at
    };
    static const Result& value(const Entry& e) {
        if (e.error) std::rethrow_exception(e.error);
        return *e.result;
    }
    std::mutex mutex_;
    std::map<std::string, Entry> entries_;
};

// The kind's cache of the model edit in force on this thread (f15/golden/thesis_runs.hpp), made
// empty by `make` on first use: each edit has its own.
std::shared_ptr<void> edit_cache(const std::string& kind, std::shared_ptr<void> (*make)());
template <class Result>
ThesisCache<Result>& thesis_cache(const std::string& kind) {
    return *static_cast<ThesisCache<Result>*>(
        edit_cache(kind, [] { return std::shared_ptr<void>(std::make_shared<ThesisCache<Result>>()); }).get());
}
// The kind's cache of the runs as written, whatever edit is in force.
std::shared_ptr<void> as_written_edit_cache(const std::string& kind, std::shared_ptr<void> (*make)());
template <class Result>
ThesisCache<Result>& as_written_cache(const std::string& kind) {
    return *static_cast<ThesisCache<Result>*>(
        as_written_edit_cache(kind, [] { return std::shared_ptr<void>(std::make_shared<ThesisCache<Result>>()); }).get());
}
// Whether `r` is the run as written of that name itself (a run under an edit was taken as written:
// what starts from it is the same computation too).
template <class Result>
bool is_as_written(const std::string& kind, const std::string& name, const Result& r) {
    return &r == as_written_cache<Result>(kind).find(name).first.get();
}
// Whether an edit other than the runs as written is in force on this thread, and where it can
// change the model (null: not known; ScopedModelEdit).
bool editing();
const model::EditRegion* model_edit_region();

// Under an edit, the run as written where it is the edit's too, or null (compute it):
// - `unchanged`: the edit leaves everything the run reads the same (the same computation);
// - or, where `patch` is given, the edit's region misses every point at which computing the run
//   as written evaluated the model (model/evaluation_record.hpp): the edited model gives the
//   same bits at each, so the computation is the same; a copy, `patch` putting in the edit's spec.
// Either way its evaluations count on this thread, as if computed.
template <class Result, class Patch = std::nullptr_t>
std::shared_ptr<const Result> as_written_result(const std::string& kind, const std::string& name, bool unchanged,
                                                Patch&& patch = nullptr) {
    if (!editing()) return nullptr;
    auto [result, evaluations] = as_written_cache<Result>(kind).find(name);
    if (!result) return nullptr;
    if (!unchanged) {
        if constexpr (std::is_same_v<std::decay_t<Patch>, std::nullptr_t>) {
            return nullptr;
        } else {
            const model::EditRegion* region = model_edit_region();
            if (!region || model::may_differ(*region, evaluations)) return nullptr;
            auto copy = std::make_shared<Result>(*result);
            patch(*copy);
            result = std::move(copy);
        }
    }
    model::count_evaluations(evaluations);
    return result;
}

}  // namespace f15::golden
