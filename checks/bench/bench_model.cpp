// Speed of the model's two forms, measured in one run over the same fixed set of states:
//   reference_rhs  the reference FUNX in long double (the readable form, f15/reference/model.hpp)
//   fast_rhs       FastModel::rhs (the fast form)
//   jacobian       FastModel::rhs_and_jacobians (F, dF/dU and dF/dPAR in one pass)
// After the benchmarks, a summary prints ns per evaluation and the ratios against the issue's
// targets: reference/fast >= 20, Jacobian/fast <= 4.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include "f15/model/fast_model.hpp"
#include "f15/reference/model.hpp"

using namespace f15;

namespace {

constexpr int kStatesPerBand = 16;
constexpr int kBands = 4;
constexpr int kSampleSize = kStatesPerBand * kBands;  // evaluations per benchmark iteration
constexpr double kTargetReferenceOverFast = 20.0;   // the issue: the fast form is >= 20x faster
constexpr double kTargetJacobianOverFast = 4.0;     // the issue: the full Jacobian costs <= 4 RHS
constexpr int kRepetitions = 5;                     // the median of 5 resists a busy 2-core machine

// The model inputs in both forms' types, built once so that conversion is not timed.
struct Sample {
    std::vector<model::StateVector> u;
    std::vector<model::ParamVector> p;
    std::vector<std::array<long double, 8>> U, PAR;
};

// A deterministic sample over the flight regimes the analysis visits: low alpha (-10..15 deg),
// the stall and wing-rock region (20..45 deg), the spin (60..85 deg) and the whole envelope
// (-20..90 deg), every state with non-zero beta, rates and controls so that every family runs.
const Sample& sample() {
    static const Sample s = [] {
        Sample out;
        std::mt19937_64 rng(19901216);
        auto uniform = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
        auto signed_uniform = [&](double lo, double hi) { return (uniform(0, 1) < 0.5 ? -1.0 : 1.0) * uniform(lo, hi); };
        const std::array<std::array<double, 2>, kBands> alpha_bands = {{{-10, 15}, {20, 45}, {60, 85}, {-20, 90}}};
        for (const auto& band : alpha_bands) {
            for (int k = 0; k < kStatesPerBand; ++k) {
                model::StateVector u;
                model::ParamVector p;
                u << uniform(band[0], band[1]), signed_uniform(0.5, 12), signed_uniform(0.05, 1.5),
                    signed_uniform(0.05, 1.0), signed_uniform(0.05, 2.0), uniform(-60, 30), uniform(-45, 45),
                    uniform(0.2, 0.9);
                p << uniform(-25, 10), signed_uniform(1, 25), signed_uniform(1, 20), uniform(2, 25), uniform(2, 25),
                    signed_uniform(0.5, 10), signed_uniform(0.5, 10), uniform(5, 50);
                out.u.push_back(u);
                out.p.push_back(p);
                std::array<long double, 8> U, PAR;
                for (int i = 0; i < 8; ++i) {
                    U[i] = u[i];
                    PAR[i] = p[i];
                }
                out.U.push_back(U);
                out.PAR.push_back(PAR);
            }
        }
        return out;
    }();
    return s;
}

// Seconds per evaluation in the console's counters (the benchmark time is per 64 evaluations).
void count_evaluations(benchmark::State& state) {
    state.counters["per_eval"] =
        benchmark::Counter(kSampleSize, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void reference_rhs(benchmark::State& state) {
    const Sample& s = sample();
    const reference::Options options{};  // mcdonnell_new CMQ, per-engine thrust: the fast form's default
    for (auto _ : state) {
        for (int k = 0; k < kSampleSize; ++k) {
            auto F = reference::FUNX<long double>(s.U[k], s.PAR[k], options);
            benchmark::DoNotOptimize(F);
        }
    }
    count_evaluations(state);
}

void fast_rhs(benchmark::State& state) {
    const Sample& s = sample();
    const model::FastModel fast;
    for (auto _ : state) {
        for (int k = 0; k < kSampleSize; ++k) {
            auto f = fast.rhs(s.u[k], s.p[k]);
            benchmark::DoNotOptimize(f);
        }
    }
    count_evaluations(state);
}

void jacobian(benchmark::State& state) {
    const Sample& s = sample();
    const model::FastModel fast;
    model::Jacobians jac;
    for (auto _ : state) {
        for (int k = 0; k < kSampleSize; ++k) {
            auto f = fast.rhs_and_jacobians(s.u[k], s.p[k], jac);
            benchmark::DoNotOptimize(f);
            benchmark::DoNotOptimize(jac);
        }
    }
    count_evaluations(state);
}

BENCHMARK(reference_rhs)->Unit(benchmark::kMicrosecond)->Repetitions(kRepetitions)->DisplayAggregatesOnly(true);
BENCHMARK(fast_rhs)->Unit(benchmark::kMicrosecond)->Repetitions(kRepetitions)->DisplayAggregatesOnly(true);
BENCHMARK(jacobian)->Unit(benchmark::kMicrosecond)->Repetitions(kRepetitions)->DisplayAggregatesOnly(true);

// The console reporter, also keeping each benchmark's real and CPU time per iteration: the
// "median" aggregate when there are repetitions, else the median of the runs it saw.
class CapturingReporter : public benchmark::ConsoleReporter {
public:
    // Colour only on a terminal (a custom reporter does not see --benchmark_color).
    CapturingReporter() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_ColorTabular : OO_Tabular) {}

    struct Times {
        double real_ns = -1.0, cpu_ns = -1.0;  // negative: the benchmark did not run (filtered out)
    };

    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& r : runs) {
            if (r.error_occurred) continue;
            const std::string name = r.run_name.function_name;
            const double scale = nanoseconds_per(r.time_unit);
            const Times t{r.GetAdjustedRealTime() * scale, r.GetAdjustedCPUTime() * scale};
            if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") medians_[name] = t;
            if (r.run_type == Run::RT_Iteration) runs_[name].push_back(t);
        }
        ConsoleReporter::ReportRuns(runs);
    }
    Times iteration(const std::string& name) const {
        if (auto m = medians_.find(name); m != medians_.end()) return m->second;
        auto r = runs_.find(name);
        if (r == runs_.end() || r->second.empty()) return {};
        std::vector<double> real, cpu;
        for (const Times& t : r->second) {
            real.push_back(t.real_ns);
            cpu.push_back(t.cpu_ns);
        }
        return {median(real), median(cpu)};
    }

private:
    static double median(std::vector<double> v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    }
    static double nanoseconds_per(benchmark::TimeUnit unit) {
        switch (unit) {
            case benchmark::kNanosecond: return 1.0;
            case benchmark::kMicrosecond: return 1e3;
            case benchmark::kMillisecond: return 1e6;
            case benchmark::kSecond: return 1e9;
        }
        return 1.0;
    }
    std::map<std::string, Times> medians_;
    std::map<std::string, std::vector<Times>> runs_;
};

// One row of the summary and its verdicts.
void print_summary(const char* clock, double ref_ns, double fast_ns, double jac_ns) {
    const double ratio_ref_fast = ref_ns / fast_ns;
    const double ratio_jac_fast = jac_ns / fast_ns;
    std::printf("%-5s %16.1f %12.1f %12.1f %15.2f %15.2f   reference/fast >= %.0f: %s; jacobian/fast <= %.0f: %s\n",
                clock, ref_ns, fast_ns, jac_ns, ratio_ref_fast, ratio_jac_fast, kTargetReferenceOverFast,
                ratio_ref_fast >= kTargetReferenceOverFast ? "met" : "NOT met", kTargetJacobianOverFast,
                ratio_jac_fast <= kTargetJacobianOverFast ? "met" : "NOT met");
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    CapturingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();

    const auto ref = reporter.iteration("reference_rhs");
    const auto fast = reporter.iteration("fast_rhs");
    const auto jac = reporter.iteration("jacobian");
    if (ref.real_ns <= 0 || fast.real_ns <= 0 || jac.real_ns <= 0) {
        std::printf("\nthe summary needs all three benchmarks (reference_rhs, fast_rhs, jacobian); one was filtered out\n");
        return 0;
    }
    // Real time is what the analysis waits for; CPU time is printed too because on a shared
    // machine it is the steadier of the two (it excludes time spent descheduled).
    std::printf("\nns per evaluation over %d states (median of the repetitions)\n", kSampleSize);
    std::printf("%-5s %16s %12s %12s %15s %15s\n", "clock", "reference_rhs_ns", "fast_rhs_ns", "jacobian_ns",
                "ratio_ref_fast", "ratio_jac_fast");
    print_summary("real", ref.real_ns / kSampleSize, fast.real_ns / kSampleSize, jac.real_ns / kSampleSize);
    print_summary("cpu", ref.cpu_ns / kSampleSize, fast.cpu_ns / kSampleSize, jac.cpu_ns / kSampleSize);
    return 0;
}
