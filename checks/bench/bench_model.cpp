// Speed of the model's two forms, measured in one run over the same fixed set of states:
//   reference_rhs  the reference FUNX in long double (the readable form, f15/reference/model.hpp)
//   fast_rhs       FastModel::rhs (the fast form)
//   jacobian       FastModel::rhs_and_jacobians (F, dF/dU and dF/dPAR in one pass)
// After the benchmarks, a summary prints ns per evaluation (median and fastest repetition) and the
// ratios against the targets: reference/fast >= 20, Jacobian/fast <= 4; then the same
// states at zero thrust vectoring.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <unistd.h>
#include <vector>

#include "alpha_polynomials.hpp"
#include "f15/model/fast_model.hpp"
#include "f15/reference/model.hpp"

using namespace f15;

namespace {

constexpr int kStatesPerBand = 16;
constexpr int kBands = 4;
constexpr int kSampleSize = kStatesPerBand * kBands;  // evaluations per benchmark iteration
constexpr double kTargetReferenceOverFast = 20.0;   // the issue: the fast form is >= 20x faster
constexpr double kTargetJacobianOverFast = 4.0;     // the issue: the full Jacobian costs <= 4 RHS
constexpr int kRepetitions = 20;                    // median and minimum of 20 repetitions:
constexpr double kMinTimeSeconds = 0.05;            // the minimum resists a busy 2-core machine best

// The instruction set the fast form's alpha polynomials run in (AVX-512 halves their cost).
const char* batch_instruction_set() {
    using Isa = model::AlphaPolynomials::InstructionSet;
    if (model::AlphaPolynomials::cpu_supports(Isa::avx512)) return "AVX-512";
    if (model::AlphaPolynomials::cpu_supports(Isa::avx)) return "AVX";
    return "SSE2";
}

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

// The same states with both thrust vector angles exactly zero, as in every thesis run except the
// vectoring sweeps: the fast form skips the trigonometry of a zero angle (bit-identical results).
const Sample& sample_zero_vectoring() {
    static const Sample s = [] {
        Sample out = sample();
        for (std::size_t k = 0; k < out.p.size(); ++k) {
            out.p[k][model::kPitchVectorDeg] = out.p[k][model::kYawVectorDeg] = 0.0;
            out.PAR[k][model::kPitchVectorDeg] = out.PAR[k][model::kYawVectorDeg] = 0.0L;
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

template <const Sample& (*Which)()>
void reference_rhs_of(benchmark::State& state) {
    const Sample& s = Which();
    const reference::Options options{};  // mcdonnell_new CMQ, per-engine thrust: the fast form's default
    for (auto _ : state) {
        for (int k = 0; k < kSampleSize; ++k) {
            auto F = reference::FUNX<long double>(s.U[k], s.PAR[k], options);
            benchmark::DoNotOptimize(F);
        }
    }
    count_evaluations(state);
}

template <const Sample& (*Which)()>
void fast_rhs_of(benchmark::State& state) {
    const Sample& s = Which();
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

double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

void reference_rhs(benchmark::State& state) { reference_rhs_of<sample>(state); }
void fast_rhs(benchmark::State& state) { fast_rhs_of<sample>(state); }
void reference_rhs_zero_vectoring(benchmark::State& state) { reference_rhs_of<sample_zero_vectoring>(state); }
void fast_rhs_zero_vectoring(benchmark::State& state) { fast_rhs_of<sample_zero_vectoring>(state); }

BENCHMARK(reference_rhs)->Unit(benchmark::kMicrosecond)->Repetitions(kRepetitions)->MinTime(kMinTimeSeconds)->ComputeStatistics("min", minimum)->DisplayAggregatesOnly(true);
BENCHMARK(fast_rhs)->Unit(benchmark::kMicrosecond)->Repetitions(kRepetitions)->MinTime(kMinTimeSeconds)->ComputeStatistics("min", minimum)->DisplayAggregatesOnly(true);
BENCHMARK(jacobian)->Unit(benchmark::kMicrosecond)->Repetitions(kRepetitions)->MinTime(kMinTimeSeconds)->ComputeStatistics("min", minimum)->DisplayAggregatesOnly(true);
BENCHMARK(reference_rhs_zero_vectoring)->Unit(benchmark::kMicrosecond)->Repetitions(kRepetitions)->MinTime(kMinTimeSeconds)->ComputeStatistics("min", minimum)->DisplayAggregatesOnly(true);
BENCHMARK(fast_rhs_zero_vectoring)->Unit(benchmark::kMicrosecond)->Repetitions(kRepetitions)->MinTime(kMinTimeSeconds)->ComputeStatistics("min", minimum)->DisplayAggregatesOnly(true);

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
            if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "min") minima_[name] = t;
            if (r.run_type == Run::RT_Iteration) runs_[name].push_back(t);
        }
        ConsoleReporter::ReportRuns(runs);
    }
    // The fastest repetition (the least disturbed by other processes), or negative.
    Times minimum(const std::string& name) const {
        auto m = minima_.find(name);
        return m == minima_.end() ? Times{} : m->second;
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
    std::map<std::string, Times> medians_, minima_;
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
    // Repetitions of the benchmarks interleaved in random order, so that a slow spell of this
    // shared machine falls on all of them alike rather than on whichever ran then (the ratios are
    // what the summary judges). A flag given on the command line comes later and wins.
    std::vector<char*> args(argv, argv + argc);
    char interleave[] = "--benchmark_enable_random_interleaving=true";
    args.insert(args.begin() + 1, interleave);
    argc = static_cast<int>(args.size());
    argv = args.data();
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
    std::printf("\nns per evaluation over %d states (median of the repetitions); alpha polynomial batch in %s\n",
                kSampleSize, batch_instruction_set());
    std::printf("%-5s %16s %12s %12s %15s %15s\n", "clock", "reference_rhs_ns", "fast_rhs_ns", "jacobian_ns",
                "ratio_ref_fast", "ratio_jac_fast");
    print_summary("real", ref.real_ns / kSampleSize, fast.real_ns / kSampleSize, jac.real_ns / kSampleSize);
    print_summary("cpu", ref.cpu_ns / kSampleSize, fast.cpu_ns / kSampleSize, jac.cpu_ns / kSampleSize);
    const auto ref_min = reporter.minimum("reference_rhs"), fast_min = reporter.minimum("fast_rhs"), jac_min = reporter.minimum("jacobian");
    if (ref_min.cpu_ns > 0 && fast_min.cpu_ns > 0 && jac_min.cpu_ns > 0) {
        std::printf("the fastest of the %d repetitions (on a busy machine the steadiest figure):\n", kRepetitions);
        print_summary("min", ref_min.cpu_ns / kSampleSize, fast_min.cpu_ns / kSampleSize, jac_min.cpu_ns / kSampleSize);
    }
    // The same states at zero thrust vectoring (the thesis's runs but the vectoring sweeps); the
    // targets are judged on the rows above, which include the vector angles' trigonometry.
    const auto ref0 = reporter.iteration("reference_rhs_zero_vectoring");
    const auto fast0 = reporter.iteration("fast_rhs_zero_vectoring");
    const auto ref0_min = reporter.minimum("reference_rhs_zero_vectoring");
    const auto fast0_min = reporter.minimum("fast_rhs_zero_vectoring");
    if (ref0.real_ns > 0 && fast0.real_ns > 0) {
        std::printf("\nat zero thrust vectoring (same states, PAR(6) = PAR(7) = 0)\n");
        for (const auto& [clock, r, f] : {std::tuple{"real", ref0.real_ns, fast0.real_ns}, std::tuple{"cpu", ref0.cpu_ns, fast0.cpu_ns},
                                           std::tuple{"min", ref0_min.cpu_ns, fast0_min.cpu_ns}})
            std::printf("%-5s %16.1f %12.1f %12s %15.2f\n", clock, r / kSampleSize, f / kSampleSize, "", r / f);
    }
    return 0;
}
