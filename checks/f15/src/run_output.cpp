#include "f15/aircraft/run_output.hpp"

#include <cstdio>
#include <sstream>

#include "f15/io/atomic_file.hpp"
#include "json_writer.hpp"

namespace f15::aircraft {
namespace {

using nlohmann::json;

model::ParamVector params_at(const RunResult& r, double lambda) {
    model::ParamVector p = r.start_params;
    p[r.spec.parameter] = lambda;
    return p;
}

}  // namespace

json branch_json(const RunResult& r) {
    json branches = json::array();
    for (std::size_t b = 0; b < r.branches.size(); ++b) {
        const auto& cb = r.branches[b];
        json points = json::array();
        for (const auto& pt : cb.branch.points) {
            points.push_back({{"parameter", pt.lambda},
                              {"state", vector_json(pt.u)},
                              {"params", vector_json(params_at(r, pt.lambda))},
                              {"eigenvalues", complex_list_json(pt.stability.eigenvalues)},
                              {"unstable", pt.stability.unstable},
                              {"stable", pt.stability.unstable == 0}});
        }
        branches.push_back({{"id", b}, {"origin", cb.origin}, {"stop_reason", cb.branch.stop_reason},
                            {"failed", cb.branch.failed}, {"warnings", cb.branch.warnings}, {"points", points}});
    }
    json j = {{"schema", "f15check-branch/1"},
              {"run", r.spec.name},
              {"parameter", std::string(model::kParamNames[r.spec.parameter])},
              {"variant", r.spec.variant.name},
              {"branches", branches}};
    // Only when the run file opted in to values beyond the physical ranges (physical_range.hpp).
    if (!r.spec.outside_physical_range.empty()) j["outside_physical_range"] = r.spec.outside_physical_range;
    return j;
}

json special_points_json(const RunResult& r) {
    json out = json::array();
    for (std::size_t b = 0; b < r.branches.size(); ++b) {
        for (const auto& sp : r.branches[b].branch.special) {
            json j = {{"type", engine::to_string(sp.type)},
                      {"branch", b},
                      {"parameter", {{"name", std::string(model::kParamNames[r.spec.parameter])}, {"value", sp.lambda}}},
                      {"state", vector_json(sp.u)},
                      {"params", vector_json(params_at(r, sp.lambda))},
                      {"eigenvalues", complex_list_json(sp.eigenvalues)},
                      {"unstable_before", sp.unstable_before},
                      {"unstable_after", sp.unstable_after},
                      {"note", sp.note}};
            if (sp.type == engine::PointType::HB) {
                j["frequency"] = sp.frequency;
                // null where not defined (the Jacobian not smooth at the point; the note says so)
                j["lyapunov1"] = std::isfinite(sp.lyapunov1) ? json(sp.lyapunov1) : json(nullptr);
            }
            if (sp.type == engine::PointType::BP) j["switch_direction"] = vector_json(sp.switch_direction);
            if (sp.type == engine::PointType::NS_fit) {
                j["eigenvalues_before"] = complex_list_json(sp.eigenvalues_before);
                j["eigenvalues_after"] = complex_list_json(sp.eigenvalues_after);
            }
            out.push_back(j);
        }
    }
    return out;
}

std::string branch_csv(const RunResult& r) {
    std::ostringstream os;
    os << "branch,point," << model::kParamNames[r.spec.parameter]
       << ",alpha,beta,p,q,r,theta,phi,V_over_1000,unstable,stable\n";
    char buf[64];
    for (std::size_t b = 0; b < r.branches.size(); ++b) {
        const auto& pts = r.branches[b].branch.points;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            os << b << ',' << i;
            std::snprintf(buf, sizeof buf, ",%.17g", pts[i].lambda);
            os << buf;
            for (int k = 0; k < 8; ++k) {
                std::snprintf(buf, sizeof buf, ",%.17g", pts[i].u[k]);
                os << buf;
            }
            os << ',' << pts[i].stability.unstable << ',' << (pts[i].stability.unstable == 0 ? 1 : 0) << '\n';
        }
    }
    return os.str();
}

void write_run_outputs(const RunResult& r, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    io::write_files_checked({{dir / "branch.json", branch_json(r).dump(1) + "\n"},
                                {dir / "special_points.json", special_points_json(r).dump(1) + "\n"},
                                {dir / "branch.csv", branch_csv(r)}});
}

}  // namespace f15::aircraft
