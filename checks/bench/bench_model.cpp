// Speed of the model's two forms, measured in one run over the same fixed set of states:
//   reference_rhs  the reference FUNX in long double (the readable form, f15/reference/model.hpp)
//   fast_rhs       FastModel::rhs (the fast form)
//   jacobian       FastModel::rhs_and_jacobians (F, dF/dU and dF/dPAR in one pass)
// After the benchmarks, a summary prints ns per evaluation (median and fastest repetition) and the
// ratios against the targets: reference/fast >= 20, Jacobian/fast <= 4; then the same
// states at zero thrust vectoring; then instructions per evaluation of the three (issue 19: the
// fast RHS in at most 900 where the batch runs in AVX), which do not depend on the machine's load.
//
// Instructions are counted by the hardware counter (perf_event_open, PERF_COUNT_HW_INSTRUCTIONS,
// user space only) where the kernel gives one; in a virtual machine it often does not, and the
// summary says so. callgrind counts them anywhere: tools/count-instructions.sh runs the dedicated
// benchmarks instructions/fast_rhs, instructions/jacobian and instructions/reference_rhs (left out
// of a run without --benchmark_filter) under it, collecting only the functions count_fast_rhs,
// count_jacobian and count_reference_rhs: kCountRounds passes over the sample, after one pass not
// counted (first calls resolve libmvec's symbols and the instruction sets).
#include <benchmark/benchmark.h>
#include <linux/perf_event.h>
#include <sys/ioctl.h>
#include <sys/syscall.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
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

constexpr int kCountRounds = 50;  // passes over the sample whose instructions are counted
constexpr long kCountedEvaluations = long(kCountRounds) * kSampleSize;

}  // namespace

// The evaluations whose instructions are counted: one function per form, not inlined nor cloned,
// with C names, so that callgrind can collect exactly them (--toggle-collect=count_fast_rhs):
// kCountRounds passes over the sample. The pass before, not counted, is warm_up's.
namespace {
template <class Eval>
[[gnu::always_inline]] inline void passes(int rounds, const Eval& eval) {
    for (int r = 0; r < rounds; ++r)
        for (int k = 0; k < kSampleSize; ++k) eval(k);
}
auto fast_rhs_eval(const model::FastModel& fast, const Sample& s) {
    return [&](int k) {
        auto f = fast.rhs(s.u[k], s.p[k]);
        benchmark::DoNotOptimize(f);
    };
}
auto jacobian_eval(const model::FastModel& fast, const Sample& s, model::Jacobians& jac) {
    return [&](int k) {
        auto f = fast.rhs_and_jacobians(s.u[k], s.p[k], jac);
        benchmark::DoNotOptimize(f);
        benchmark::DoNotOptimize(jac);
    };
}
auto reference_rhs_eval(const Sample& s) {
    return [&](int k) {
        auto F = reference::FUNX<long double>(s.U[k], s.PAR[k], reference::Options{});
        benchmark::DoNotOptimize(F);
    };
}
// One pass not counted: first calls resolve libmvec's symbols and the instruction sets.
[[gnu::noipa]] void warm_up(const model::FastModel& fast, const Sample& s) {
    model::Jacobians jac;
    passes(1, fast_rhs_eval(fast, s));
    passes(1, jacobian_eval(fast, s, jac));
    passes(1, reference_rhs_eval(s));
}
}  // namespace

extern "C" [[gnu::noipa]] void count_fast_rhs(const model::FastModel& fast, const Sample& s) {
    passes(kCountRounds, fast_rhs_eval(fast, s));
}
extern "C" [[gnu::noipa]] void count_jacobian(const model::FastModel& fast, const Sample& s) {
    model::Jacobians jac;
    passes(kCountRounds, jacobian_eval(fast, s, jac));
}
extern "C" [[gnu::noipa]] void count_reference_rhs(const Sample& s) { passes(kCountRounds, reference_rhs_eval(s)); }

namespace {

// The hardware instruction counter of this thread, user space only; unavailable where the kernel
// (or the hypervisor beneath it) gives none, with the reason.
class InstructionCounter {
public:
    InstructionCounter() {
        perf_event_attr attr;
        std::memset(&attr, 0, sizeof attr);
        attr.size = sizeof attr;
        attr.type = PERF_TYPE_HARDWARE;
        attr.config = PERF_COUNT_HW_INSTRUCTIONS;
        attr.disabled = 1;
        attr.exclude_kernel = 1;
        attr.exclude_hv = 1;
        fd_ = static_cast<int>(syscall(SYS_perf_event_open, &attr, 0, -1, -1, 0));
        if (fd_ < 0) reason_ = std::string("perf_event_open: ") + std::strerror(errno);
    }
    ~InstructionCounter() {
        if (fd_ >= 0) close(fd_);
    }
    InstructionCounter(const InstructionCounter&) = delete;
    InstructionCounter& operator=(const InstructionCounter&) = delete;

    bool available() const { return fd_ >= 0; }
    const std::string& reason() const { return reason_; }

    // Runs f; the instructions retired meanwhile, or -1 (and the reason) if the counter gave none.
    template <class F>
    long long count(F&& f) {
        if (fd_ < 0) {
            f();  // counted by callgrind, when it runs this
            return -1;
        }
        ioctl(fd_, PERF_EVENT_IOC_RESET, 0);
        ioctl(fd_, PERF_EVENT_IOC_ENABLE, 0);
        f();
        ioctl(fd_, PERF_EVENT_IOC_DISABLE, 0);
        long long n = -1;
        if (read(fd_, &n, sizeof n) != static_cast<ssize_t>(sizeof n) || n <= 0) {
            reason_ = "the instruction counter opened but counted nothing";
            close(fd_);
            fd_ = -1;
            return -1;
        }
        return n;
    }

private:
    int fd_ = -1;
    std::string reason_;
};

InstructionCounter& instruction_counter() {
    static InstructionCounter c;
    return c;
}

// Instructions per evaluation of the three forms, by the counter: one pass first, not counted.
struct InstructionCounts {
    double fast_rhs = -1, jacobian = -1, reference_rhs = -1;
};
double per_evaluation(long long n) { return n < 0 ? -1.0 : double(n) / double(kCountedEvaluations); }
double count_fast(const model::FastModel& fast, const Sample& s) {
    warm_up(fast, s);
    return per_evaluation(instruction_counter().count([&] { count_fast_rhs(fast, s); }));
}
double count_jac(const model::FastModel& fast, const Sample& s) {
    warm_up(fast, s);
    return per_evaluation(instruction_counter().count([&] { count_jacobian(fast, s); }));
}
double count_ref(const model::FastModel& fast, const Sample& s) {
    warm_up(fast, s);
    return per_evaluation(instruction_counter().count([&] { count_reference_rhs(s); }));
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

// The dedicated benchmarks of the instruction counts (tools/count-instructions.sh runs them under
// callgrind): one pass not counted, then count_NAME once over kCountRounds passes. Where the
// hardware counter exists they report its count per evaluation too.
void record_count(benchmark::State& state, double per_eval) {
    if (per_eval > 0) state.counters["instructions_per_eval"] = per_eval;
    state.counters["evaluations"] = double(kCountedEvaluations);
}
template <double (*Count)(const model::FastModel&, const Sample&)>
void instructions_of(benchmark::State& state) {
    const model::FastModel fast;
    for (auto _ : state) record_count(state, Count(fast, sample()));
}
void instructions_fast_rhs(benchmark::State& state) { instructions_of<count_fast>(state); }
void instructions_jacobian(benchmark::State& state) { instructions_of<count_jac>(state); }
void instructions_reference_rhs(benchmark::State& state) { instructions_of<count_ref>(state); }
BENCHMARK(instructions_fast_rhs)->Name("instructions/fast_rhs")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(instructions_jacobian)->Name("instructions/jacobian")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(instructions_reference_rhs)->Name("instructions/reference_rhs")->Iterations(1)->Unit(benchmark::kMillisecond);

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

// Instructions per evaluation by the hardware counter, or why there is none and how to count them.
void print_instruction_counts() {
    const Sample& s = sample();
    const model::FastModel fast;
    InstructionCounts n;
    n.fast_rhs = count_fast(fast, s);
    n.jacobian = count_jac(fast, s);
    n.reference_rhs = count_ref(fast, s);
    std::printf("\ninstructions per evaluation (the same %d states, %ld evaluations each; not load-dependent)\n",
                kSampleSize, kCountedEvaluations);
    if (n.fast_rhs <= 0 || n.jacobian <= 0 || n.reference_rhs <= 0) {
        std::printf("hardware counter unavailable (%s; in a virtual machine the hypervisor often exposes none).\n"
                    "Count them with callgrind instead: bash tools/count-instructions.sh [path/to/f15_bench]\n"
                    "(valgrind --tool=callgrind --collect-atstart=no --toggle-collect=count_fast_rhs f15_bench\n"
                    " --benchmark_filter=^instructions/fast_rhs$, then the collected Ir / %ld; likewise jacobian and\n"
                    " reference_rhs)\n",
                    instruction_counter().reason().c_str(), kCountedEvaluations);
        return;
    }
    constexpr double kTargetFastInstructions = 900.0;  // issue 19, the AVX2 path
    std::printf("%-8s %16s %12s %12s %15s %15s\n", "counter", "reference_rhs", "fast_rhs", "jacobian", "ratio_ref_fast",
                "ratio_jac_fast");
    std::printf("%-8s %16.1f %12.1f %12.1f %15.2f %15.2f   fast <= %.0f (AVX path): %s\n", "hw", n.reference_rhs,
                n.fast_rhs, n.jacobian, n.reference_rhs / n.fast_rhs, n.jacobian / n.fast_rhs, kTargetFastInstructions,
                n.fast_rhs <= kTargetFastInstructions ? "met" : "NOT met");
}

}  // namespace

int main(int argc, char** argv) {
    // Repetitions of the benchmarks interleaved in random order, so that a slow spell of this
    // shared machine falls on all of them alike rather than on whichever ran then (the ratios are
    // what the summary judges). A flag given on the command line comes later and wins.
    // The instruction-count benchmarks run only when a filter names them (tools/count-instructions.sh).
    std::vector<char*> args(argv, argv + argc);
    char interleave[] = "--benchmark_enable_random_interleaving=true";
    char skip_counts[] = "--benchmark_filter=-^instructions/";
    args.insert(args.begin() + 1, interleave);
    args.insert(args.begin() + 2, skip_counts);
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
    print_instruction_counts();
    return 0;
}
