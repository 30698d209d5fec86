#include "alpha_polynomials.hpp"

#include <stdexcept>

namespace f15::model {
namespace {

// Lanes are passed only between inlined functions of one target, so the ABI note is moot.
#pragma GCC diagnostic ignored "-Wpsabi"

// Eight doubles as one AVX-512 register, four as one AVX register (or two SSE2 ones: GCC and Clang
// split the arithmetic). Plain IEEE multiplies and adds in each (the library is compiled with
// -ffp-contract=off, so AVX-512's fused multiply-add is never formed), so every version gives the
// same bits. A block of eight is run as two sets of four where AVX-512 is missing (a 64-byte
// vector type compiled for AVX went through memory: measured 165 ns a RHS against 106).
using Lanes8 = double __attribute__((vector_size(64)));
using Lanes4 = double __attribute__((vector_size(32)));

}  // namespace

namespace {
using Isa = AlphaPolynomials::InstructionSet;
using Block = AlphaPolynomials::Block;
Isa widest_supported();
void horner_all_avx512(const Block* blocks, double RAL, double* H);
void horner_all_avx(const Block* blocks, double RAL, double* H);
void horner_all_sse2(const Block* blocks, double RAL, double* H);
void horner_all_with_slopes_avx512(const Block* blocks, const Block* slopes, double RAL, double* H, double* DH);
void horner_all_with_slopes_avx(const Block* blocks, const Block* slopes, double RAL, double* H, double* DH);
void horner_all_with_slopes_sse2(const Block* blocks, const Block* slopes, double RAL, double* H, double* DH);
}  // namespace

AlphaPolynomials::AlphaPolynomials(const double* E)
    : kernel_(horner_all_sse2), slope_kernel_(horner_all_with_slopes_sse2) {
    switch (widest_supported()) {
        case Isa::avx512: kernel_ = horner_all_avx512, slope_kernel_ = horner_all_with_slopes_avx512; break;
        case Isa::avx: kernel_ = horner_all_avx, slope_kernel_ = horner_all_with_slopes_avx; break;
        case Isa::sse2: break;
    }
    static_assert(kWidth * sizeof(double) == sizeof(Lanes8));
    blocks_.fill(Block{});  // unused lanes: zero polynomials about 0
    slope_blocks_.fill(Block{});
    for (std::size_t i = 0; i < generated::kAlphaLaneCount; ++i) {
        const generated::AlphaLane& lane = generated::kAlphaLanes[i];
        Block& b = blocks_[i / kWidth];
        const std::size_t l = i % kWidth;
        b.centre[l] = lane.centre;
        for (int k = 0; k <= lane.degree; ++k) b.c[k][l] = E[lane.base + k];
        // The slope's coefficients k E[k], formed as the families form them (k = 1: E[1] itself).
        Block& d = slope_blocks_[i / kWidth];
        d.centre[l] = lane.centre;
        for (int k = 1; k <= lane.degree; ++k) d.c[k - 1][l] = k == 1 ? E[lane.base + 1] : double(k) * E[lane.base + k];
    }
}

namespace {

constexpr int kBlocks = AlphaPolynomials::kBlocks;

// A set of lanes (a block, or half a block) has its first lane's degree: the lanes are sorted by
// descending degree, and that is known when compiling. Slope blocks: one degree less.
constexpr int lane_degree(int lane, int less) { return generated::kAlphaLanes[lane].degree - less; }
static_assert(lane_degree(0, 0) <= AlphaPolynomials::kMaxDegree, "the largest degree fits a block");
static_assert(lane_degree(generated::kAlphaLaneCount - 1, 1) >= 0, "every lane has degree >= 1");

template <class V>
[[gnu::always_inline]] inline V load(const double* p) {
    V v;
    __builtin_memcpy(&v, p, sizeof(V));
    return v;
}

// Horner on every set of lanes: h = c[n]; h = h * x + c[k] for k = n-1 .. 0, as the scalar
// families compute c[k] + x * (...); one set's chain after the other (unrolled, the degrees are
// known when compiling), each set's x and h in two registers and its result stored straight into
// H. The out-of-order core overlaps the independent chains by itself: keeping every set's x and h
// live at once, step k of all sets side by side, needed 32 vector registers (16 exist), spilled
// them, and copied the results out through the stack (328 instructions an evaluation under AVX,
// against 174 now). V: eight or four lanes a set; Less = 1 for the slope blocks.
template <int Less, class V>
[[gnu::always_inline]] inline void horner_blocks(const Block* blocks, double RAL, double* H) {
    constexpr int kLanes = sizeof(V) / sizeof(double), kPerBlock = AlphaPolynomials::kWidth / kLanes;
    constexpr int kSets = kBlocks * kPerBlock;
    static_assert(AlphaPolynomials::kWidth % kLanes == 0);
    // Lane s * kLanes of the coefficient row c[k] of set s's block.
    auto at = [](int s, const double(&row)[AlphaPolynomials::kWidth]) { return row + (s % kPerBlock) * kLanes; };
    auto degree = [](int s) { return s * kLanes < int(generated::kAlphaLaneCount) ? lane_degree(s * kLanes, Less) : 0; };
#pragma GCC unroll 16
    for (int s = 0; s < kSets; ++s) {
        const Block& b = blocks[s / kPerBlock];
        const V x = RAL - load<V>(at(s, b.centre));
        V h = load<V>(at(s, b.c[degree(s)]));
#pragma GCC unroll 16
        for (int k = AlphaPolynomials::kMaxDegree - 1; k >= 0; --k) {
            if (k < degree(s)) h = h * x + load<V>(at(s, b.c[k]));
        }
        __builtin_memcpy(H + s * kLanes, &h, sizeof(V));
    }
}

// The same code compiled for AVX-512, AVX and the baseline (SSE2), chosen at run time.
__attribute__((target("avx512f"))) void horner_all_avx512(const Block* blocks, double RAL, double* H) {
    horner_blocks<0, Lanes8>(blocks, RAL, H);
}
__attribute__((target("avx"))) void horner_all_avx(const Block* blocks, double RAL, double* H) {
    horner_blocks<0, Lanes4>(blocks, RAL, H);
}
void horner_all_sse2(const Block* blocks, double RAL, double* H) { horner_blocks<0, Lanes4>(blocks, RAL, H); }
__attribute__((target("avx512f"))) void horner_all_with_slopes_avx512(const Block* blocks, const Block* slopes,
                                                                      double RAL, double* H, double* DH) {
    horner_blocks<0, Lanes8>(blocks, RAL, H);
    horner_blocks<1, Lanes8>(slopes, RAL, DH);
}
__attribute__((target("avx"))) void horner_all_with_slopes_avx(const Block* blocks, const Block* slopes, double RAL,
                                                               double* H, double* DH) {
    horner_blocks<0, Lanes4>(blocks, RAL, H);
    horner_blocks<1, Lanes4>(slopes, RAL, DH);
}
void horner_all_with_slopes_sse2(const Block* blocks, const Block* slopes, double RAL, double* H, double* DH) {
    horner_blocks<0, Lanes4>(blocks, RAL, H);
    horner_blocks<1, Lanes4>(slopes, RAL, DH);
}

// The widest instruction set the CPU (and the operating system's saved register state) supports.
Isa widest_supported() {
    static const Isa isa = [] {
        __builtin_cpu_init();
        if (__builtin_cpu_supports("avx512f")) return Isa::avx512;
        if (__builtin_cpu_supports("avx")) return Isa::avx;
        return Isa::sse2;
    }();
    return isa;
}

void run(Isa isa, const Block* blocks, double RAL, double* H) {
    switch (isa) {
        case Isa::avx512: return horner_all_avx512(blocks, RAL, H);
        case Isa::avx: return horner_all_avx(blocks, RAL, H);
        case Isa::sse2: return horner_all_sse2(blocks, RAL, H);
    }
}
void run(Isa isa, const Block* blocks, const Block* slopes, double RAL, double* H, double* DH) {
    switch (isa) {
        case Isa::avx512: return horner_all_with_slopes_avx512(blocks, slopes, RAL, H, DH);
        case Isa::avx: return horner_all_with_slopes_avx(blocks, slopes, RAL, H, DH);
        case Isa::sse2: return horner_all_with_slopes_sse2(blocks, slopes, RAL, H, DH);
    }
}
void require_supported(Isa isa) {
    if (!AlphaPolynomials::cpu_supports(isa))
        throw std::invalid_argument("AlphaPolynomials: this CPU does not support the instruction set asked for");
}

}  // namespace

bool AlphaPolynomials::cpu_supports(InstructionSet isa) { return isa <= widest_supported(); }

void AlphaPolynomials::evaluate(double RAL, double* H, InstructionSet isa) const {
    require_supported(isa);
    run(isa, blocks_.data(), RAL, H);
}

void AlphaPolynomials::evaluate_with_slopes(double RAL, double* H, double* DH, InstructionSet isa) const {
    require_supported(isa);
    run(isa, blocks_.data(), slope_blocks_.data(), RAL, H, DH);
}

}  // namespace f15::model
