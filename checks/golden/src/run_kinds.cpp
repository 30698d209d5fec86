#include "f15/golden/run_kinds.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <cstdlib>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>

#include <nlohmann/json.hpp>

#include "f15/aircraft/run_file.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "kinds/kinds.hpp"

namespace f15::golden {

const std::vector<const RunKind*>& run_kinds() {
    // The one list of kinds: a new kind is one line here.
    static const std::vector<const RunKind*> kinds{&equilibrium_kind(), &periodic_kind(), &two_parameter_kind(),
                                                   &simulation_kind()};
    return kinds;
}

const RunKind& run_kind(const std::string& name) {
    for (const auto* k : run_kinds())
        if (k->name() == name) return *k;
    throw std::logic_error("no run kind '" + name + "' is registered");
}

const RunKind& run_kind_of(const nlohmann::json& doc, const std::string& source) {
    aircraft::check_run_document(doc, source);
    const std::string name = aircraft::run_document_kind(doc);
    std::string allowed;
    for (const auto* k : run_kinds()) {
        if (k->name() == name) return *k;
        allowed += (allowed.empty() ? "" : ", ") + k->name();
    }
    throw aircraft::RunFileError(source + ": kind: \"" + name + "\" is not supported (allowed: " + allowed + ")");
}

std::filesystem::path thesis_file(const RunKind& kind, const std::string& name) {
    return std::filesystem::path(repository_root()) / kind.folder() / (name + ".json");
}

std::vector<std::string> thesis_names(const RunKind& kind) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(repository_root()) / kind.folder()))
        if (e.path().extension() == ".json" && aircraft::run_file_kind(e.path()) == kind.name())
            names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

namespace {
// Whether this thread is running a job of run_jobs.
bool& in_job() {
    thread_local bool b = false;
    return b;
}
}  // namespace

int default_jobs() {
    if (in_job()) return 1;
    if (const char* j = std::getenv("F15_JOBS")) {
        char* end = nullptr;
        const long n = std::strtol(j, &end, 10);
        if (end != j && *end == '\0' && n >= 1 && n <= 256) return static_cast<int>(n);
        throw std::invalid_argument("F15_JOBS: '" + std::string(j) + "' is not a number of threads (allowed: 1 to 256)");
    }
    return std::max(1u, std::thread::hardware_concurrency());
}

void run_jobs(int threads, std::size_t n, const std::function<void(std::size_t)>& job,
              const std::vector<std::vector<std::size_t>>& needs) {
    static const std::vector<std::size_t> no_needs;
    auto needs_of = [&](std::size_t i) -> const std::vector<std::size_t>& { return i < needs.size() ? needs[i] : no_needs; };
    const auto edit = current_model_edit();
    std::mutex m;
    std::condition_variable cv;
    std::vector<bool> taken(n, false), done(n, false);
    std::vector<std::exception_ptr> errors(n);
    std::size_t remaining = n, running = 0;
    auto worker = [&] {
        const ScopedModelEdit callers_edit(edit);
        const bool was_in_job = std::exchange(in_job(), true);
        std::unique_lock<std::mutex> lock(m);
        while (remaining > 0) {
            std::size_t i = 0;
            for (; i < n; ++i)
                if (!taken[i] && std::all_of(needs_of(i).begin(), needs_of(i).end(), [&](std::size_t k) { return k >= n || done[k]; }))
                    break;
            if (i == n && running > 0) {
                cv.wait(lock);
                continue;
            }
            // None ready and none running: needs that cannot be met (a loop of starts, which the
            // parser refuses); the first job left runs (a thesis run computes its needs itself).
            if (i == n) i = std::find(taken.begin(), taken.end(), false) - taken.begin();
            if (i == n) break;  // every job taken, none running: nothing left for this thread
            taken[i] = true;
            ++running;
            lock.unlock();
            try {
                job(i);
            } catch (...) {
                errors[i] = std::current_exception();
            }
            lock.lock();
            done[i] = true;
            --remaining;
            --running;
            cv.notify_all();
        }
        lock.unlock();
        in_job() = was_in_job;
    };
    std::vector<std::thread> pool;
    const std::size_t threads_used = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(n, 1));
    for (std::size_t t = 1; t < threads_used; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
}

void compute_thesis_runs(int threads, const std::vector<std::string>& kinds) {
    auto key = [](const std::string& kind, const std::string& name) { return kind + "/" + name; };
    std::set<std::string> thesis;
    for (const auto* k : run_kinds())
        for (const auto& n : thesis_names(*k)) thesis.insert(key(k->name(), n));
    // In the table's order: the equilibria first, then the periodic families, the longest jobs,
    // so that the other threads take the rest beside them; then the thesis runs these start from
    // that are of other kinds.
    auto wanted = [&](const RunKind* k) { return kinds.empty() || std::find(kinds.begin(), kinds.end(), k->name()) != kinds.end(); };
    std::vector<std::pair<const RunKind*, std::string>> runs;
    std::map<std::string, std::size_t> index;  // of each run computed here, by "kind/name"
    for (const auto* k : run_kinds())
        if (wanted(k))
            for (const auto& n : thesis_names(*k)) {
                index[key(k->name(), n)] = runs.size();
                runs.emplace_back(k, n);
            }
    // A run starts once the runs it starts from are done.
    std::vector<std::vector<std::size_t>> needs;
    for (std::size_t i = 0; i < runs.size(); ++i) {  // runs grows by the runs they start from
        needs.emplace_back();
        try {
            for (const auto& r : runs[i].first->starts_from(runs[i].second)) {
                if (!thesis.count(key(r.kind, r.name))) continue;
                const auto [it, added] = index.try_emplace(key(r.kind, r.name), runs.size());
                if (added) runs.emplace_back(&run_kind(r.kind), r.name);
                needs[i].push_back(it->second);
            }
        } catch (const std::exception&) {
            // A file that does not parse: its computation fails and caches the error.
        }
    }
    run_jobs(threads, runs.size(), [&](std::size_t i) {
        try {
            runs[i].first->compute(runs[i].second);
        } catch (const std::exception&) {
            // Cached with the result; whoever reads it gets the error.
        }
    }, needs);
}

}  // namespace f15::golden
