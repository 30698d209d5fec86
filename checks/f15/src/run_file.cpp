#include "f15/aircraft/run_file.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "f15/model/domain.hpp"
#include "json_reader.hpp"

namespace f15::aircraft {
using nlohmann::json;

int parameter_index(const std::string& name, const std::string& where) {
    std::string allowed;
    for (int i = 0; i < model::kParams; ++i) {
        if (name == model::kParamNames[i]) return i;
        allowed += std::string(allowed.empty() ? "" : ", ") + std::string(model::kParamNames[i]);
    }
    throw RunFileError(where + ": unknown parameter '" + name + "' (allowed: " + allowed + ")");
}

RunSpec parse_run(const json& doc, const std::string& source) {
    check_run_file_schema(doc, source);
    // The schema has settled the structure and the fixed ranges; the checks below stay as a second
    // line and make those that depend on the model.
    const JsonReader r(source, allows_outside_physical_range(doc));
    if (!doc.is_object()) r.fail("(top level)", "must be a JSON object");
    r.only(doc, {"schema", "name", "description", "claims", "kind", "variant", "overrides", "start", "parameter",
                 "range", "direction", "settings", "branch_switching", "max_branches", kAllowOutsidePhysicalRange}, "");
    RunSpec s;
    s.source = source;
    if (r.string(r.need(doc, "schema", ""), "schema") != "f15check-run/1") {
        r.fail("schema", "must be \"f15check-run/1\"");
    }
    r.header(doc, s.name, s.description, s.claims);
    const std::string kind = r.string(r.need(doc, "kind", ""), "kind");
    if (kind == "periodic" || kind == "two_parameter" || kind == "simulation")
        r.fail("kind", "\"" + kind + "\" is not an equilibrium run (an equilibrium run file is needed here)");
    if (kind != "equilibrium")
        r.fail("kind", "\"" + kind + "\" is not supported (allowed: equilibrium, periodic, two_parameter)");

    if (doc.contains("variant")) s.variant_name = r.string(doc["variant"], "variant");
    try {
        s.variant = model::variant_by_name(s.variant_name);
    } catch (const std::invalid_argument& e) {
        r.fail("variant", e.what());
    }
    if (doc.contains("overrides")) {
        if (!doc["overrides"].is_array()) r.fail("overrides", "must be an array");
        for (std::size_t i = 0; i < doc["overrides"].size(); ++i) {
            const std::string w = "overrides[" + std::to_string(i) + "]";
            const json& o = doc["overrides"][i];
            if (!o.is_object()) r.fail(w, "must be {\"ambiguity\": ..., \"source\": ...}");
            try {
                s.variant.use_candidate(r.string(r.need(o, "ambiguity", w + "."), w + ".ambiguity"),
                                        r.string(r.need(o, "source", w + "."), w + ".source"));
            } catch (const std::invalid_argument& e) {
                r.fail(w, e.what());
            }
        }
    }

    const std::string pname = r.string(r.need(doc, "parameter", ""), "parameter");
    s.parameter = parameter_index(pname, source + ": parameter");
    // Continuing in total thrust is AUTO's ICP = 8: PAR(8) is split about PAR(4) - PAR(5).
    if (s.parameter == model::kTotalThrustKlbf) s.variant.thrust = model::ThrustInput::total_thrust;

    std::tie(s.range_min, s.range_max) = r.range(r.need(doc, "range", ""), "range");

    const std::string dir = doc.contains("direction") ? r.string(doc["direction"], "direction") : "both";
    if (dir == "both") s.direction = Direction::both;
    else if (dir == "increasing") s.direction = Direction::increasing;
    else if (dir == "decreasing") s.direction = Direction::decreasing;
    else r.fail("direction", "\"" + dir + "\" is not allowed (allowed: both, increasing, decreasing)");

    const json& start = r.need(doc, "start", "");
    if (!start.is_object()) r.fail("start", "must be an object");
    if (start.contains("trim")) {
        r.only(start, {"trim"}, "start.");
        const json& t = start["trim"];
        r.only(t, {"speed_fps", "bank_deg", "params", "free_controls", "guess"}, "start.trim.");
        TrimSpec trim;
        trim.speed_fps = r.number(r.need(t, "speed_fps", "start.trim."), "start.trim.speed_fps", 1e-3, 2000.0);
        if (t.contains("bank_deg")) trim.bank_deg = r.number(t["bank_deg"], "start.trim.bank_deg", -85.0, 85.0);
        s.start_params = r.vector8<model::ParamVector>(r.need(t, "params", "start.trim."), "start.trim.params");
        if (t.contains("free_controls")) {
            if (!t["free_controls"].is_array()) r.fail("start.trim.free_controls", "must be an array of parameter names");
            for (std::size_t i = 0; i < t["free_controls"].size(); ++i) {
                const std::string w = "start.trim.free_controls[" + std::to_string(i) + "]";
                trim.free_controls.push_back(parameter_index(r.string(t["free_controls"][i], w), source + ": " + w));
            }
        } else {
            trim.free_controls = {model::kElevatorDeg};
        }
        if (t.contains("guess")) trim.guess = r.vector8<model::StateVector>(t["guess"], "start.trim.guess");
        trim.guess[model::kSpeedKfps] = trim.speed_fps / 1000.0;
        trim.guess[model::kPhiDeg] = trim.bank_deg;
        s.trim = trim;
    } else {
        r.only(start, {"state", "params"}, "start.");
        s.start_state = r.vector8<model::StateVector>(r.need(start, "state", "start."), "start.state");
        s.start_params = r.vector8<model::ParamVector>(r.need(start, "params", "start."), "start.params");
        try {
            model::check_state(s.start_state, "start.state");
        } catch (const model::DomainError& e) {
            throw RunFileError(source + ": " + e.what());
        }
    }
    r.physical8(s.start_params, s.trim ? "start.trim.params" : "start.params", s.outside_physical_range);
    r.physical(s.parameter, s.range_min, "range[0]", s.outside_physical_range);
    r.physical(s.parameter, s.range_max, "range[1]", s.outside_physical_range);
    const double p0 = s.start_params[s.parameter];
    if (p0 < s.range_min || p0 > s.range_max) {
        r.fail("range", "the start value " + std::to_string(p0) + " of " + pname + " lies outside the range");
    }

    auto& cs = s.settings;
    cs.lambda_min = s.range_min;
    cs.lambda_max = s.range_max;
    cs.ds = 0.2;
    cs.ds_max = 1.0;
    cs.max_points = 3000;
    if (doc.contains("settings")) {
        const json& st = doc["settings"];
        if (!st.is_object()) r.fail("settings", "must be an object");
        r.only(st, {"ds", "ds_min", "ds_max", "max_points"}, "settings.");
        r.step_settings(st, cs, 1e6);
    }
    if (doc.contains("branch_switching")) {
        if (!doc["branch_switching"].is_boolean()) r.fail("branch_switching", "must be true or false");
        s.branch_switching = doc["branch_switching"].get<bool>();
    }
    if (doc.contains("max_branches")) s.max_branches = r.integer(doc["max_branches"], "max_branches", 1, 100);
    const int branches = s.branch_switching ? s.max_branches : (s.direction == Direction::both ? 2 : 1);
    check_memory(r, "settings.max_points", double(cs.max_points) * branches, kBytesPerEquilibriumPoint,
                 "points (max_points " + std::to_string(cs.max_points) + " x " + std::to_string(branches) +
                     (branches == 1 ? " branch)" : " branches)"),
                 "lower settings.max_points or max_branches");
    return s;
}

RunSpec read_run_file(const std::filesystem::path& path) {
    return parse_run(read_json_file(path), source_name(path));
}

nlohmann::json read_run_document(const std::filesystem::path& path) { return read_json_file(path); }

std::string run_file_source(const std::filesystem::path& path) { return source_name(path); }

std::string run_document_kind(const nlohmann::json& doc) {
    return doc.is_object() && doc.contains("kind") && doc["kind"].is_string() ? doc["kind"].get<std::string>() : "";
}

void check_run_document(const json& doc, const std::string& source) { check_run_file_schema(doc, source); }

std::string run_file_kind(const std::filesystem::path& path) {
    try {
        const json doc = read_json_file(path);
        if (doc.is_object() && doc.contains("kind") && doc["kind"].is_string()) return doc["kind"].get<std::string>();
    } catch (const RunFileError&) {
    }
    return "";
}

}  // namespace f15::aircraft
