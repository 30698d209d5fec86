#pragma once
// The computed thesis runs of one kind, by name: each computed once (a failure too, rethrown at
// every use), safe to fill from several threads for different names. Entries never move, so a
// reference handed out stays valid while the model edit it belongs to lives (until
// clear_thesis_results() for the runs as written).
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace f15::golden {

template <class Result>
class ThesisCache {
public:
    template <class Compute>
    const Result& get(const std::string& name, Compute&& compute) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (auto it = entries_.find(name); it != entries_.end()) return value(it->second);
        }
        // Computed outside the lock: other runs go on meanwhile (the runs this one starts from
        // come from their own caches).
        Entry e;
        try {
            e.result = std::make_shared<const Result>(compute());
        } catch (...) {
            e.error = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(mutex_);
        return value(entries_.try_emplace(name, std::move(e)).first->second);
    }
private:
    struct Entry {
        std::shared_ptr<const Result> result;
        std::exception_ptr error;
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

}  // namespace f15::golden
