#include "alpha_polynomials.hpp"

namespace f15::model {
namespace {

// Lanes are passed only between inlined functions of one target, so the ABI note is moot.
#pragma GCC diagnostic ignored "-Wpsabi"

// Four doubles as one value: GCC and Clang compile arithmetic on it to two SSE2 instructions, or
// to one AVX instruction in the AVX version below. Plain IEEE multiplies and adds either way (no
// fused multiply-add: neither target has one), so both versions give the same bits.
using Lanes = double __attribute__((vector_size(32)));

}  // namespace

AlphaPolynomials::AlphaPolynomials(const double* E) {
    static_assert(kWidth * sizeof(double) == sizeof(Lanes));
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

using Block = AlphaPolynomials::Block;
constexpr int kBlocks = AlphaPolynomials::kBlocks;

// A block's degree is its first lane's (the lanes are sorted by descending degree), known when
// compiling. Slope blocks: the derivative polynomials, one degree less.
constexpr int block_degree(int b, int less) { return generated::kAlphaLanes[b * AlphaPolynomials::kWidth].degree - less; }
static_assert(block_degree(0, 0) <= AlphaPolynomials::kMaxDegree, "the largest degree fits a block");
static_assert(block_degree(kBlocks - 1, 1) >= 0, "every lane has degree >= 1");

[[gnu::always_inline]] inline Lanes load(const double* p) {
    Lanes v;
    __builtin_memcpy(&v, p, sizeof(Lanes));
    return v;
}

// Horner on every block: h = c[n]; h = h * x + c[k] for k = n-1 .. 0, as the scalar families
// compute c[k] + x * (...); the step k of all blocks of degree > k side by side (unrolled, the
// test is decided when compiling), so that the independent chains overlap. Less = 1 for the
// slope blocks.
template <int Less>
[[gnu::always_inline]] inline void horner_blocks(const Block* blocks, double RAL, double* H) {
    Lanes x[kBlocks], h[kBlocks];
    for (int b = 0; b < kBlocks; ++b) {
        x[b] = RAL - load(blocks[b].centre);
        h[b] = load(blocks[b].c[block_degree(b, Less)]);
    }
#pragma GCC unroll 16
    for (int k = AlphaPolynomials::kMaxDegree - 1; k >= 0; --k) {
#pragma GCC unroll 16
        for (int b = 0; b < kBlocks; ++b) {
            if (k < block_degree(b, Less)) h[b] = h[b] * x[b] + load(blocks[b].c[k]);
        }
    }
    for (int b = 0; b < kBlocks; ++b) __builtin_memcpy(H + b * AlphaPolynomials::kWidth, &h[b], sizeof(Lanes));
}

// The same code compiled twice, for AVX and for the baseline (SSE2), chosen at run time: the same
// IEEE operations in either (no fused multiply-add), so the same bits.
__attribute__((target("avx"))) void horner_all_avx(const Block* blocks, double RAL, double* H) {
    horner_blocks<0>(blocks, RAL, H);
}
void horner_all_sse2(const Block* blocks, double RAL, double* H) { horner_blocks<0>(blocks, RAL, H); }
__attribute__((target("avx"))) void horner_all_with_slopes_avx(const Block* blocks, const Block* slopes, double RAL,
                                                               double* H, double* DH) {
    horner_blocks<0>(blocks, RAL, H);
    horner_blocks<1>(slopes, RAL, DH);
}
void horner_all_with_slopes_sse2(const Block* blocks, const Block* slopes, double RAL, double* H, double* DH) {
    horner_blocks<0>(blocks, RAL, H);
    horner_blocks<1>(slopes, RAL, DH);
}

bool cpu_has_avx() {
    static const bool avx = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx") != 0;
    }();
    return avx;
}

}  // namespace

void AlphaPolynomials::evaluate(double RAL, double* H) const {
    if (cpu_has_avx()) horner_all_avx(blocks_.data(), RAL, H);
    else horner_all_sse2(blocks_.data(), RAL, H);
}

void AlphaPolynomials::evaluate_with_slopes(double RAL, double* H, double* DH) const {
    if (cpu_has_avx()) horner_all_with_slopes_avx(blocks_.data(), slope_blocks_.data(), RAL, H, DH);
    else horner_all_with_slopes_sse2(blocks_.data(), slope_blocks_.data(), RAL, H, DH);
}

}  // namespace f15::model
