#include "f15/golden/run_kinds.hpp"

#include <algorithm>
#include <condition_variable>
#include <cstdlib>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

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

int default_jobs() {
    if (const char* j = std::getenv("F15_JOBS")) {
        char* end = nullptr;
        const long n = std::strtol(j, &end, 10);
        if (end != j && *end == '\0' && n >= 1 && n <= 256) return static_cast<int>(n);
        throw std::invalid_argument("F15_JOBS: '" + std::string(j) + "' is not a number of threads (allowed: 1 to 256)");
    }
    return std::max(1u, std::thread::hardware_concurrency());
}

void compute_thesis_runs(int threads, const std::vector<std::string>& kinds) {
    struct Job {
        const RunKind* kind;
        std::string name;
        std::vector<std::string> needs;  // "kind/name" of the runs it starts from
    };
    auto key = [](const std::string& kind, const std::string& name) { return kind + "/" + name; };
    std::vector<Job> jobs;
    std::set<std::string> thesis;
    for (const auto* k : run_kinds())
        for (const auto& n : thesis_names(*k)) thesis.insert(key(k->name(), n));
    // In the table's order: the equilibria first, then the periodic families, the longest jobs,
    // so that the other threads take the rest beside them.
    auto wanted = [&](const RunKind* k) { return kinds.empty() || std::find(kinds.begin(), kinds.end(), k->name()) != kinds.end(); };
    for (const auto* k : run_kinds())
        for (const auto& n : wanted(k) ? thesis_names(*k) : std::vector<std::string>{}) {
            Job j{k, n, {}};
            try {
                for (const auto& r : k->starts_from(n))
                    if (thesis.count(key(r.kind, r.name))) j.needs.push_back(key(r.kind, r.name));
            } catch (const std::exception&) {
                // A file that does not parse: its computation fails and caches the error.
            }
            jobs.push_back(std::move(j));
        }
    std::mutex m;
    std::condition_variable cv;
    std::set<std::string> done;
    std::vector<bool> taken(jobs.size(), false);
    std::size_t remaining = jobs.size(), running = 0;
    auto worker = [&] {
        std::unique_lock<std::mutex> lock(m);
        while (remaining > 0) {
            std::size_t i = 0;
            for (; i < jobs.size(); ++i)
                if (!taken[i] && std::all_of(jobs[i].needs.begin(), jobs[i].needs.end(), [&](const std::string& n) { return done.count(n); }))
                    break;
            if (i == jobs.size() && running > 0) {
                cv.wait(lock);
                continue;
            }
            // None ready and none running: needs that cannot be met (a loop of starts, which the
            // parser refuses); the first job left computes its needs itself.
            if (i == jobs.size()) i = std::find(taken.begin(), taken.end(), false) - taken.begin();
            taken[i] = true;
            ++running;
            lock.unlock();
            try {
                jobs[i].kind->compute(jobs[i].name);
            } catch (const std::exception&) {
                // Cached with the result; whoever reads it gets the error.
            }
            lock.lock();
            done.insert(key(jobs[i].kind->name(), jobs[i].name));
            --remaining;
            --running;
            cv.notify_all();
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
}

}  // namespace f15::golden
