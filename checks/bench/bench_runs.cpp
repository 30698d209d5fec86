// Speed of the continuation: every equilibrium run file of the thesis (checks/f15/runs, or the
// folder given as the first argument), each executed 5 times; prints the median wall time per
// run, its points, points per second and time per point, and the total against the issue's
// target (all the thesis's equilibrium runs together in under 2 s).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "f15/aircraft/equilibrium_run.hpp"

namespace {
constexpr int kRepetitions = 5;
constexpr double kTargetTotalSeconds = 2.0;
}  // namespace

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::path(F15_SOURCE_DIR) / "checks/f15/runs";
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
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
    return 0;
}
