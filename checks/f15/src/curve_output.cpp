#include "f15/aircraft/curve_output.hpp"

#include <cstdio>
#include <sstream>

#include "f15/aircraft/two_parameter_problem.hpp"
#include "f15/io/atomic_file.hpp"
#include "json_writer.hpp"

namespace f15::aircraft {
namespace {

using nlohmann::json;

// A JSON number, or null where the value is undefined (l1 beyond a BT point).
json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

model::ParamVector params_at(const CurveRunResult& r, double a, double b) {
    model::ParamVector p = r.held;
    for (const auto& [k, value] : {std::pair{r.first_parameter, a}, std::pair{r.spec.second_parameter, b}}) {
        if (k == kThrustDifference) p[model::kThrustLeftKlbf] = p[model::kThrustRightKlbf] + value;
        else p[k] = value;
    }
    return p;
}
bool hopf(const CurveRunResult& r) { return r.spec.start_type == engine::PointType::HB; }

}  // namespace

json curve_json(const CurveRunResult& r) {
    json curves = json::array();
    for (std::size_t c = 0; c < r.curves.size(); ++c) {
        json points = json::array();
        for (const auto& pt : r.curves[c].curve.points) {
            json j = {{"parameters", {pt.a, pt.b}},
                      {"state", vector_json(pt.u)},
                      {"params", vector_json(params_at(r, pt.a, pt.b))},
                      {"eigenvalues", complex_list_json(pt.eigenvalues)},
                      {"unstable", pt.unstable}};
            if (hopf(r)) {
                j["frequency"] = pt.frequency;
                j["kappa"] = pt.kappa;
                j["lyapunov1"] = number_or_null(pt.lyapunov1);
            } else {
                j["cusp_test"] = pt.cusp_test;
            }
            points.push_back(j);
        }
        curves.push_back({{"id", c}, {"origin", r.curves[c].origin}, {"stop_reason", r.curves[c].curve.stop_reason},
                          {"failed", r.curves[c].curve.failed}, {"points", points}});
    }
    json j = {{"schema", "f15check-curve/1"},
              {"run", r.spec.name},
              {"kind", engine::to_string(r.spec.start_type)},
              {"parameters", {curve_parameter_name(r.first_parameter), curve_parameter_name(r.spec.second_parameter)}},
              {"variant", r.start_run.variant.name},
              {"start", {{"run", r.spec.start_run},
                       {"type", engine::to_string(r.spec.start_type)},
                       {"parameter", {{"name", curve_parameter_name(r.first_parameter)}, {"value", r.start_point.lambda}}}}},
              {"curves", curves}};
    // Only when a run file opted in to values beyond the physical ranges (physical_range.hpp).
    if (!r.spec.outside_physical_range.empty()) j["outside_physical_range"] = r.spec.outside_physical_range;
    return j;
}

json curve_special_points_json(const CurveRunResult& r) {
    json out = json::array();
    const std::string na = curve_parameter_name(r.first_parameter), nb = curve_parameter_name(r.spec.second_parameter);
    for (std::size_t c = 0; c < r.curves.size(); ++c) {
        for (const auto& sp : r.curves[c].curve.special) {
            json j = {{"type", engine::to_string(sp.type)},
                      {"curve", c},
                      {"parameters", {{na, sp.point.a}, {nb, sp.point.b}}},
                      {"state", vector_json(sp.point.u)},
                      {"params", vector_json(params_at(r, sp.point.a, sp.point.b))},
                      {"eigenvalues", complex_list_json(sp.point.eigenvalues)},
                      {"note", sp.note}};
            if (hopf(r)) {
                j["frequency"] = sp.point.frequency;
                j["lyapunov1"] = number_or_null(sp.point.lyapunov1);
            }
            out.push_back(j);
        }
    }
    return out;
}

std::string curve_csv(const CurveRunResult& r) {
    std::ostringstream os;
    os << "curve,point," << curve_parameter_name(r.first_parameter) << ',' << curve_parameter_name(r.spec.second_parameter)
       << ",alpha,beta,p,q,r,theta,phi,V_over_1000,unstable,frequency,lyapunov1\n";
    char buf[64];
    for (std::size_t c = 0; c < r.curves.size(); ++c) {
        const auto& pts = r.curves[c].curve.points;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            os << c << ',' << i;
            for (double x : {pts[i].a, pts[i].b}) {
                std::snprintf(buf, sizeof buf, ",%.17g", x);
                os << buf;
            }
            for (int k = 0; k < 8; ++k) {
                std::snprintf(buf, sizeof buf, ",%.17g", pts[i].u[k]);
                os << buf;
            }
            os << ',' << pts[i].unstable;
            // A fold curve has no frequency or l1: empty, not 0 (which reads as a GH point).
            const bool hopf = r.spec.start_type == engine::PointType::HB;
            for (double x : {pts[i].frequency, pts[i].lyapunov1}) {
                if (hopf && std::isfinite(x)) {
                    std::snprintf(buf, sizeof buf, ",%.17g", x);
                    os << buf;
                } else {
                    os << ',';
                }
            }
            os << '\n';
        }
    }
    return os.str();
}

void write_curve_outputs(const CurveRunResult& r, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    io::write_files_checked({{dir / "curve.json", curve_json(r).dump(1) + "\n"},
                                {dir / "special_points.json", curve_special_points_json(r).dump(1) + "\n"},
                                {dir / "curve.csv", curve_csv(r)}});
}

}  // namespace f15::aircraft
