#pragma once
// A run is data: a small JSON file says where to start, which parameter to sweep over what range,
// which model variant and which settings. The thesis's runs live in checks/f15/runs/. Every file
// is checked first against checks/f15/schema/run.schema.json (embedded in the build; one
// sub-schema per kind), then by parse_run for what depends on the model.
//
// {
//   "schema": "f15check-run/1",
//   "name": "spin_elevator", "description": "...", "claims": ["E3", "E4"],
//   "kind": "equilibrium",                 ("two_parameter": curve_run.hpp; "simulation": simulation.hpp)
//   "variant": "mcdonnell_1990",            optional; also "overrides": [{"ambiguity", "source"}]
//   "start": {"state": [8], "params": [8]}  an equilibrium guess, corrected at fixed parameters
//      or   {"trim": {"speed_fps": 622.1, "bank_deg": 0, "params": [8],
//                     "free_controls": ["elevator"], "guess": [8]}}
//   "parameter": "elevator",                a name of f15::model::kParamNames
//   "range": [-30, 15],
//   "direction": "both" | "increasing" | "decreasing",
//   "settings": {"ds", "ds_min", "ds_max", "max_points"},  optional
//   "branch_switching": true,               optional: follow the branches met at BPs (one level)
//   "max_branches": 6                       optional
// }
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "f15/engine/continuation.hpp"
#include "f15/model/types.hpp"
#include "f15/model/variant.hpp"

namespace f15::aircraft {

// A malformed run file: what() is "FILE: FIELD: what is wrong (allowed ...)".
struct RunFileError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

struct TrimSpec {
    double speed_fps = 0.0;
    double bank_deg = 0.0;
    std::vector<int> free_controls;  // parameter indices solved for (default: the elevator)
    model::StateVector guess = model::StateVector::Zero();
};

enum class Direction { increasing, decreasing, both };

// A located special point of an equilibrium run file of the same folder, as the two-parameter
// and periodic-orbit runs start from it: "start": {"run": NAME, "type": "HB", "near": VALUE}
// (the point of that type whose parameter is nearest VALUE).
struct SpecialPointRef {
    std::string run;
    engine::PointType type = engine::PointType::HB;  // for an equilibrium run's point
    std::string type_name = "HB";                     // as written: also PD or BPC (a periodic run's point)
    double near = 0.0;
    int side = +1;  // BPC: which of the other family's two directions (+1 or -1)
};

struct RunSpec {
    std::string source;  // the file it came from, for messages
    std::string name, description;
    std::vector<std::string> claims;
    std::string variant_name = "mcdonnell_1990";
    model::ModelVariant variant;
    model::StateVector start_state = model::StateVector::Zero();
    model::ParamVector start_params = model::ParamVector::Zero();
    std::optional<TrimSpec> trim;
    int parameter = model::kElevatorDeg;
    double range_min = 0.0, range_max = 0.0;
    Direction direction = Direction::both;
    engine::ContinuationSettings settings;
    bool branch_switching = true;
    int max_branches = 6;
    std::vector<std::string> outside_physical_range;  // fields beyond their physical range (opted in)
};

RunSpec parse_run(const nlohmann::json& doc, const std::string& source);
RunSpec read_run_file(const std::filesystem::path& path);

// A run file's JSON document, read once ("-" is standard input; pipes and <(...) work), keys
// unique; RunFileError naming the file, with the system's reason when it cannot be read.
nlohmann::json read_run_document(const std::filesystem::path& path);
// The name messages give the file: its path, or "(stdin)" for "-".
std::string run_file_source(const std::filesystem::path& path);
// The document checked against the run-file schema (every kind's sub-schema): RunFileError
// "FILE: FIELD: what is wrong (allowed ...)" when it violates it.
void check_run_document(const nlohmann::json& doc, const std::string& source);
// The document's "kind", "" when it has none.
std::string run_document_kind(const nlohmann::json& doc);

// The "kind" of a run file ("equilibrium", "two_parameter", "simulation"), for code that walks a
// folder of run files and reads each with its own parser. "" when the file is not a JSON object
// with a string "kind" (its parser then says what is wrong).
std::string run_file_kind(const std::filesystem::path& path);

// The index of a parameter name, or RunFileError listing the allowed names.
int parameter_index(const std::string& name, const std::string& where);

}  // namespace f15::aircraft
