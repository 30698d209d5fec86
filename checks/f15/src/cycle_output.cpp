#include "f15/aircraft/cycle_output.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "f15/io/atomic_file.hpp"
#include "json_writer.hpp"

namespace f15::aircraft {
namespace {

using nlohmann::json;

model::ParamVector params_at(const CycleRunResult& r, double lambda) {
    model::ParamVector p = r.params;
    p[r.spec.equilibrium.parameter] = lambda;
    return p;
}
std::string parameter_name(const CycleRunResult& r) { return std::string(model::kParamNames[r.spec.equilibrium.parameter]); }

json orbit_fields(const CycleRunResult& r, const engine::Orbit& o) {
    const auto [lo, hi] = orbit_extent(o);
    return {{"parameter", o.lambda},
            {"period", o.period},
            {"min", vector_json(lo)},
            {"max", vector_json(hi)},
            {"multipliers", complex_list_json(o.stability.multipliers)},
            {"stable", o.stability.stable()},
            {"unstable", o.stability.unstable},
            {"trivial_multiplier_error", o.stability.trivial_error},
            {"error_estimate", o.error_estimate}};
    (void)r;
}

}  // namespace

std::pair<engine::Vector, engine::Vector> orbit_extent(const engine::Orbit& o) {
    return {o.profile.nodes.rowwise().minCoeff(), o.profile.nodes.rowwise().maxCoeff()};
}

json orbits_json(const CycleRunResult& r) {
    json orbits = json::array();
    for (const auto& o : r.family.orbits) orbits.push_back(orbit_fields(r, o));
    json j = {{"schema", "f15check-orbits/1"},
              {"run", r.spec.name},
              {"parameter", parameter_name(r)},
              {"variant", r.variant_name},
              {"ntst", r.spec.settings.ntst},
              {"ncol", r.spec.settings.ncol},
              {"hopf", {{"parameter", r.hopf.lambda}, {"state", vector_json(r.hopf.u)}, {"frequency", r.hopf.frequency},
                        {"lyapunov1", r.hopf.lyapunov1}}},
              {"stop_reason", r.family.stop_reason},
              {"failed", r.family.failed},
              {"orbits", orbits}};
    // Where the family starts: its Hopf point, the parent family's PD or BPC (with "hopf" then
    // the parent's own Hopf point), or a simulation's limit cycle (no Hopf point: "hopf" null).
    if (r.spec.parent)
        j["start"] = {{"type", r.spec.start.type_name}, {"run", r.spec.start.run}, {"parameter", r.start_point.orbit.lambda},
                      {"period", r.start_point.orbit.period}, {"side", r.spec.start.side}};
    else if (r.spec.simulation)
        j["start"] = {{"type", "limit_cycle"}, {"simulation", r.spec.start.run}, {"parameter", r.start_point.orbit.lambda},
                      {"period", r.start_point.orbit.period}};
    else
        j["start"] = {{"type", "HB"}, {"run", r.spec.start.run}, {"parameter", r.hopf.lambda}};
    if (r.spec.equilibrium_run().empty()) j["hopf"] = nullptr;
    // Only when a run file opted in to values beyond the physical ranges (physical_range.hpp).
    if (!r.spec.outside_physical_range.empty()) j["outside_physical_range"] = r.spec.outside_physical_range;
    return j;
}

json cycle_special_points_json(const CycleRunResult& r) {
    json out = json::array();
    for (const auto& sp : r.family.special) {
        json j = orbit_fields(r, sp.orbit);
        j.erase("parameter");
        j["type"] = engine::to_string(sp.type);
        j["orbit"] = sp.after_point;
        j["parameter"] = {{"name", parameter_name(r)}, {"value", sp.orbit.lambda}};
        j["state"] = vector_json(sp.orbit.profile.nodes.col(0));
        j["params"] = vector_json(params_at(r, sp.orbit.lambda));
        j["unstable_before"] = sp.unstable_before;
        j["unstable_after"] = sp.unstable_after;
        j["note"] = sp.note;
        // LPC, PD, TR, BPC: the location's tolerance in the parameter and the parameter's
        // discretisation error it is tied to (engine::CycleSpecialPoint); null for an EP.
        if (sp.type == engine::CyclePointType::EP) {
            j["location_tolerance"] = nullptr;
            j["parameter_error_estimate"] = nullptr;
        } else {
            j["location_tolerance"] = sp.location_tolerance;
            j["parameter_error_estimate"] = std::isfinite(sp.parameter_error) ? json(sp.parameter_error) : json(nullptr);
        }
        const int m = r.spec.settings.ncol;
        json t = json::array(), states = json::array();
        for (int c = 0; c < sp.orbit.profile.nodes.cols(); ++c) {
            const int jj = std::min(c / m, sp.orbit.profile.intervals() - 1);
            t.push_back(sp.orbit.period * sp.orbit.profile.node_time(jj, c - jj * m, m));
            states.push_back(vector_json(sp.orbit.profile.nodes.col(c)));
        }
        j["profile"] = {{"t", t}, {"states", states}};
        out.push_back(j);
    }
    return out;
}

std::string orbits_csv(const CycleRunResult& r) {
    static const char* names[8] = {"alpha", "beta", "p", "q", "r", "theta", "phi", "V_over_1000"};
    std::ostringstream os;
    os << "orbit," << parameter_name(r) << ",period,stable,unstable";
    for (const char* n : names) os << ",min_" << n << ",max_" << n;
    os << '\n';
    char buf[64];
    for (std::size_t i = 0; i < r.family.orbits.size(); ++i) {
        const auto& o = r.family.orbits[i];
        const auto [lo, hi] = orbit_extent(o);
        os << i;
        std::snprintf(buf, sizeof buf, ",%.17g,%.17g", o.lambda, o.period);
        os << buf << ',' << (o.stability.stable() ? 1 : 0) << ',' << o.stability.unstable;
        for (int k = 0; k < 8; ++k) {
            std::snprintf(buf, sizeof buf, ",%.17g,%.17g", lo[k], hi[k]);
            os << buf;
        }
        os << '\n';
    }
    return os.str();
}

void write_cycle_outputs(const CycleRunResult& r, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    io::write_files_checked({{dir / "orbits.json", orbits_json(r).dump(1) + "\n"},
                                {dir / "special_points.json", cycle_special_points_json(r).dump(1) + "\n"},
                                {dir / "orbits.csv", orbits_csv(r)}});
}

}  // namespace f15::aircraft
