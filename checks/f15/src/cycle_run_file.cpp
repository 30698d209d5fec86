// Parsing of periodic-orbit run files (kind "periodic"; see cycle_run.hpp); errors name the file and
// the field, as for the other run files.
#include <nlohmann/json.hpp>
#include <tuple>

#include "f15/aircraft/cycle_run.hpp"
#include "f15/aircraft/physical_range.hpp"
#include "f15/aircraft/settled_orbit.hpp"
#include "json_reader.hpp"

namespace f15::aircraft {

namespace {

// The family's range (the caller set its default) and settings.
void read_family_settings(const JsonReader& r, const json& doc, CycleRunSpec& s) {
    if (doc.contains("range")) {
        std::tie(s.range_min, s.range_max) = r.range(doc["range"], "range");
        r.physical(s.equilibrium.parameter, s.range_min, "range[0]", s.outside_physical_range);
        r.physical(s.equilibrium.parameter, s.range_max, "range[1]", s.outside_physical_range);
    }
    if (s.start.near < s.range_min || s.start.near > s.range_max)
        r.fail("start.near", std::to_string(s.start.near) + " lies outside range [" + std::to_string(s.range_min) + ", " +
                                 std::to_string(s.range_max) + "]");
    auto& cs = s.settings;
    cs.lambda_min = s.range_min;
    cs.lambda_max = s.range_max;
    cs.ds = 0.5;
    cs.ds_max = 2.0;
    cs.max_points = 200;
    cs.period_max = 200.0;
    if (doc.contains("settings")) {
        const json& st = doc["settings"];
        if (!st.is_object()) r.fail("settings", "must be an object");
        r.only(st, {"ntst", "ncol", "ds", "ds_min", "ds_max", "max_points", "period_max", "adapt_every"}, "settings.");
        if (st.contains("ntst")) cs.ntst = r.integer(st["ntst"], "settings.ntst", 4, 1000);
        if (st.contains("ncol")) cs.ncol = r.integer(st["ncol"], "settings.ncol", 2, 7);
        if (st.contains("period_max")) cs.period_max = r.number(st["period_max"], "settings.period_max", 1e-3, 1e6);
        if (st.contains("adapt_every")) cs.adapt_every = r.integer(st["adapt_every"], "settings.adapt_every", 1, 1e6);
        r.step_settings(st, cs, 1e5);
    }
    check_memory(r, "settings.max_points", double(cs.max_points) * (cs.ntst * cs.ncol + 1), kBytesPerOrbitNode,
                 "collocation nodes (max_points " + std::to_string(cs.max_points) + " orbits of ntst*ncol+1 = " +
                     std::to_string(cs.ntst * cs.ncol + 1) + ")",
                 "lower settings.max_points, ntst or ncol");
}

// "start": {"type": "limit_cycle", "simulation": PATH, "parameter": NAME, "direction": ...}: the
// simulation file (PATH relative to this file's folder) is read here; it is integrated when the
// run computes.
void read_limit_cycle_start(const JsonReader& r, const json& start, const std::filesystem::path& dir, CycleRunSpec& s) {
    r.only(start, {"type", "simulation", "parameter", "direction"}, "start.");
    const std::string file = r.string(r.need(start, "simulation", "start."), "start.simulation");
    const std::filesystem::path path = dir / file;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) r.fail("start.simulation", "no simulation file " + path.string());
    try {
        s.simulation = std::make_shared<const SimulationSpec>(read_simulation_file(path));
    } catch (const std::exception& e) {
        r.fail("start.simulation", std::string("the simulation cannot be used: ") + e.what());
    }
    s.start.type_name = "limit_cycle";
    s.start.run = s.simulation->name;
    s.direction = r.string(r.need(start, "direction", "start."), "start.direction") == "decreasing" ? -1 : +1;
    // The family lives in the equilibrium problem of the simulation's model at the parameters it
    // ends with; `equilibrium` describes that problem (no equilibrium run is computed).
    s.equilibrium.name = s.simulation->name;
    s.equilibrium.source = s.simulation->source;
    s.equilibrium.variant = s.simulation->variant;
    s.equilibrium.variant_name = s.simulation->variant.name;
    s.equilibrium.parameter = parameter_index(r.string(r.need(start, "parameter", "start."), "start.parameter"), "start.parameter");
    s.equilibrium.start_params = params_at_end(*s.simulation);
    // The default range: the parameter's physical range.
    const auto& physical = kPhysicalRanges[s.equilibrium.parameter];
    s.range_min = physical.lo;
    s.range_max = physical.hi;
    s.start.near = s.equilibrium.start_params[s.equilibrium.parameter];
    for (const auto& f : s.simulation->outside_physical_range) s.outside_physical_range.push_back(file + ": " + f);
}

}  // namespace

CycleRunSpec parse_cycle_run(const json& doc, const std::string& source, const std::filesystem::path& dir,
                             const std::vector<std::filesystem::path>& chain) {
    check_run_file_schema(doc, source);
    const JsonReader r(source, allows_outside_physical_range(doc));
    if (!doc.is_object()) r.fail("(top level)", "must be a JSON object");
    r.only(doc, {"schema", "name", "description", "claims", "kind", "start", "range", "settings", kAllowOutsidePhysicalRange}, "");
    if (r.string(r.need(doc, "schema", ""), "schema") != "f15check-run/1") r.fail("schema", "must be \"f15check-run/1\"");
    const std::string kind = r.string(r.need(doc, "kind", ""), "kind");
    if (kind != "periodic") r.fail("kind", "\"" + kind + "\" is not a periodic-orbit run (allowed: periodic)");
    CycleRunSpec s;
    s.source = source;
    r.header(doc, s.name, s.description, s.claims);
    const json& start = r.need(doc, "start", "");
    if (start.is_object() && start.value("type", json()) == "limit_cycle") {
        read_limit_cycle_start(r, start, dir, s);
        read_family_settings(r, doc, s);
        return s;
    }
    s.start = read_special_point_ref(r, doc, {"HB", "PD", "BPC", "limit_cycle"});  // limit_cycle: above
    const std::filesystem::path start_file = dir / (s.start.run + ".json");
    std::error_code ec;  // a name the file system refuses (too long, say) is just not there
    const bool periodic_start = s.start.type_name != "HB";
    if (!std::filesystem::exists(start_file, ec))
        r.fail("start.run", std::string("no ") + (periodic_start ? "periodic" : "equilibrium") + " run file " + start_file.string());
    if (periodic_start) {
        // A chain of periodic starts ends at a Hopf point; one that comes back to a file of the
        // chain would never end.
        const auto canonical = std::filesystem::weakly_canonical(start_file, ec);
        for (const auto& earlier : chain)
            if (earlier == canonical)
                r.fail("start.run", "\"" + s.start.run + "\" is already in the chain of periodic starts that leads here (a loop)");
        const json parent = read_json_file(start_file);
        const std::string parent_kind = parent.is_object() && parent.contains("kind") && parent["kind"].is_string()
                                            ? parent["kind"].get<std::string>() : std::string("(no kind)");
        if (parent_kind != "periodic")
            r.fail("start.run", "\"" + s.start.run + "\" is a run of kind " + parent_kind + "; a " + s.start.type_name +
                                    " start needs a periodic run");
        std::vector<std::filesystem::path> longer = chain;
        longer.push_back(canonical);
        try {
            s.parent = std::make_shared<const CycleRunSpec>(parse_cycle_run(parent, source_name(start_file), dir, longer));
        } catch (const RunFileError& e) {
            r.fail("start.run", std::string("the periodic run cannot be used: ") + e.what());
        }
        s.equilibrium = s.parent->equilibrium;
        s.outside_physical_range = s.parent->outside_physical_range;
    } else {
        try {
            s.equilibrium = read_run_file(start_file);
        } catch (const RunFileError& e) {
            r.fail("start.run", std::string("the equilibrium run cannot be used: ") + e.what());
        }
    }
    // The equilibrium run's values beyond the physical ranges are the family's too.
    if (!periodic_start)
        for (const auto& f : s.equilibrium.outside_physical_range) s.outside_physical_range.push_back(s.start.run + ".json: " + f);
    s.range_min = periodic_start ? s.parent->range_min : s.equilibrium.range_min;
    s.range_max = periodic_start ? s.parent->range_max : s.equilibrium.range_max;
    read_family_settings(r, doc, s);
    return s;
}

CycleRunSpec read_cycle_run_file(const std::filesystem::path& path) {
    std::error_code ec;
    std::vector<std::filesystem::path> chain;
    if (path != "-") chain.push_back(std::filesystem::weakly_canonical(path, ec));
    return parse_cycle_run(read_json_file(path), source_name(path), path == "-" ? std::filesystem::path(".") : path.parent_path(), chain);
}

}  // namespace f15::aircraft
