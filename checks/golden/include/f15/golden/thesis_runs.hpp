#pragma once
// The thesis's run files executed once per test binary, and small queries on their results.
#include <functional>
#include <nlohmann/json.hpp>
#include <map>
#include <memory>
#include <string>

#include "f15/aircraft/cycle_run.hpp"
#include "f15/aircraft/curve_run.hpp"
#include "f15/aircraft/equilibrium_run.hpp"
#include "f15/aircraft/simulation.hpp"
#include "f15/model/edit_region.hpp"

namespace f15::golden {

// The repository the thesis's run files are read from (checks/f15/runs, checks/f15/simulations,
// golden/); the build's source tree unless set.
void set_repository_root(const std::string& path);
const std::string& repository_root();

// A model edit applied to every run's and simulation's variant (a drift study: e.g. the
// cndr_corrected correction, or a literal's rejected candidate). The edit in force is the calling
// thread's, and each edit has its own cache of the thesis's results, so that threads can study
// different edits at once: the threads compute_thesis_runs and run_jobs (run_kinds.hpp) start
// take the caller's edit. set_model_edit puts a new edit in force on this thread from now on,
// its cache empty; the empty edit ({}, "") restores the runs as written, whose results stay
// cached for the life of the process (clear_thesis_results). An edit's results go with the edit.
using ModelEdit = std::function<void(model::ModelVariant&)>;
void set_model_edit(ModelEdit apply, std::string label);
const std::string& model_edit_label();
const ModelEdit& model_edit();

// An edit with its cached results (opaque), to put in force on another thread.
struct ModelEditState;
std::shared_ptr<ModelEditState> current_model_edit();

// An edit in force on this thread while the object lives; then the one before again, with its
// cached results. `region`, where given, is where the edit can change the model
// (model/edit_region.hpp): a thesis run whose computation as written evaluated nothing there is
// taken from the runs as written (with the edit's spec), not computed again. Without it, a run
// is taken as written only when the edit leaves everything it reads the same (its variant, the
// runs it starts from).
class ScopedModelEdit {
public:
    ScopedModelEdit(ModelEdit apply, std::string label, std::shared_ptr<const model::EditRegion> region = {});
    explicit ScopedModelEdit(std::shared_ptr<ModelEditState> edit);
    ~ScopedModelEdit();
    ScopedModelEdit(const ScopedModelEdit&) = delete;
    ScopedModelEdit& operator=(const ScopedModelEdit&) = delete;

private:
    std::shared_ptr<ModelEditState> previous_;
};

// Forgets every cached result of the runs as written and of this thread's edit (references to
// them become invalid): the next use computes them afresh.
void clear_thesis_results();

// The result of checks/f15/runs/NAME.json (computed on first use, then cached).
const aircraft::RunResult& thesis_run(const std::string& name);

// The result of the periodic-orbit run checks/f15/runs/NAME.json: the cycles from a Hopf point of the cached
// equilibrium run it names (so the model edit applies to both).
const aircraft::CycleRunResult& thesis_cycles(const std::string& name);

// golden/NAME of the repository, parsed, with its "schema" checked and the document validated
// against that schema's JSON Schema (golden/schema/, embedded in the build); std::runtime_error
// naming the file when it cannot be opened (with `hint`), is not JSON, has another schema, or
// violates the JSON Schema ("FILE: FIELD: what is wrong (allowed ...) (schema ID at /pointer)").
nlohmann::json read_golden_file(const std::string& name, const std::string& schema, const std::string& hint = "");

// Empty when `doc` satisfies the JSON Schema of golden files with "schema" `id`
// (f15check-thesis-claims/1, f15check-baselines/1), else "FIELD: what is wrong ...".
std::string golden_schema_violation(const nlohmann::json& doc, const std::string& id);

// The names of the thesis's equilibrium run files, two-parameter run files (kind
// "two_parameter", in the same folder), periodic-orbit run files (kind "periodic", also there)
// and simulation files (sorted).
std::vector<std::string> thesis_run_names();
std::vector<std::string> thesis_curve_names();
std::vector<std::string> thesis_cycle_names();

// The result of the two-parameter run checks/f15/runs/NAME.json, started from the cached result
// of its equilibrium run (so a model edit reaches it too); computed on first use, then cached.
const aircraft::CurveRunResult& thesis_curve(const std::string& name);
std::vector<std::string> thesis_simulation_names();

// The result of checks/f15/simulations/NAME.json (computed on first use, then cached).
const aircraft::SimulationResult& thesis_simulation(const std::string& name);

// Mean of state component k over [t0, t1] of a simulation's output grid.
double mean_over(const aircraft::SimulationResult& r, int k, double t0, double t1);

// The time of the first event of a type, or +infinity.
double event_time(const aircraft::SimulationResult& r, const std::string& type);

// All special points of one type whose state satisfies `where` (default: all).
std::vector<engine::SpecialPoint> specials(const aircraft::RunResult& r, engine::PointType type,
                                           const std::function<bool(const engine::SpecialPoint&)>& where = {});

// Every branch point of every branch, flattened.
std::vector<engine::BranchPoint> all_points(const aircraft::RunResult& r);

// The equilibrium on the run's branches at parameter value lambda, corrected by Newton from the
// nearest computed point whose state satisfies `where`.
model::StateVector equilibrium_at(const aircraft::RunResult& r, double lambda,
                                  const std::function<bool(const engine::BranchPoint&)>& where = {},
                                  const model::ModelVariant* variant = nullptr);

}  // namespace f15::golden
