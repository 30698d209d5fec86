#include "f15/aircraft/auto_format.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "f15/aircraft/two_parameter_problem.hpp"
#include "f15/io/atomic_file.hpp"

namespace f15::aircraft {
namespace {

constexpr int kNdim = model::kStates;

// The constants block AUTO's STHD writes at the head of each branch of a b-file.
struct Constants {
    double rl0 = 0, rl1 = 0, a0 = 0, a1 = 0;  // parameter bounds; A0, A1: the norm's extent on the branch
    double epsl = 0, epsu = 0, epss = 0, ds = 0, dsmin = 0, dsmax = 0;
    int ips = 1, isw = 1, ntst = 0, ncol = 0, iad = 0, nmx = 0, mxbf = 0, itnw = 0, nwtn = 0;
    std::vector<int> icp;  // AUTO's 1-based parameter indices
};

// One s-file block's data (the row's branch, PT, type and label are filled in by the writer).
struct Solution {
    std::vector<double> times;           // NTPL values on [0, 1]; one 0 for an equilibrium
    std::vector<Eigen::VectorXd> states;  // U at each time
    std::vector<double> params;          // PAR(1..NPAR)
};

struct Row {
    bool stable = false;
    int type = 0;  // AUTO's TY code, 0 for a regular point
    std::vector<double> columns;
    std::function<Solution()> solution;  // for a labelled row
    std::string note;                    // for the d-file
};

struct Section {
    Constants constants;
    std::vector<std::string> column_names;
    std::vector<Row> rows;
    std::string origin, stop_reason;
    bool failed = false;
};

std::string printf_text(const char* format, double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, format, x);
    return buf;
}

std::string auto_int_field(const char* label, int width_label, int value, int width_value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%*s%*d", width_label, label, width_value, value);
    return buf;
}

// AUTO's WRITECOL: a name placed from column `at` (1-based; -1 centres it) of a 19-wide field.
std::string column_name(const std::string& name, int at) {
    if (at == -1) at = std::max(7 - (static_cast<int>(name.size()) - 1) / 2, 2);
    std::string col(static_cast<std::size_t>(at - 1), ' ');
    col += name;
    col.resize(std::max<std::size_t>(col.size(), 19), ' ');
    return col.substr(0, 19);
}

int equilibrium_type(engine::PointType t) {
    switch (t) {
        case engine::PointType::BP: return 1;
        case engine::PointType::LP: return 2;
        case engine::PointType::HB: return 3;
        case engine::PointType::EP: return 9;
        case engine::PointType::NS_fit: return -4;  // AUTO has no code: a user point (UZ)
    }
    return 0;
}

int cycle_type(engine::CyclePointType t) {
    switch (t) {
        case engine::CyclePointType::LPC: return 5;
        case engine::CyclePointType::BPC: return 6;
        case engine::CyclePointType::PD: return 7;
        case engine::CyclePointType::TR: return 8;
        case engine::CyclePointType::EP: return 9;
    }
    return 0;
}

int codim2_type(engine::Codim2Type t) {
    switch (t) {
        case engine::Codim2Type::BT: return -1;
        case engine::Codim2Type::CP: return -2;
        case engine::Codim2Type::ZH: return -3;
        case engine::Codim2Type::GH: return -32;
        case engine::Codim2Type::HH: return -4;  // AUTO has no code for a double Hopf: UZ
        case engine::Codim2Type::EP: return 9;
    }
    return 0;
}

std::string type_name(int code) {
    switch (code) {
        case 1: return "BP";
        case 2: return "LP";
        case 3: return "HB";
        case -4: return "UZ";
        case 5: return "LP(cycles)";
        case 6: return "BP(cycles)";
        case 7: return "PD";
        case 8: return "TR";
        case 9: return "EP";
        case -9: return "MX";
        case -1: return "BT";
        case -2: return "CP";
        case -3: return "ZH";
        case -32: return "GH";
    }
    return "?";
}

// Writes sections into the three files, numbering points per branch and labels per file.
class AutoWriter {
public:
    void add(int branch, Section sec) {
        auto& rows = sec.rows;
        if (rows.empty()) return;
        // AUTO labels a branch's first point EP and its last EP, or MX after a failure.
        if (rows.front().type == 0) rows.front().type = 9;
        if (rows.back().type == 0 || rows.back().type == 9) rows.back().type = sec.failed ? -9 : 9;
        header(sec);
        d_ << "BR " << branch << ": " << sec.origin << "; " << sec.stop_reason << "\n";
        const std::string par = sec.column_names.front();
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const Row& r = rows[i];
            const int pt = static_cast<int>(i % 9999) + 1;
            const int signed_pt = r.stable ? -pt : pt;
            const int lab = r.type == 0 ? 0 : ++label_;
            char head[40];
            std::snprintf(head, sizeof head, "%4d%6d%4d%5d", branch, signed_pt, r.type, lab);
            b_ << head;
            for (double x : r.columns) b_ << auto_number(x);
            b_ << "\n";
            if (lab == 0) continue;
            solution(branch, signed_pt, r.type, lab, sec.constants, r.solution());
            d_ << "  LAB " << lab << " " << type_name(r.type) << " at PT " << signed_pt << ", " << trim(par) << " = "
               << r.columns.front();
            if (!r.note.empty()) d_ << " (" << r.note << ")";
            d_ << "\n";
        }
    }
    AutoFiles files() const { return {b_.str(), s_.str(), d_.str()}; }

private:
    static std::string trim(const std::string& s) {
        const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
        return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    }

    void header(const Section& sec) {
        const Constants& c = sec.constants;
        b_ << "   0 " << printf_text("%12.4E", c.rl0) << printf_text("%12.4E", c.rl1) << printf_text("%12.4E", c.a0)
           << printf_text("%12.4E", c.a1) << "\n";
        auto real_line = [&](std::initializer_list<std::pair<const char*, double>> kv) {
            b_ << "   0";
            for (const auto& [k, v] : kv) {
                char buf[40];
                std::snprintf(buf, sizeof buf, "%8s%11.4E", k, v);
                b_ << buf;
            }
            b_ << "\n";
        };
        auto int_line = [&](std::initializer_list<std::pair<const char*, int>> kv, int first_label_width, int first_value_width,
                            int firsts) {
            b_ << "   0";
            int i = 0;
            for (const auto& [k, v] : kv) {
                const bool first = i++ < firsts;
                b_ << auto_int_field(k, first ? first_label_width : 8, v, first ? first_value_width : 4);
            }
            b_ << "\n";
        };
        real_line({{"EPSL=", c.epsl}, {"EPSU =", c.epsu}, {"EPSS =", c.epss}});
        real_line({{"DS  =", c.ds}, {"DSMIN=", c.dsmin}, {"DSMAX=", c.dsmax}});
        int_line({{"NDIM=", kNdim}, {"IPS =", c.ips}, {"IRS =", 0}, {"ILP =", 1}}, 8, 4, 0);
        int_line({{"NTST=", c.ntst}, {"NCOL=", c.ncol}, {"IAD =", c.iad}, {"ISP =", 1}}, 8, 4, 0);
        int_line({{"ISW =", c.isw}, {"IPLT=", 0}, {"NBC =", 0}, {"NINT=", 0}}, 8, 4, 0);
        int_line({{" NMX=", c.nmx}, {"NPR=", 0}, {"MXBF=", c.mxbf}, {"IID =", 0}, {"IADS=", 1}}, 7, 5, 2);
        int_line({{"ITMX=", 8}, {"ITNW=", c.itnw}, {"NWTN=", c.nwtn}, {"JAC =", 1}, {"  NUZR=", 0}}, 8, 4, 0);
        // AUTO's spacing: "parameter:       " / "parameters:      ", "parameter:  " / "parameters: ".
        auto icp_line = [&](const char* what, const char* one, const char* several) {
            b_ << "   0   " << what << (c.icp.size() == 1 ? one : several);
            for (int p : c.icp) b_ << "   " << p;
            b_ << "\n";
        };
        icp_line("User-specified parameter", ":       ", "s:      ");
        icp_line("Active continuation parameter", ":  ", "s: ");
        b_ << "   0\n   0    PT  TY  LAB ";
        for (const auto& n : sec.column_names) b_ << n;
        b_ << "\n";
    }

    void solution(int branch, int pt, int type, int lab, const Constants& c, const Solution& sol) {
        const int ntpl = static_cast<int>(sol.times.size());
        const int npar = static_cast<int>(sol.params.size());
        const int nrowpr = (kNdim / 7 + 1) * ntpl + (npar + 6) / 7;
        char hdr[160];
        std::snprintf(hdr, sizeof hdr, "%6d%6d%6d%6d%6d%6d%8d%6d%8d%5d%5d%5d%5d%5d%5d%5d\n", branch, pt, type, lab,
                      static_cast<int>(c.icp.size()), c.isw, ntpl, kNdim + 1, nrowpr, c.ntst, c.ncol, npar, 0, kNdim, c.ips, 0);
        s_ << hdr;
        // Each time: t and U(1..6) on one line, U(7..) seven a line (AUTO's WRTBV8/WRTSP8).
        for (int j = 0; j < ntpl; ++j) {
            s_ << "    " << auto_number(sol.times[j]);
            const auto& u = sol.states[j];
            for (int k = 0; k < kNdim; ++k) {
                s_ << auto_number(u[k]);
                if (k == 5 || (k > 5 && (k - 6) % 7 == 6) || k == kNdim - 1) s_ << (k == kNdim - 1 ? "\n" : "\n    ");
            }
        }
        for (int k = 0; k < npar; ++k) {
            if (k % 7 == 0) s_ << "    ";
            s_ << auto_number(sol.params[k]);
            if (k % 7 == 6 || k == npar - 1) s_ << "\n";
        }
    }

    std::ostringstream b_, s_, d_;
    int label_ = 0;
};

Solution equilibrium_solution(const Eigen::VectorXd& u, std::vector<double> params) {
    return {{0.0}, {u}, std::move(params)};
}

void set_extent(Section& sec) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& r : sec.rows) {
        lo = std::min(lo, r.columns[1]);
        hi = std::max(hi, r.columns[1]);
    }
    sec.constants.a0 = std::isfinite(lo) ? lo : 0.0;
    sec.constants.a1 = std::isfinite(hi) ? hi : 0.0;
}

bool same_point(const Eigen::VectorXd& u1, double l1, const Eigen::VectorXd& u2, double l2) {
    return std::abs(l1 - l2) <= 1e-12 * (1 + std::abs(l1)) && (u1 - u2).norm() <= 1e-12 * (1 + u1.norm());
}

std::vector<std::string> state_columns(const char* par, bool maxima) {
    std::vector<std::string> names = {column_name(par, 4), column_name("L2-NORM", 4)};
    for (int k = 1; k <= kNdim; ++k)
        names.push_back(maxima ? column_name("MAX U(" + std::to_string(k) + ")", 4) : column_name("U(" + std::to_string(k) + ")", 6));
    return names;
}

}  // namespace

std::string auto_number(double x) {
    // printf gives a two-digit exponent at least; AUTO writes three.
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10E", x);
    std::string s = buf;
    const auto e = s.find('E');
    if (e != std::string::npos && s.size() - e == 4) s.insert(e + 2, "0");
    if (s.size() < 19) s.insert(0, 19 - s.size(), ' ');
    return s;
}

AutoFiles auto_files(const aircraft::RunResult& r) {
    AutoWriter w;
    const int p = r.spec.parameter;
    const std::string par = "PAR(" + std::to_string(p + 1) + ")";
    const auto& s = r.spec.settings;
    auto params_at = [&](double lambda) {
        model::ParamVector q = r.start_params;
        q[p] = lambda;
        return std::vector<double>(q.data(), q.data() + q.size());
    };
    for (std::size_t bi = 0; bi < r.branches.size(); ++bi) {
        const auto& br = r.branches[bi].branch;
        Section sec;
        sec.constants = {r.spec.range_min, r.spec.range_max, 0, 0, s.newton_tolerance, s.newton_tolerance, s.locate_tolerance,
                         s.ds, s.ds_min, s.ds_max, 1, 1, 0, 0, 0, s.max_points, r.spec.max_branches, s.newton_max_iterations,
                         s.fast_iterations, {p + 1}};
        sec.column_names = state_columns(par.c_str(), false);
        sec.origin = r.branches[bi].origin;
        sec.stop_reason = br.stop_reason;
        sec.failed = br.failed;
        auto row = [&](bool stable, int type, const Eigen::VectorXd& u, double lambda, const std::string& note) {
            Row x;
            x.stable = stable;
            x.type = type;
            x.columns = {lambda, u.norm()};
            for (int k = 0; k < kNdim; ++k) x.columns.push_back(u[k]);
            x.solution = [u, q = params_at(lambda)] { return equilibrium_solution(u, q); };
            x.note = note;
            return x;
        };
        std::size_t next = 0;
        for (std::size_t pi = 0; pi < br.points.size(); ++pi) {
            const auto& pt = br.points[pi];
            sec.rows.push_back(row(pt.stability.unstable == 0, 0, pt.u, pt.lambda, ""));
            // The special points located after this point, each a row of its own.
            while (next < br.special.size() && br.special[next].after_point <= static_cast<int>(pi)) {
                const auto& sp = br.special[next++];
                if (sp.type == engine::PointType::EP && pi + 1 == br.points.size() && same_point(sp.u, sp.lambda, pt.u, pt.lambda)) {
                    sec.rows.back().note = sp.note;  // the end is the last point: it takes the label
                    continue;
                }
                sec.rows.push_back(row(sp.unstable_after == 0, equilibrium_type(sp.type), sp.u, sp.lambda, sp.note));
            }
        }
        set_extent(sec);
        w.add(static_cast<int>(bi) + 1, std::move(sec));
    }
    return w.files();
}

AutoFiles auto_files(const aircraft::CycleRunResult& r) {
    AutoWriter w;
    const int p = r.spec.equilibrium.parameter;
    const auto& s = r.spec.settings;
    Section sec;
    sec.constants = {r.spec.range_min, r.spec.range_max, 0, 0, s.newton_tolerance, s.newton_tolerance, s.locate_tolerance,
                     s.ds, s.ds_min, s.ds_max, 2, 1, s.ntst, s.ncol, s.adapt_every, s.max_points, 0, s.newton_max_iterations,
                     s.fast_iterations, {p + 1, 11}};
    sec.column_names = state_columns(("PAR(" + std::to_string(p + 1) + ")").c_str(), true);
    sec.column_names.push_back(column_name("PERIOD", 5));
    const std::string at = " at PAR(" + std::to_string(p + 1) + ") = ";
    sec.origin = r.spec.parent       ? "cycles from the " + r.spec.start.type_name + " point of " + r.spec.start.run + at +
                                           printf_text("%.10g", r.start_point.orbit.lambda)
                 : r.spec.simulation ? "cycles from the limit cycle of the simulation " + r.spec.start.run + at +
                                           printf_text("%.10g", r.start_point.orbit.lambda)
                                     : "cycles from the Hopf point" + at + printf_text("%.10g", r.hopf.lambda);
    sec.stop_reason = r.family.stop_reason;
    sec.failed = r.family.failed;
    auto row = [&](const engine::Orbit& o, int type, const std::string& note) {
        const auto& nodes = o.profile.nodes;
        const int m = s.ncol, n = o.profile.intervals();
        std::vector<double> times;
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < m; ++k) times.push_back(o.profile.node_time(j, k, m));
        times.push_back(o.profile.mesh.back());
        // AUTO's L2-NORM of an orbit: sqrt of the integral of |u(t)|^2 over [0, 1] (trapezoids on the nodes).
        double integral = 0.0;
        for (std::size_t j = 0; j + 1 < times.size(); ++j)
            integral += 0.5 * (times[j + 1] - times[j]) * (nodes.col(j).squaredNorm() + nodes.col(j + 1).squaredNorm());
        Row x;
        x.stable = o.stability.stable();
        x.type = type;
        x.columns = {o.lambda, std::sqrt(integral)};
        for (int k = 0; k < kNdim; ++k) x.columns.push_back(nodes.row(k).maxCoeff());
        x.columns.push_back(o.period);
        model::ParamVector q = r.params;
        q[p] = o.lambda;
        std::vector<double> params(q.data(), q.data() + q.size());
        params.resize(11, 0.0);
        params[10] = o.period;  // PAR(11): the period, as AUTO keeps it
        x.solution = [times, nodes, params] {
            Solution sol{times, {}, params};
            for (int j = 0; j < nodes.cols(); ++j) sol.states.push_back(nodes.col(j));
            return sol;
        };
        x.note = note;
        return x;
    };
    const auto& fam = r.family;
    std::size_t next = 0;
    for (std::size_t i = 0; i < fam.orbits.size(); ++i) {
        sec.rows.push_back(row(fam.orbits[i], 0, ""));
        while (next < fam.special.size() && fam.special[next].after_point <= static_cast<int>(i)) {
            const auto& sp = fam.special[next++];
            if (sp.type == engine::CyclePointType::EP && i + 1 == fam.orbits.size() &&
                std::abs(sp.orbit.lambda - fam.orbits[i].lambda) <= 1e-12 * (1 + std::abs(sp.orbit.lambda)) &&
                std::abs(sp.orbit.period - fam.orbits[i].period) <= 1e-12 * (1 + sp.orbit.period)) {
                sec.rows.back().note = sp.note;
                continue;
            }
            sec.rows.push_back(row(sp.orbit, cycle_type(sp.type), sp.note));
        }
    }
    set_extent(sec);
    w.add(1, std::move(sec));
    return w.files();
}

AutoFiles auto_files(const aircraft::CurveRunResult& r) {
    AutoWriter w;
    const int a = r.first_parameter, b = r.spec.second_parameter;
    // thrust_difference has no PAR of its own: PAR(9) stands for it (left minus right, klbf).
    auto icp = [](int index) { return index + 1; };
    const bool difference = a == aircraft::kThrustDifference || b == aircraft::kThrustDifference;
    const auto& s = r.spec.settings;
    auto params_at = [&](double va, double vb) {
        model::ParamVector q = r.held;
        std::vector<double> out(q.data(), q.data() + q.size());
        if (difference) out.push_back(0.0);
        for (const auto& [index, v] : {std::pair{a, va}, std::pair{b, vb}}) {
            out[index] = v;
            if (index == aircraft::kThrustDifference) {
                out[model::kThrustLeftKlbf] = 0.5 * (q[model::kTotalThrustKlbf] + v);
                out[model::kThrustRightKlbf] = 0.5 * (q[model::kTotalThrustKlbf] - v);
            }
        }
        return out;
    };
    for (std::size_t ci = 0; ci < r.curves.size(); ++ci) {
        const auto& cv = r.curves[ci].curve;
        Section sec;
        sec.constants = {r.spec.range_min, r.spec.range_max, 0, 0, s.newton_tolerance, s.newton_tolerance, s.locate_tolerance,
                         s.ds, s.ds_min, s.ds_max, 1, 2, 0, 0, 0, s.max_points, 0, s.newton_max_iterations, s.fast_iterations,
                         {icp(a), icp(b)}};
        sec.column_names = state_columns(("PAR(" + std::to_string(icp(a)) + ")").c_str(), false);
        sec.column_names.push_back(column_name("PAR(" + std::to_string(icp(b)) + ")", 4));
        sec.origin = std::string(engine::to_string(cv.kind)) + " curve, " + r.curves[ci].origin +
                     (difference ? "; PAR(9) is thrust_difference (left minus right engine, klbf)" : "");
        sec.stop_reason = cv.stop_reason;
        sec.failed = cv.failed;
        auto row = [&](const engine::CurvePoint& c, int type, const std::string& note) {
            Row x;
            x.stable = c.unstable == 0;
            x.type = type;
            x.columns = {c.a, c.u.norm()};
            for (int k = 0; k < kNdim; ++k) x.columns.push_back(c.u[k]);
            x.columns.push_back(c.b);
            x.solution = [u = c.u, q = params_at(c.a, c.b)] { return equilibrium_solution(u, q); };
            x.note = note;
            return x;
        };
        std::size_t next = 0;
        for (std::size_t i = 0; i < cv.points.size(); ++i) {
            const auto& pt = cv.points[i];
            sec.rows.push_back(row(pt, 0, ""));
            while (next < cv.special.size() && cv.special[next].after_point <= static_cast<int>(i)) {
                const auto& sp = cv.special[next++];
                if (sp.type == engine::Codim2Type::EP && i + 1 == cv.points.size() &&
                    std::abs(sp.point.a - pt.a) <= 1e-12 * (1 + std::abs(pt.a)) && std::abs(sp.point.b - pt.b) <= 1e-12 * (1 + std::abs(pt.b))) {
                    sec.rows.back().note = sp.note;
                    continue;
                }
                sec.rows.push_back(row(sp.point, codim2_type(sp.type), sp.note));
            }
        }
        set_extent(sec);
        w.add(static_cast<int>(ci) + 1, std::move(sec));
    }
    return w.files();
}

void write_auto_files(const AutoFiles& f, const std::string& name, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    io::write_files_checked({{dir / ("b." + name), f.b}, {dir / ("s." + name), f.s}, {dir / ("d." + name), f.d}});
}

std::vector<AutoLabel> read_auto_labels(const std::string& text) {
    std::vector<AutoLabel> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        AutoLabel l{};
        if (!(fields >> l.branch) || l.branch == 0) continue;  // "   0": a header line
        fields >> l.point >> l.type >> l.label >> l.parameter;
        if (fields && l.label != 0) out.push_back(l);
    }
    return out;
}

}  // namespace f15::aircraft
