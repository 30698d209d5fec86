#pragma once
// Every kind of run file, registered once (run_kinds.cpp): how a file of the kind is parsed,
// computed, written and summarised (`f15check run` and `f15check simulate`), and, for the
// thesis's own files, which runs it starts from, its cached result and what it pins in
// golden/baselines.json and how drift compares that. The subcommands, the thesis-run cache, bless
// and drift and the report go through this table, so a new kind is a file of its own
// (checks/golden/src/kinds/), its sub-schema in checks/f15/schema/run.schema.json and one line
// in run_kinds.cpp.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>

namespace f15::golden {

namespace comparison {
class Comparison;  // checks/golden/src/comparison.hpp
}

// One run file, parsed and checked, ready to compute (what a subcommand does with it).
class PreparedRun {
public:
    virtual ~PreparedRun() = default;
    // What is about to be computed: "spin_elevator (elevator in [-30, 15], variant ...)".
    virtual std::string describe() const = 0;
    virtual void compute() = 0;
    // After compute: the outputs into dir (a staging folder), AUTO-07p's b., s. and d. files too
    // where auto_files and the kind has them; one line saying what came out; the warnings.
    virtual void write(const std::filesystem::path& dir, bool auto_files) const = 0;
    virtual std::string summary() const = 0;
    virtual std::vector<std::string> warnings() const = 0;
    virtual std::vector<std::string> details() const { return {}; }  // lines printed under the summary
    virtual const std::vector<std::string>& outside_physical_range() const = 0;
};

// A thesis run named by its kind and name.
struct RunRef {
    std::string kind, name;
};

class RunKind {
public:
    struct Names {
        std::string name;         // the run file's "kind"
        std::string subcommand;   // the f15check subcommand that executes it
        std::string folder;       // where the thesis's files of the kind are, under the repository root
        std::string section;      // its section of golden/baselines.json
        std::string outputs;      // the report's folder of its outputs ("runs", "cycles", ...)
        std::string drift_label;  // what drift calls one of its runs ("cycle run")
    };
    explicit RunKind(Names names) : names_(std::move(names)) {}
    virtual ~RunKind() = default;
    const std::string& name() const { return names_.name; }
    const std::string& subcommand() const { return names_.subcommand; }
    const std::string& folder() const { return names_.folder; }
    const std::string& section() const { return names_.section; }
    const std::string& outputs() const { return names_.outputs; }
    const std::string& drift_label() const { return names_.drift_label; }

    // A file of the kind; `dir` is where the files it starts from are. RunFileError naming the
    // file and field when it is malformed.
    virtual std::unique_ptr<PreparedRun> prepare(const nlohmann::json& doc, const std::string& source,
                                                 const std::filesystem::path& dir) const = 0;

    // The thesis's run NAME (with the calling thread's model edit): the runs it starts from (computed
    // first), its result computed into the kind's cache (safe to call for independent runs from
    // several threads; a failure is cached and rethrown), its outputs written from the cache, and
    // what it pins in the baselines.
    virtual std::vector<RunRef> starts_from(const std::string& name) const = 0;
    virtual void compute(const std::string& name) const = 0;
    virtual void write(const std::string& name, const std::filesystem::path& dir) const = 0;
    virtual nlohmann::json baseline(const std::string& name) const = 0;

    // Drift: how the kind's pinned entry of one run compares, old against new (with
    // checks/golden/src/comparison.hpp).
    virtual void compare(comparison::Comparison& c, const std::string& run, const nlohmann::json& old_entry,
                         const nlohmann::json& new_entry) const = 0;

private:
    Names names_;
};

// The kinds, in the order their runs are listed (equilibrium, periodic, two_parameter, simulation).
const std::vector<const RunKind*>& run_kinds();
// The kind of a run document: its schema checked first, then its "kind" looked up; RunFileError
// naming the file and the allowed kinds when there is no such kind.
const RunKind& run_kind_of(const nlohmann::json& doc, const std::string& source);
const RunKind& run_kind(const std::string& name);  // std::logic_error when not registered

// The thesis's runs of a kind (their files' names without .json, sorted).
std::vector<std::string> thesis_names(const RunKind& kind);

// Computes every thesis run of every kind into the caches (of the calling thread's model edit),
// independent runs on up to `threads` threads (run_jobs): a run starts once the runs it starts
// from are done, each run computes on one thread alone, so every result has the bits a
// one-thread computation gives (checks/tests: the determinism test). Failures are cached, as
// when computed one at a time. `kinds`: only the runs of these kinds (and those they start
// from); empty: all.
void compute_thesis_runs(int threads, const std::vector<std::string>& kinds = {});

// Runs job(0), ..., job(n - 1) on up to `threads` threads, the caller's among them, each job on
// one thread alone with the caller's model edit in force (thesis_runs.hpp). Job i starts once
// the jobs needs[i] are done (needs empty or shorter than n: no needs), the first ready job in
// index order first; so whatever a job computes has the bits of a one-thread run, and results
// a job stores by its index come out in a fixed order. Inside a job default_jobs() is 1: what it
// computes stays on its thread. An exception from a job is rethrown once every job has ended
// (the lowest-numbered job's).
void run_jobs(int threads, std::size_t n, const std::function<void(std::size_t)>& job,
              const std::vector<std::vector<std::size_t>>& needs = {});

// The threads the report and drift use: F15_JOBS if set (>= 1), else the machine's cores; 1
// within a job of run_jobs.
int default_jobs();

}  // namespace f15::golden
