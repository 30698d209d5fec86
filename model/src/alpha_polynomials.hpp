#pragma once
// The coefficient families' polynomials in alpha, evaluated together: every polynomial group of
// degree >= 1 in RAL (generated_slots.hpp's kAlphaLanes, 38 of them) and the piece each family
// piecewise in RAL alone takes at RAL (below), eight at a time in SIMD lanes (one AVX-512
// register, two AVX or four SSE2 ones, chosen at run time). The families then read their values
// from the batch (NAME_h in generated_families.hpp) instead of each running its own Horner chain.
//
// Why: the fast RHS was bound by those chains (about half its time), one scalar multiply and add
// after another. The batch runs the very same Horner steps on the same doubles (a lane of lower
// degree than its block starts with zeros, and 0 * x + c = c exactly), so every value is
// bit-identical to the family's own evaluation; crosscheck_families.cpp asserts that. The same
// holds for the slopes, which the Jacobian path reads.
//
// The families piecewise in RAL alone (nine: CFYP, CFYR, CMNR, ...) take one piece at a time:
// the batch finds RAL's alpha interval once for all of them (generated::kAlphaIntervalStarts)
// and computes only the piece each takes there (family f's into H[kAlphaPieceValues + f]), from
// the blocks of that interval's pieces, laid out lane by lane when the batch is built. So their
// other pieces are not computed, and no family tests its pieces' bounds (before: 24 lanes of
// pieces computed at every RAL, and about 60 instructions of comparisons and branches; now 3
// sets of four lanes and about 20 instructions of search, without a branch).
//
// Why eight lanes: the lanes are sorted by degree, so blocks of eight run 36 Horner steps where
// blocks of four run 69: AVX-512 does in one instruction what AVX does in two (the fast RHS, 106
// -> 90 ns). Without AVX-512 each block runs as two halves of four, each from its own degree, as
// before.
#include <array>

#include "f15/model/generated_slots.hpp"

namespace f15::model {

class AlphaPolynomials {
public:
    static constexpr int kWidth = 8;  // lanes per block
    static constexpr int kBlocks = (generated::kAlphaLaneCount + kWidth - 1) / kWidth;
    // An interval's blocks of pieces.
    static constexpr int kPieceBlocks = (generated::kAlphaIntervalFamilyCount + kWidth - 1) / kWidth;
    static constexpr int kMaxDegree = 9;
    static constexpr std::size_t kValues = (kBlocks + kPieceBlocks) * kWidth;
    static_assert(kBlocks * kWidth == generated::kAlphaPieceValues, "the pieces' values start the block after the lanes'");

    struct alignas(64) Block {
        double centre[kWidth];
        double c[kMaxDegree + 1][kWidth];  // c[k][lane]: the coefficient of x^k; zero above the lane's degree
    };
    // The lanes' blocks, and each interval's blocks of the pieces it selects (the same form).
    struct Blocks {
        std::array<Block, kBlocks> lanes;
        std::array<Block, generated::kAlphaIntervalCount * kPieceBlocks> pieces;
        // The interval search's weights: data, not constants, which GCC would broadcast into a
        // register for every set of starts (five instructions an evaluation).
        alignas(32) std::array<double, generated::kAlphaIntervalStartCount> interval_weights;
    };

    // From the expanded literal table E (FastModel::expanded_literals).
    explicit AlphaPolynomials(const double* E);

    // H[i] = lane i's polynomial at RAL (rad), for i < kAlphaLaneCount, and H[kAlphaPieceValues + f]
    // the piece family f takes at RAL; DH the derivatives in RAL, as the families' _d forms
    // compute them. In the widest instruction set the CPU has, chosen once when constructed (an
    // indirect call, inlined into the caller: no test per call).
    void evaluate(double RAL, double* H) const { kernel_(values_, RAL, H); }
    void evaluate_with_slopes(double RAL, double* H, double* DH) const {
        slope_kernel_(values_, slopes_, RAL, H, DH);
    }

    // The instruction sets the batch is compiled for; evaluate uses the widest the CPU has. All
    // give the same bits (plain multiplies and adds, never fused); the tests compare them. The
    // overloads taking an instruction set throw std::invalid_argument if the CPU lacks it.
    enum class InstructionSet { sse2, avx, avx512 };
    static bool cpu_supports(InstructionSet isa);
    void evaluate(double RAL, double* H, InstructionSet isa) const;
    void evaluate_with_slopes(double RAL, double* H, double* DH, InstructionSet isa) const;

private:
    Blocks values_;
    Blocks slopes_;  // the derivative polynomials, one degree less
    void (*kernel_)(const Blocks&, double, double*);
    void (*slope_kernel_)(const Blocks&, const Blocks&, double, double*, double*);
};

}  // namespace f15::model
