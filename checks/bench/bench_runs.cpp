// Speed of the analysis: every equilibrium run file of the thesis (checks/f15/runs), every
// cycle family (kind "periodic", in the same folder) and every simulation (checks/f15/simulations), each executed
// several times; prints the median wall time per run with its points (orbits, integrator steps)
// and the totals against the issues' targets: all the equilibrium runs together in under 2 s,
// all the cycle families in under 5 s, all the simulations in under 1 s; and every two-parameter
// run (kind "two_parameter": a fold or Hopf curve, its start run excluded), each against the
// target of under 2 s per curve.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "f15/aircraft/cycle_run.hpp"
#include "f15/aircraft/curve_run.hpp"
#include "f15/aircraft/equilibrium_problem.hpp"
#include "f15/aircraft/equilibrium_run.hpp"
#include "f15/aircraft/simulation.hpp"
#include "f15/engine/collocation.hpp"

namespace {
constexpr int kRepetitions = 5;
constexpr double kTargetTotalSeconds = 2.0;
constexpr double kTargetSimulationSeconds = 1.0;
constexpr double kTargetCycleSeconds = 5.0;
constexpr int kCycleRepetitions = 3;
constexpr double kTargetCurveSeconds = 2.0;
// Issue 19: per accepted orbit at most 3 factorisations and 0.5 extra orbits (averages over the
// families), and the time per orbit a quarter of what it was, about 130 collocation assemblies.
constexpr double kTargetFactorizations = 3.0;
constexpr double kTargetExtra = 0.5;
constexpr double kBeforeAssembliesPerOrbit = 130.0;

// The run files of a folder, of one kind ("" = any).
std::vector<std::filesystem::path> json_files(const std::filesystem::path& dir, const std::string& kind = "") {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".json" && (kind.empty() || f15::aircraft::run_file_kind(e.path()) == kind))
            files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}
}  // namespace

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    // Arguments: [--cycles | --special-points FACTOR] [source folder]. --cycles: the cycle
    // families alone. --special-points FACTOR: no timing; every cycle family once on FACTOR
    // times its mesh intervals, its special points printed (a discretisation study: compare
    // FACTOR 1 with 4, NTST 40 with 160).
    fs::path root = F15_SOURCE_DIR;
    bool cycles_only = false;
    int special_factor = 0;
    for (int a = 1; a < argc; ++a) {
        if (std::string(argv[a]) == "--cycles") cycles_only = true;
        else if (std::string(argv[a]) == "--special-points" && a + 1 < argc) special_factor = std::atoi(argv[++a]);
        else root = argv[a];
    }
    if (special_factor > 0) {
        for (const auto& f : json_files(root / "checks/f15/runs", "periodic")) {
            auto spec = f15::aircraft::read_cycle_run_file(f);
            spec.settings.ntst *= special_factor;
            const auto equilibria = f15::aircraft::run_equilibrium(spec.equilibrium);
            std::optional<f15::aircraft::CycleRunResult> parent;
            if (spec.parent) {
                auto ps = *spec.parent;
                ps.settings.ntst *= special_factor;
                parent = f15::aircraft::run_cycles(ps, equilibria);
            }
            const auto r = f15::aircraft::run_cycles(spec, equilibria, parent ? &*parent : nullptr);
            std::printf("%s ntst %d: %zu orbits, %d factorisations, %d corrected\n", spec.name.c_str(), spec.settings.ntst,
                        r.family.orbits.size(), r.family.factorizations, r.family.corrected_orbits);
            for (const auto& sp : r.family.special)
                std::printf("  %-4s %.10f period %.8f tol %.2e err %.2e\n", f15::engine::to_string(sp.type), sp.orbit.lambda,
                            sp.orbit.period, sp.location_tolerance, sp.parameter_error);
        }
        return 0;
    }
    if (!cycles_only) {
        const auto files = json_files(root / "checks/f15/runs", "equilibrium");
        std::printf("%-36s %9s %8s %12s %12s %9s\n", "run", "branches", "points", "median_ms", "points_per_s", "us_per_pt");
        double total_s = 0.0;
        long total_points = 0;
        for (const auto& f : files) {
            const auto spec = f15::aircraft::read_run_file(f);
            std::vector<double> times;
            f15::aircraft::RunResult r;
            for (int k = 0; k < kRepetitions; ++k) {
                const auto t0 = std::chrono::steady_clock::now();
                r = f15::aircraft::run_equilibrium(spec);
                times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            }
            std::sort(times.begin(), times.end());
            const double t = times[kRepetitions / 2];
            const int n = r.total_points();
            total_s += t;
            total_points += n;
            std::printf("%-36s %9zu %8d %12.2f %12.0f %9.1f\n", spec.name.c_str(), r.branches.size(), n, 1e3 * t, n / t, 1e6 * t / n);
        }
        std::printf("%-36s %9s %8ld %12.2f %12.0f %9.1f\n", "TOTAL", "", total_points, 1e3 * total_s, total_points / total_s,
                    1e6 * total_s / total_points);
        std::printf("all %zu equilibrium runs in %.3f s: target < %.1f s %s\n", files.size(), total_s, kTargetTotalSeconds,
                    total_s < kTargetTotalSeconds ? "met" : "NOT met");

        std::printf("\n%-40s %6s %8s %12s %9s %s\n", "two-parameter curve", "curves", "points", "median_ms", "us_per_pt", "(target < 2 s each)");
        const auto curve_files = json_files(root / "checks/f15/runs", "two_parameter");
        bool curves_met = true;
        for (const auto& f : curve_files) {
            const auto spec = f15::aircraft::read_curve_run_file(f);
            const auto start = f15::aircraft::run_equilibrium(f15::aircraft::read_run_file(f.parent_path() / (spec.start_run + ".json")));
            std::vector<double> times;
            f15::aircraft::CurveRunResult r;
            for (int k = 0; k < kRepetitions; ++k) {
                r = f15::aircraft::run_curve(spec, start);
                times.push_back(r.wall_seconds);
            }
            std::sort(times.begin(), times.end());
            const double t = times[kRepetitions / 2];
            curves_met = curves_met && t < kTargetCurveSeconds;
            std::printf("%-40s %6zu %8d %12.2f %9.1f %s\n", spec.name.c_str(), r.curves.size(), r.total_points(), 1e3 * t,
                        1e6 * t / r.total_points(), t < kTargetCurveSeconds ? "met" : "NOT met");
        }
        std::printf("all %zu two-parameter curves under %.1f s each: %s\n", curve_files.size(), kTargetCurveSeconds,
                    curves_met ? "met" : "NOT met");
    }
    // Cycle families: the equilibrium run they start from (and for a PD or BPC start the parent
    // family) is computed once, outside the timing. fact/orbit: factorisations of the collocation
    // system per accepted orbit; extra/orbit: orbits corrected beyond the accepted ones (rejected
    // steps, location of special points and edges, mesh adaptation) per accepted orbit (issue
    // 19's targets: at most 3 and 0.5 on average); jac_us: one assembly of the collocation
    // system and its exact Jacobian (assemble_collocation) on the family's middle orbit, the
    // median of 9 batches measured in this run beside the family; orbit/jac: the time per
    // accepted orbit in those assemblies (issue 19: about 130 before, target at most a quarter).
    std::printf("\n%-30s %4s %4s %6s %6s %10s %11s %10s %11s %8s %9s\n", "cycle family", "ntst", "ncol", "orbits", "newton",
                "fact/orbit", "extra/orbit", "median_ms", "ms_per_orbit", "jac_us", "orbit/jac");
    double cycle_total = 0.0, ratio_sum = 0.0;
    long cycle_orbits = 0, cycle_factorizations = 0, cycle_corrected = 0;
    int families = 0;
    for (const auto& f : json_files(root / "checks/f15/runs", "periodic")) {
        const auto spec = f15::aircraft::read_cycle_run_file(f);
        const auto equilibria = f15::aircraft::run_equilibrium(spec.equilibrium);
        std::optional<f15::aircraft::CycleRunResult> parent;
        if (spec.parent) parent = f15::aircraft::run_cycles(*spec.parent, equilibria);
        std::vector<double> times;
        f15::aircraft::CycleRunResult r;
        for (int k = 0; k < kCycleRepetitions; ++k) {
            const auto t0 = std::chrono::steady_clock::now();
            r = f15::aircraft::run_cycles(spec, equilibria, parent ? &*parent : nullptr);
            times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(times.begin(), times.end());
        const double t = times[kCycleRepetitions / 2];
        const auto n = static_cast<long>(r.family.orbits.size());
        // One collocation assembly, on the same model and mesh size.
        const f15::aircraft::EquilibriumProblem problem(f15::model::FastModel(equilibria.spec.variant), equilibria.start_params,
                                                        equilibria.spec.parameter);
        const auto& mid = r.family.orbits[r.family.orbits.size() / 2];
        const f15::engine::CollocationScheme scheme(spec.settings.ncol);
        f15::engine::CollocationSystem sys;
        std::vector<double> batches;
        constexpr int kAssemblies = 40;
        for (int b = 0; b < 9; ++b) {
            const auto t0 = std::chrono::steady_clock::now();
            for (int k = 0; k < kAssemblies; ++k)
                f15::engine::assemble_collocation(problem, mid.profile, mid.period, mid.lambda, scheme, sys);
            batches.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / kAssemblies);
        }
        std::sort(batches.begin(), batches.end());
        const double jac = batches[batches.size() / 2];
        const double ratio = t / n / jac;
        cycle_total += t;
        cycle_orbits += n;
        cycle_factorizations += r.family.factorizations;
        cycle_corrected += r.family.corrected_orbits;
        ratio_sum += ratio;
        ++families;
        std::printf("%-30s %4d %4d %6ld %6d %10.2f %11.2f %10.1f %11.2f %8.1f %9.1f\n", spec.name.c_str(), spec.settings.ntst,
                    spec.settings.ncol, n, r.family.newton_iterations, double(r.family.factorizations) / n,
                    double(r.family.corrected_orbits - n) / n, 1e3 * t, 1e3 * t / n, 1e6 * jac, ratio);
    }
    const double fact = double(cycle_factorizations) / cycle_orbits, extra = double(cycle_corrected - cycle_orbits) / cycle_orbits;
    const double mean_ratio = ratio_sum / families;
    std::printf("%-30s %4s %4s %6ld %6s %10.2f %11.2f %10.1f %11.2f %8s %9.1f\n", "TOTAL (mean of orbit/jac)", "", "", cycle_orbits, "",
                fact, extra, 1e3 * cycle_total, 1e3 * cycle_total / cycle_orbits, "", mean_ratio);
    std::printf("all cycle families in %.3f s: target < %.1f s %s\n", cycle_total, kTargetCycleSeconds,
                cycle_total < kTargetCycleSeconds ? "met" : "NOT met");
    std::printf("factorisations per accepted orbit %.2f: target <= %.1f %s; extra orbits per accepted orbit %.2f: target <= %.1f %s\n",
                fact, kTargetFactorizations, fact <= kTargetFactorizations ? "met" : "NOT met", extra, kTargetExtra,
                extra <= kTargetExtra ? "met" : "NOT met");
    std::printf("time per orbit %.1f collocation assemblies (mean over %d families): target <= %.1f (a quarter of %.0f) %s\n",
                mean_ratio, families, kBeforeAssembliesPerOrbit / 4, kBeforeAssembliesPerOrbit,
                mean_ratio <= kBeforeAssembliesPerOrbit / 4 ? "met" : "NOT met");

    if (cycles_only) return 0;
    std::printf("\n%-36s %9s %8s %12s %12s\n", "simulation", "sim_s", "steps", "median_ms", "us_per_step");
    double sim_total = 0.0;
    long sim_steps = 0;
    const auto sims = json_files(root / "checks/f15/simulations");
    for (const auto& f : sims) {
        const auto spec = f15::aircraft::read_simulation_file(f);
        std::vector<double> times;
        f15::aircraft::SimulationResult r;
        for (int k = 0; k < kRepetitions; ++k) {
            const auto t0 = std::chrono::steady_clock::now();
            r = f15::aircraft::simulate(spec);
            times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(times.begin(), times.end());
        const double t = times[kRepetitions / 2];
        sim_total += t;
        sim_steps += r.steps;
        std::printf("%-36s %9.0f %8ld %12.2f %12.2f\n", spec.name.c_str(), r.t.empty() ? 0.0 : r.t.back(), r.steps, 1e3 * t, 1e6 * t / r.steps);
    }
    std::printf("%-36s %9s %8ld %12.2f %12.2f\n", "TOTAL", "", sim_steps, 1e3 * sim_total, 1e6 * sim_total / sim_steps);
    std::printf("all %zu simulations in %.3f s: target < %.1f s %s\n", sims.size(), sim_total, kTargetSimulationSeconds,
                sim_total < kTargetSimulationSeconds ? "met" : "NOT met");
    return 0;
}
