// `f15check bless` rewrites the pinned baselines from a fresh run and prints what moved;
// `f15check drift` recomputes (optionally with a model edit: a variant's change applied to every
// run, or a literal's rejected candidate) and prints every quantity that moved beyond its
// tolerance: one line per moved special point or event (the claims it touches first, its parameter
// or time, how many times its tolerance it moved, the largest relative move of its state and
// eigenvalues), and with `--verbose` every moved component, old and new; `--sensitivity`
// tabulates the effect of every rejected candidate of the spec's ambiguity table on the claims.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

#include "commands.hpp"
#include "f15/golden/baselines.hpp"
#include "f15/golden/calibration.hpp"
#include "f15/model/fast_model.hpp"
#include "f15/golden/scorecard.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "f15/io/atomic_file.hpp"

namespace f15::cli {
namespace {

std::string joined(const std::vector<std::string>& parts, const char* separator) {
    std::string s;
    for (const auto& p : parts) s += (s.empty() ? "" : separator) + p;
    return s;
}

std::string number(const char* format, double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, format, x);
    return buf;
}

// One line per moved special point or event (golden::drift_points): what a reviewer reads first.
//   [claims E1,E8] moved low_alpha_elevator: HB 1 (branch 1) at parameter -3.25: 12.5 x its
//   tolerance (state[2]); state 3.1e-06, eigenvalues 2e-05 relative
//   [claims S2] moved spin_rudder_antispin: recovery 1 at t = 8.915 s: 2.36e+03 x its tolerance
//   (time); state 0.56 relative
void print_drift_points(const std::vector<golden::DriftItem>& items, std::ostream& out) {
    for (const auto& p : golden::drift_points(items)) {
        out << "  [" << (p.claims.empty() ? "no claim" : "claims " + joined(p.claims, ",")) << "] ";
        if (p.fragile) out << "FRAGILE ";
        if (!p.notes.empty()) out << "CHANGED " << p.point << ": " << joined(p.notes, "; ") << (p.location_name.empty() ? "" : "; ");
        if (!p.location_name.empty()) {
            out << "moved " << p.point << (p.location_name == "t" ? " at t = " : " at parameter ") << number("%.10g", p.location)
                << (p.location_name == "t" ? " s" : "") << ": " << number("%.3g", p.times_tolerance) << " x its tolerance ("
                << p.worst_component << "); state " << number("%.2g", p.state_move);
            if (p.section == "equilibria") out << ", eigenvalues " << number("%.2g", p.eigenvalue_move);  // pinned there only
            out << " relative";
        }
        if (p.fragile) out << " (fragile at bless: " << p.fragile_reason << ")";
        out << "\n";
    }
}

// Every moved component, old and new (--verbose; the format drift has always printed).
void print_drift(const std::vector<golden::DriftItem>& items, std::ostream& out) {
    for (const auto& d : items) {
        std::string claims;
        for (const auto& c : d.claims) claims += (claims.empty() ? "" : ",") + c;
        char buf[160];
        if (d.note.empty()) {
            std::snprintf(buf, sizeof buf, "%.10g -> %.10g (change %.3g, tolerance %.1g)", d.old_value, d.new_value,
                          d.new_value - d.old_value, d.tolerance);
            out << "  moved  " << d.what << ": " << buf;
        } else {
            out << "  CHANGED " << d.what << ": " << d.note;
        }
        out << (claims.empty() ? "" : "  [claims " + claims + "]") << "\n";
    }
}

// A named variant's change, applied on top of each run's own variant.
golden::ModelEdit edit_for_variant(const std::string& name) {
    const model::ModelVariant target = model::variant_by_name(name);  // validates the name
    return [target](model::ModelVariant& v) {
        v.name = target.name;
        if (target.cmq == model::PitchDampingFit::baumann_old) v.cmq = target.cmq;
        if (target.cndr_corrected) v.cndr_corrected = true;
        if (target.name == "mcdonnell_1990_real_literals") v.round_literals_to_single();
    };
}

}  // namespace

void check_drift_options(const std::string& variant, const std::string& candidate) {
    if (!variant.empty() && !candidate.empty())
        throw std::invalid_argument("--variant and --candidate: give one model edit at a time");
    if (!variant.empty()) {
        try {
            model::variant_by_name(variant);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(std::string("--variant: ") + e.what());
        }
    }
    if (!candidate.empty()) {
        const auto colon = candidate.find(':');
        if (colon == std::string::npos) throw std::invalid_argument("--candidate: write AMBIGUITY:SOURCE, e.g. A-27:seed");
        model::ModelVariant probe;
        probe.use_candidate(candidate.substr(0, colon), candidate.substr(colon + 1));  // validates
    }
}

namespace {

// The child process of a bless that computes the baselines with libmvec's other kernel
// (F15_TRIGONOMETRY=sse4, read once per process by the model, so not switchable in-process):
// F15_BLESS_NOISE_RUN names the file it writes them to.
constexpr const char* kNoiseRunVariable = "F15_BLESS_NOISE_RUN";

struct Child {
    pid_t pid = -1;
    std::string path;
};

Child start_kernel_noise_run(const std::string& repository) {
    Child c;
    if (model::trigonometry_kernel() != "libmvec AVX2") return c;  // already the SSE4 kernel (or libm): nothing else to run
    c.path = (std::filesystem::temp_directory_path() / ("f15check-bless-sse4-" + std::to_string(::getpid()) + ".json")).string();
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
        if (std::string(*e).rfind("F15_TRIGONOMETRY=", 0) != 0 && std::string(*e).rfind(kNoiseRunVariable, 0) != 0) env.push_back(*e);
    env.push_back("F15_TRIGONOMETRY=sse4");
    env.push_back(std::string(kNoiseRunVariable) + "=" + c.path);
    std::vector<char*> envp;
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    std::string exe = std::filesystem::read_symlink("/proc/self/exe").string(), cmd = "bless", repo_flag = "--repo", repo = repository;
    std::vector<char*> argv = {exe.data(), cmd.data(), repo_flag.data(), repo.data(), nullptr};
    if (posix_spawn(&c.pid, exe.c_str(), nullptr, nullptr, argv.data(), envp.data()) != 0)
        throw std::runtime_error("cannot start the SSE4-kernel noise run (" + exe + ")");
    return c;
}

nlohmann::json finish_kernel_noise_run(Child& c) {
    int status = 0;
    const pid_t pid = c.pid;
    c.pid = -1;
    if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::filesystem::remove(c.path);
        throw std::runtime_error("the SSE4-kernel noise run failed (exit " + std::to_string(WEXITSTATUS(status)) + "; its error above)");
    }
    std::ifstream in(c.path);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        std::filesystem::remove(c.path);
        throw std::runtime_error("the SSE4-kernel noise run's results (" + c.path + ") are not JSON: " + e.what());
    }
    std::filesystem::remove(c.path);
    return j;
}

}  // namespace

int run_bless(const std::string& repository, bool verbose, std::ostream& out, std::ostream& err) {
    Child child;
    try {
        if (!repository.empty()) golden::set_repository_root(repository);
        if (const char* path = std::getenv(kNoiseRunVariable)) {
            // A bless's noise run: the baselines with this process's kernel, written to `path`.
            io::write_file_atomically(path, golden::compute_baselines().dump() + "\n");
            return 0;
        }
        const auto claims = golden::load_claims();  // a malformed claims file fails the bless
        const auto t0 = std::chrono::steady_clock::now();
        std::vector<std::pair<std::string, double>> seconds;
        // The model as is (a failed run stops the bless here), then, while a child process
        // computes the baselines with libmvec's other kernel, the 50-digit truth and the literal
        // noise in this process; then the calibration against all of them.
        auto check = [&](const nlohmann::json& base) {
            // A run or simulation that failed would pin a half-finished baseline: nothing is written.
            std::string failed;
            for (const char* section : {"equilibria", "simulations"})
                for (const auto& [name, entry] : base[section].items())
                    if (entry.contains("error")) failed += "\n  " + name + ": " + entry["error"].get<std::string>();
            if (!failed.empty()) throw std::runtime_error("runs failed, nothing written:" + failed);
            child = start_kernel_noise_run(golden::repository_root());
        };
        auto kernel = [&] {
            std::vector<std::pair<std::string, nlohmann::json>> more;
            if (child.pid > 0) {
                more.push_back({"libmvec SSE4 kernel (F15_TRIGONOMETRY=sse4)", finish_kernel_noise_run(child)});
                child.pid = -1;
            }
            return more;
        };
        nlohmann::json fresh = golden::blessed_baselines(check, kernel, &seconds);
        {
            // The detection table with these tolerances (each coefficient family's literals times
            // 1 + 1e-3 alone: what drift reports against what is sensitive, on the equilibria,
            // curves and simulations), pinned for the report; ctest -L drift recomputes it.
            const auto t1 = std::chrono::steady_clock::now();
            golden::set_model_edit({}, "");
            const auto unedited = golden::compute_baselines({"equilibrium", "two_parameter", "simulation"});
            fresh["calibration"]["detection"] = golden::detection_table(fresh, unedited, 1e-3, golden::coefficient_families(), claims);
            seconds.push_back({"detection table", std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count()});
        }
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        try {
            const auto old = golden::load_baselines();
            const auto cmp = golden::compare_with_baselines(old, fresh, claims);
            out << "f15check bless: " << cmp.moves.size() << " quantities moved against the previous baselines"
                << (cmp.fragile.empty() ? "" : ", " + std::to_string(cmp.fragile.size()) + " fragile items changed") << "\n";
            print_drift_points(cmp.moves, out);
            print_drift_points(cmp.fragile, out);
            if (verbose) print_drift(cmp.moves, out);
        } catch (const std::runtime_error& e) {
            out << "f15check bless: no previous baselines (" << e.what() << ")\n";
        }
        golden::write_baselines(fresh);
        int fragile_points = 0, truths = 0;
        for (const auto& [section, runs] : fresh.items()) {
            if (!runs.is_object() || section == "calibration") continue;
            for (const auto& [name, entry] : runs.items()) {
                if (!entry.is_object()) continue;
                for (const char* k : {"special_points", "events"})
                    if (entry.contains(k))
                        for (const auto& p : entry[k]) fragile_points += p.contains("fragile"), truths += p.contains("truth");
            }
        }
        out << "f15check bless: calibrated against " << fresh["calibration"]["noise"].size() << " noise runs ("
            << joined(fresh["calibration"]["noise"].get<std::vector<std::string>>(), ", ") << "); " << fragile_points
            << " points or events fragile; " << truths << " LP and HB with a 50-digit truth\n";
        out << "f15check bless: " << number("%.1f", total) << " s:";
        for (const auto& [what, s] : seconds) out << " " << what << " " << number("%.1f", s) << " s;";
        out << "\n";
        out << "f15check bless: wrote " << golden::repository_root() << "/golden/baselines.json (" << fresh["equilibria"].size()
            << " runs, " << fresh["simulations"].size() << " simulations); review it as a diff before committing\n";
    } catch (const std::bad_alloc&) {
        throw;  // exit 3 (main.cpp)
    } catch (const std::exception& e) {
        if (child.pid > 0) {
            int status = 0;
            waitpid(child.pid, &status, 0);
            std::filesystem::remove(child.path);
        }
        err << "f15check bless: " << e.what() << " (the old baselines are untouched)\n";
        return 2;
    }
    return 0;
}

int run_drift(const std::string& repository, const std::string& variant, const std::string& candidate, bool sensitivity,
              bool verbose, std::ostream& out, std::ostream& err) {
    try {
        check_drift_options(variant, candidate);  // before any computing
        if (!repository.empty()) golden::set_repository_root(repository);
        if (sensitivity) {
            out << "transcription sensitivity: each rejected candidate of the spec's ambiguity table put in alone\n";
            out << "ambiguity source  literal(s)                      checks_moved  largest_move/tolerance  (check)  status changes\n";
            for (const auto& r : golden::transcription_sensitivity()) {
                char buf[200];
                std::snprintf(buf, sizeof buf, "%-9s %-7s %-32s %12d %22.3g  ", r.ambiguity.c_str(), r.source.c_str(), r.text.c_str(),
                              r.checks_moved, r.largest_move_over_tolerance);
                out << buf << r.largest_move_check;
                for (const auto& s : r.status_changes) out << "; " << s;
                out << "\n";
            }
            return 0;
        }
        const auto baseline = golden::load_baselines();
        const auto claims = golden::load_claims();
        std::vector<golden::ClaimResult> before;
        if (!variant.empty() || !candidate.empty()) before = golden::evaluate_claims(claims);
        if (!variant.empty()) {
            golden::set_model_edit(edit_for_variant(variant), "variant " + variant);
        } else if (!candidate.empty()) {
            const std::string amb = candidate.substr(0, candidate.find(':')), src = candidate.substr(candidate.find(':') + 1);
            golden::set_model_edit([amb, src](model::ModelVariant& v) { v.use_candidate(amb, src); }, "candidate " + candidate);
        }
        const auto fresh = golden::compute_baselines();
        const auto cmp = golden::compare_with_baselines(baseline, fresh, claims);
        const auto& items = cmp.moves;
        if (const std::string m = golden::trigonometry_mismatch(baseline); !m.empty()) out << "f15check drift: note: " << m << "\n";
        out << "f15check drift" << (golden::model_edit_label().empty() ? "" : " (" + golden::model_edit_label() + ")") << ": "
            << items.size() << " quantities moved against golden/baselines.json, in " << golden::drift_points(items).size()
            << " special points, events or structural changes" << (verbose || items.empty() ? "" : " (--verbose: every quantity)") << "\n";
        print_drift_points(items, out);
        if (verbose) print_drift(items, out);
        // Fragile items apart (bless saw their type or existence change under last-bit noise): never
        // silently skipped, never counted as moves.
        if (!cmp.fragile.empty()) {
            out << "f15check drift: " << cmp.fragile.size() << " fragile items changed (marked fragile at bless: their type or "
                << "existence changes under last-bit noise; not moves)\n";
            print_drift_points(cmp.fragile, out);
            if (verbose) print_drift(cmp.fragile, out);
        }
        if (!before.empty()) {
            const auto after = golden::evaluate_claims(claims, /*tolerate_failures=*/true);
            int changed = 0;
            for (std::size_t i = 0; i < before.size(); ++i)
                for (std::size_t j = 0; j < before[i].checks.size(); ++j) {
                    const auto& a = before[i].checks[j];
                    const auto& b = after[i].checks[j];
                    if (a.status != b.status || std::abs(a.measured - b.measured) > 1e-6 * (1 + std::abs(a.measured))) {
                        ++changed;
                        char buf[200];
                        std::snprintf(buf, sizeof buf, "%.6g -> %.6g", a.measured, b.measured);
                        out << "  claim " << before[i].id << " " << a.measure << ": " << buf << " (" << a.status << " -> " << b.status << ")\n";
                    }
                }
            out << "f15check drift: " << changed << " claim checks moved\n";
        }
        return items.empty() ? 0 : 1;
    } catch (const std::bad_alloc&) {
        throw;  // exit 3 (main.cpp)
    } catch (const std::exception& e) {
        err << "f15check drift: " << e.what() << "\n";
        return 2;
    }
}

}  // namespace f15::cli
