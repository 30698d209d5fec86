#include "alpha_polynomials.hpp"

#include <algorithm>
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
using Blocks = AlphaPolynomials::Blocks;
Isa widest_supported();
void horner_all_avx512(const Blocks& blocks, double RAL, double* H);
void horner_all_avx(const Blocks& blocks, double RAL, double* H);
void horner_all_sse2(const Blocks& blocks, double RAL, double* H);
void horner_all_with_slopes_avx512(const Blocks& blocks, const Blocks& slopes, double RAL, double* H, double* DH);
void horner_all_with_slopes_avx(const Blocks& blocks, const Blocks& slopes, double RAL, double* H, double* DH);
void horner_all_with_slopes_sse2(const Blocks& blocks, const Blocks& slopes, double RAL, double* H, double* DH);

// Lane l of the blocks b (values) and d (slopes): the polynomial `lane` and its derivative.
void set_lane(Block& b, Block& d, std::size_t l, const generated::AlphaLane& lane, const double* E) {
    b.centre[l] = lane.centre;
    for (int k = 0; k <= lane.degree; ++k) b.c[k][l] = E[lane.base + k];
    // The slope's coefficients k E[k], formed as the families form them (k = 1: E[1] itself).
    d.centre[l] = lane.centre;
    for (int k = 1; k <= lane.degree; ++k) d.c[k - 1][l] = k == 1 ? E[lane.base + 1] : double(k) * E[lane.base + k];
}
}  // namespace

AlphaPolynomials::AlphaPolynomials(const double* E)
    : kernel_(horner_all_sse2), slope_kernel_(horner_all_with_slopes_sse2) {
    switch (widest_supported()) {
        case Isa::avx512: kernel_ = horner_all_avx512, slope_kernel_ = horner_all_with_slopes_avx512; break;
        case Isa::avx: kernel_ = horner_all_avx, slope_kernel_ = horner_all_with_slopes_avx; break;
        case Isa::sse2: break;
    }
    static_assert(kWidth * sizeof(double) == sizeof(Lanes8));
    values_.lanes.fill(Block{});  // unused lanes: zero polynomials about 0
    values_.pieces.fill(Block{});
    // The interval search's weights (interval_offset), in bytes of an interval's blocks.
    for (std::size_t i = 0; i < generated::kAlphaIntervalStartCount; ++i)
        values_.interval_weights[i] = double((i / 4 + 1) * kPieceBlocks * sizeof(Block));
    slopes_ = values_;
    for (std::size_t i = 0; i < generated::kAlphaLaneCount; ++i)
        set_lane(values_.lanes[i / kWidth], slopes_.lanes[i / kWidth], i % kWidth, generated::kAlphaLanes[i], E);
    // Interval k's blocks: family f's piece there in lane f.
    for (std::size_t k = 0; k < generated::kAlphaIntervalCount; ++k)
        for (std::size_t f = 0; f < generated::kAlphaIntervalFamilyCount; ++f) {
            const std::size_t b = k * kPieceBlocks + f / kWidth;
            set_lane(values_.pieces[b], slopes_.pieces[b], f % kWidth,
                     generated::kAlphaPieces[generated::kAlphaIntervalPieces[k][f]], E);
        }
}

namespace {

// The degree of each set of kLanes lanes, known when compiling (Less = 1 for the slopes: one
// less, a constant's slope being the zero its coefficients hold). The lanes are sorted by
// descending degree: a set has its first lane's. A set of pieces has the largest degree of the
// pieces its lanes take on any interval (a piece of lower degree starts with zeros, and
// 0 * x + c = c exactly).
template <int Less, int kLanes>
struct LaneSets {
    static constexpr int count = (generated::kAlphaLaneCount + kLanes - 1) / kLanes;
    static constexpr std::array<int, count> degree = [] {
        std::array<int, count> d{};
        for (int s = 0; s < count; ++s) d[s] = std::max(generated::kAlphaLanes[s * kLanes].degree - Less, 0);
        return d;
    }();
};
template <int Less, int kLanes>
struct PieceSets {
    static constexpr int count = (generated::kAlphaIntervalFamilyCount + kLanes - 1) / kLanes;
    static constexpr std::array<int, count> degree = [] {
        std::array<int, count> d{};
        for (const auto& row : generated::kAlphaIntervalPieces)
            for (std::size_t f = 0; f < row.size(); ++f)
                d[f / kLanes] = std::max(d[f / kLanes], generated::kAlphaPieces[row[f]].degree - Less);
        return d;
    }();
    // At NaN every lane is then NaN, the slopes' too, as the families give.
    static_assert(*std::min_element(degree.begin(), degree.end()) >= 1);
};
static_assert(LaneSets<0, 4>::degree[0] <= AlphaPolynomials::kMaxDegree &&
                  PieceSets<0, 4>::degree[0] <= AlphaPolynomials::kMaxDegree,
              "the largest degree fits a block");
static_assert(generated::kAlphaLanes[generated::kAlphaLaneCount - 1].degree >= 1, "every lane has degree >= 1");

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
// against 174 then). V: eight or four lanes a set; Sets: LaneSets or PieceSets.
template <class Sets, class V>
[[gnu::always_inline]] inline void horner_sets(const Block* blocks, double RAL, double* H) {
    constexpr int kLanes = sizeof(V) / sizeof(double), kPerBlock = AlphaPolynomials::kWidth / kLanes;
    static_assert(AlphaPolynomials::kWidth % kLanes == 0 && Sets::count <= 16);
    // Lane s * kLanes of the coefficient row c[k] of set s's block.
    auto at = [](int s, const double(&row)[AlphaPolynomials::kWidth]) { return row + (s % kPerBlock) * kLanes; };
#pragma GCC unroll 16
    for (int s = 0; s < Sets::count; ++s) {
        const Block& b = blocks[s / kPerBlock];
        const V x = RAL - load<V>(at(s, b.centre));
        V h = load<V>(at(s, b.c[Sets::degree[s]]));
#pragma GCC unroll 16
        for (int k = AlphaPolynomials::kMaxDegree - 1; k >= 0; --k) {
            if (k < Sets::degree[s]) h = h * x + load<V>(at(s, b.c[k]));
        }
        __builtin_memcpy(H + s * kLanes, &h, sizeof(V));
    }
}

// RAL's alpha interval (generated_slots.hpp), the number of kAlphaIntervalStarts s with RAL >= s,
// without a branch, as the offset of its blocks of pieces. The starts, four a set, ascend in every
// lane, so lane j passes the sets 0 .. m_j - 1; taking set s's weight (s + 1) where it passes
// leaves m_j in lane j (one blend a set), and the interval is the sum of the lanes. The weights
// are in bytes of an interval's blocks, so that the sum is their offset. Comparisons are exact:
// every instruction set finds the same interval.
[[gnu::always_inline]] inline std::ptrdiff_t interval_offset(const Blocks& blocks, double RAL) {
    constexpr int kSets = generated::kAlphaIntervalStartCount / 4;
    static_assert(generated::kAlphaIntervalStartCount % 4 == 0);
    Lanes4 offset = {};
#pragma GCC unroll 8
    for (int s = 0; s < kSets; ++s) {
        const Lanes4 start = load<Lanes4>(generated::kAlphaIntervalStarts.data() + 4 * s);
        offset = RAL >= start ? load<Lanes4>(blocks.interval_weights.data() + 4 * s) : offset;
    }
    const auto half = __builtin_shufflevector(offset, offset, 0, 1) + __builtin_shufflevector(offset, offset, 2, 3);
    return static_cast<std::ptrdiff_t>(half[0] + half[1]);
}

// The lanes, then the pieces of RAL's interval (at `interval`: interval_offset; Less = 1: the
// slopes).
template <int Less, class V>
[[gnu::always_inline]] inline void horner_all(const Blocks& blocks, std::ptrdiff_t interval, double RAL, double* H) {
    constexpr int kLanes = sizeof(V) / sizeof(double);
    horner_sets<LaneSets<Less, kLanes>, V>(blocks.lanes.data(), RAL, H);
    const auto* pieces = reinterpret_cast<const Block*>(reinterpret_cast<const char*>(blocks.pieces.data()) + interval);
    horner_sets<PieceSets<Less, kLanes>, V>(pieces, RAL, H + generated::kAlphaPieceValues);
}
template <class V>
[[gnu::always_inline]] inline void horner_all(const Blocks& blocks, double RAL, double* H) {
    horner_all<0, V>(blocks, interval_offset(blocks, RAL), RAL, H);
}
template <class V>
[[gnu::always_inline]] inline void horner_all(const Blocks& blocks, const Blocks& slopes, double RAL, double* H,
                                              double* DH) {
    const std::ptrdiff_t interval = interval_offset(blocks, RAL);  // the same offset in the slopes' blocks
    horner_all<0, V>(blocks, interval, RAL, H);
    horner_all<1, V>(slopes, interval, RAL, DH);
}

// The same code compiled for AVX-512, AVX and the baseline (SSE2), chosen at run time.
__attribute__((target("avx512f"))) void horner_all_avx512(const Blocks& blocks, double RAL, double* H) {
    horner_all<Lanes8>(blocks, RAL, H);
}
__attribute__((target("avx"))) void horner_all_avx(const Blocks& blocks, double RAL, double* H) {
    horner_all<Lanes4>(blocks, RAL, H);
}
void horner_all_sse2(const Blocks& blocks, double RAL, double* H) { horner_all<Lanes4>(blocks, RAL, H); }
__attribute__((target("avx512f"))) void horner_all_with_slopes_avx512(const Blocks& blocks, const Blocks& slopes,
                                                                      double RAL, double* H, double* DH) {
    horner_all<Lanes8>(blocks, slopes, RAL, H, DH);
}
__attribute__((target("avx"))) void horner_all_with_slopes_avx(const Blocks& blocks, const Blocks& slopes, double RAL,
                                                               double* H, double* DH) {
    horner_all<Lanes4>(blocks, slopes, RAL, H, DH);
}
void horner_all_with_slopes_sse2(const Blocks& blocks, const Blocks& slopes, double RAL, double* H, double* DH) {
    horner_all<Lanes4>(blocks, slopes, RAL, H, DH);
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

void run(Isa isa, const Blocks& blocks, double RAL, double* H) {
    switch (isa) {
        case Isa::avx512: return horner_all_avx512(blocks, RAL, H);
        case Isa::avx: return horner_all_avx(blocks, RAL, H);
        case Isa::sse2: return horner_all_sse2(blocks, RAL, H);
    }
}
void run(Isa isa, const Blocks& blocks, const Blocks& slopes, double RAL, double* H, double* DH) {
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
    run(isa, values_, RAL, H);
}

void AlphaPolynomials::evaluate_with_slopes(double RAL, double* H, double* DH, InstructionSet isa) const {
    require_supported(isa);
    run(isa, values_, slopes_, RAL, H, DH);
}

}  // namespace f15::model
