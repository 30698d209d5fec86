#include "f15/golden/thesis_runs.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <limits>
#include <mutex>
#include <utility>

#include "f15/aircraft/equilibrium_problem.hpp"
#include "f15/golden/run_kinds.hpp"
#include "f15/io/json_schema.hpp"
#include "kinds/thesis_cache.hpp"

namespace f15::golden {

// One model edit and the thesis's results computed under it: each kind's cache, by kind name
// (kinds/thesis_cache.hpp).
struct ModelEditState {
    ModelEdit apply;
    std::string label;
    std::shared_ptr<const model::EditRegion> region;  // where the edit can change the model, if known
    std::mutex mutex;
    std::map<std::string, std::shared_ptr<void>> caches;
};

namespace {
std::string& root() {
    static std::string r = F15_SOURCE_DIR;
    return r;
}

// The runs as written: their results kept for the life of the process.
const std::shared_ptr<ModelEditState>& as_written() {
    static const auto s = std::make_shared<ModelEditState>();
    return s;
}
// The edit in force on this thread.
std::shared_ptr<ModelEditState>& in_force() {
    thread_local std::shared_ptr<ModelEditState> s = as_written();
    return s;
}
std::shared_ptr<ModelEditState> new_edit(ModelEdit apply, std::string label, std::shared_ptr<const model::EditRegion> region = {}) {
    if (!apply && label.empty()) return as_written();
    auto s = std::make_shared<ModelEditState>();
    s->apply = std::move(apply);
    s->label = std::move(label);
    s->region = std::move(region);
    return s;
}
void forget(ModelEditState& s) {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.caches.clear();
}
}  // namespace

void set_repository_root(const std::string& path) {
    root() = path;
    clear_thesis_results();
}
const std::string& repository_root() { return root(); }

void set_model_edit(ModelEdit apply, std::string label) { in_force() = new_edit(std::move(apply), std::move(label)); }
const std::string& model_edit_label() { return in_force()->label; }
const ModelEdit& model_edit() { return in_force()->apply; }
std::shared_ptr<ModelEditState> current_model_edit() { return in_force(); }

ScopedModelEdit::ScopedModelEdit(ModelEdit apply, std::string label, std::shared_ptr<const model::EditRegion> region)
    : ScopedModelEdit(new_edit(std::move(apply), std::move(label), std::move(region))) {}
ScopedModelEdit::ScopedModelEdit(std::shared_ptr<ModelEditState> edit) : previous_(std::exchange(in_force(), std::move(edit))) {}
ScopedModelEdit::~ScopedModelEdit() { in_force() = std::move(previous_); }

void clear_thesis_results() {
    forget(*as_written());
    forget(*in_force());
}

namespace {
std::shared_ptr<void> cache_of(ModelEditState& s, const std::string& kind, std::shared_ptr<void> (*make)()) {
    std::lock_guard<std::mutex> lock(s.mutex);
    auto& slot = s.caches[kind];
    if (!slot) slot = make();
    return slot;
}
}  // namespace

std::shared_ptr<void> edit_cache(const std::string& kind, std::shared_ptr<void> (*make)()) { return cache_of(*in_force(), kind, make); }
std::shared_ptr<void> as_written_edit_cache(const std::string& kind, std::shared_ptr<void> (*make)()) {
    return cache_of(*as_written(), kind, make);
}
bool editing() { return in_force() != as_written(); }
const model::EditRegion* model_edit_region() { return in_force()->region.get(); }

// golden/schema/*.schema.json, embedded in the build.
extern const std::string_view kThesisClaimsSchema;
extern const std::string_view kBaselinesSchema;

std::string golden_schema_violation(const nlohmann::json& doc, const std::string& id) {
    static const io::JsonSchema claims(kThesisClaimsSchema), baselines(kBaselinesSchema);
    if (id == claims.id()) return claims.violation(doc);
    if (id == baselines.id()) return baselines.violation(doc);
    throw std::logic_error("no JSON Schema for golden files of schema " + id);
}

nlohmann::json read_golden_file(const std::string& name, const std::string& schema, const std::string& hint) {
    const std::string path = repository_root() + "/golden/" + name;
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot be opened" + hint);
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(path + ": not valid JSON: " + e.what());
    }
    if (!doc.is_object() || doc.value("schema", "") != schema)
        throw std::runtime_error(path + ": schema: must be \"" + schema + "\"");
    const std::string v = golden_schema_violation(doc, schema);
    if (!v.empty()) throw std::runtime_error(path + ": " + v);
    return doc;
}

// The results themselves are cached by their kinds (kinds/*.cpp).
std::vector<std::string> thesis_run_names() { return thesis_names(run_kind("equilibrium")); }
std::vector<std::string> thesis_curve_names() { return thesis_names(run_kind("two_parameter")); }
std::vector<std::string> thesis_cycle_names() { return thesis_names(run_kind("periodic")); }
std::vector<std::string> thesis_simulation_names() { return thesis_names(run_kind("simulation")); }

double mean_over(const aircraft::SimulationResult& r, int k, double t0, double t1) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < r.t.size(); ++i)
        if (r.t[i] >= t0 && r.t[i] <= t1) sum += r.x[i][k], ++n;
    return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

double event_time(const aircraft::SimulationResult& r, const std::string& type) {
    const auto* e = aircraft::first_event(r, type);
    return e ? e->t : std::numeric_limits<double>::infinity();
}

std::vector<engine::SpecialPoint> specials(const aircraft::RunResult& r, engine::PointType type,
                                           const std::function<bool(const engine::SpecialPoint&)>& where) {
    std::vector<engine::SpecialPoint> out;
    for (const auto& b : r.branches)
        for (const auto& s : b.branch.special)
            if (s.type == type && (!where || where(s))) out.push_back(s);
    return out;
}

std::vector<engine::BranchPoint> all_points(const aircraft::RunResult& r) {
    std::vector<engine::BranchPoint> out;
    for (const auto& b : r.branches) out.insert(out.end(), b.branch.points.begin(), b.branch.points.end());
    return out;
}

model::StateVector equilibrium_at(const aircraft::RunResult& r, double lambda,
                                  const std::function<bool(const engine::BranchPoint&)>& where,
                                  const model::ModelVariant* variant) {
    const engine::BranchPoint* best = nullptr;
    for (const auto& b : r.branches)
        for (const auto& p : b.branch.points)
            if ((!where || where(p)) && (!best || std::abs(p.lambda - lambda) < std::abs(best->lambda - lambda))) best = &p;
    if (!best) throw std::runtime_error("no branch point matches");
    const aircraft::EquilibriumProblem problem(model::FastModel(variant ? *variant : r.spec.variant), r.start_params,
                                               r.spec.parameter);
    return engine::solve_equilibrium(problem, best->u, lambda, r.spec.settings);
}

}  // namespace f15::golden
