#include "f15/reports/auto_format.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "f15/io/atomic_file.hpp"

namespace f15::reports {
namespace {

int auto_type(engine::PointType t) {
    switch (t) {
        case engine::PointType::BP: return 1;
        case engine::PointType::LP: return 2;
        case engine::PointType::HB: return 3;
        case engine::PointType::EP: return 9;
        case engine::PointType::NS_fit: return -4;  // a user-defined point (UZ)
    }
    return 0;
}

std::string e19(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%19.10E", x);
    return buf;
}

struct Row {
    int branch, point, type, label;
    double lambda;
    Eigen::VectorXd u;
};

std::string row_text(const Row& r) {
    char head[40];
    std::snprintf(head, sizeof head, "%4d%6d%4d%5d", r.branch, r.point, r.type, r.label);
    std::string s = head;
    s += e19(r.lambda) + e19(r.u.norm());
    for (int k = 0; k < r.u.size(); ++k) s += e19(r.u[k]);
    return s + "\n";
}

}  // namespace

AutoFiles auto_files(const aircraft::RunResult& r) {
    AutoFiles f;
    std::ostringstream b, s, d;
    const std::string par = "PAR(" + std::to_string(r.spec.parameter + 1) + ")";
    b << "   0    PT  TY  LAB " << std::string(19 - par.size(), ' ') << par << "            L2-NORM";
    for (int k = 1; k <= 8; ++k) b << "               U(" << k << ")";
    b << "\n";
    int label = 0;
    for (std::size_t bi = 0; bi < r.branches.size(); ++bi) {
        const auto& br = r.branches[bi].branch;
        const int ibr = static_cast<int>(bi) + 1;
        d << "BR " << ibr << ": " << r.branches[bi].origin << "; " << br.stop_reason << "\n";
        std::size_t next_special = 0;
        for (std::size_t pi = 0; pi < br.points.size(); ++pi) {
            const auto& pt = br.points[pi];
            const int signed_pt = (pt.stability.unstable == 0 ? -1 : 1) * static_cast<int>(pi + 1);
            b << row_text({ibr, signed_pt, 0, 0, pt.lambda, pt.u});
            // Special points located after this point come next, labelled.
            while (next_special < br.special.size() && br.special[next_special].after_point <= static_cast<int>(pi)) {
                const auto& sp = br.special[next_special++];
                ++label;
                const bool stable = sp.unstable_after == 0;
                const int sp_pt = (stable ? -1 : 1) * static_cast<int>(pi + 1);
                b << row_text({ibr, sp_pt, auto_type(sp.type), label, sp.lambda, sp.u});
                // s-file block: IBR NTOT ITP LAB NFPR ISW NTPL NAR NROWPR NTST NCOL NPARX.
                char hdr[160];
                std::snprintf(hdr, sizeof hdr, "%6d%6d%6d%6d%6d%6d%8d%6d%8d%5d%5d%5d\n", ibr, sp_pt, auto_type(sp.type), label,
                              1, 1, 1, 9, 4, 0, 0, 8);
                s << hdr << "    " << e19(0.0);
                for (int k = 0; k < 8; ++k) s << e19(sp.u[k]) << ((k % 6 == 4) ? "\n    " : "");
                s << "\n";
                model::ParamVector p = r.start_params;
                p[r.spec.parameter] = sp.lambda;
                s << "    ";
                for (int k = 0; k < 8; ++k) s << e19(p[k]) << ((k % 7 == 6) ? "\n    " : "");
                s << "\n";
                d << "  LAB " << label << " " << engine::to_string(sp.type) << " at " << par << " = " << sp.lambda;
                if (!sp.note.empty()) d << " (" << sp.note << ")";
                d << "\n";
            }
        }
    }
    f.b = b.str();
    f.s = s.str();
    f.d = d.str();
    return f;
}

void write_auto_files(const aircraft::RunResult& r, const std::filesystem::path& dir) {
    const auto f = auto_files(r);
    std::filesystem::create_directories(dir);
    io::write_files_checked({{dir / ("b." + r.spec.name), f.b}, {dir / ("s." + r.spec.name), f.s},
                                {dir / ("d." + r.spec.name), f.d}});
}

std::vector<AutoLabel> read_auto_labels(const std::string& text) {
    std::vector<AutoLabel> out;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        if (line.size() < 19) continue;
        const int br = std::stoi(line.substr(0, 4)), ty = std::stoi(line.substr(10, 4)), lab = std::stoi(line.substr(14, 5));
        if (lab == 0) continue;
        out.push_back({br, ty, lab, std::stod(line.substr(19, 19))});
    }
    return out;
}

}  // namespace f15::reports
