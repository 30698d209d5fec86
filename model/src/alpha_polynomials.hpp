#pragma once
// The coefficient families' polynomials in alpha, evaluated together: every polynomial group of
// degree >= 1 in RAL, of every piece (generated_slots.hpp's kAlphaLanes, 62 of them), eight at a
// time in SIMD lanes (one AVX-512 register, two AVX or four SSE2 ones, chosen at run time). The
// families then select their piece's value from the batch (NAME_h in generated_families.hpp)
// instead of each running its own Horner chain.
//
// Why: the fast RHS was bound by those chains (about half its time), one scalar multiply and add
// after another. The batch runs the very same Horner steps on the same doubles (a lane of lower
// degree than its block starts with zeros, and 0 * x + c = c exactly), so every value is
// bit-identical to the family's own evaluation; crosscheck_families.cpp asserts that. The same
// holds for the slopes, which the Jacobian path reads.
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
    static constexpr int kMaxDegree = 9;
    static constexpr std::size_t kValues = kBlocks * kWidth;

    // From the expanded literal table E (FastModel::expanded_literals).
    explicit AlphaPolynomials(const double* E);

    // H[i] = lane i's polynomial at RAL (rad), for i < kAlphaLaneCount; DH[i] its derivative in
    // RAL, as the families' _d forms compute it. In the widest instruction set the CPU has,
    // chosen once when constructed (an indirect call, inlined into the caller: no test per call).
    void evaluate(double RAL, double* H) const { kernel_(blocks_.data(), RAL, H); }
    void evaluate_with_slopes(double RAL, double* H, double* DH) const {
        slope_kernel_(blocks_.data(), slope_blocks_.data(), RAL, H, DH);
    }

    // The instruction sets the batch is compiled for; evaluate uses the widest the CPU has. All
    // give the same bits (plain multiplies and adds, never fused); the tests compare them. The
    // overloads taking an instruction set throw std::invalid_argument if the CPU lacks it.
    enum class InstructionSet { sse2, avx, avx512 };
    static bool cpu_supports(InstructionSet isa);
    void evaluate(double RAL, double* H, InstructionSet isa) const;
    void evaluate_with_slopes(double RAL, double* H, double* DH, InstructionSet isa) const;

    struct alignas(64) Block {
        double centre[kWidth];
        double c[kMaxDegree + 1][kWidth];  // c[k][lane]: the coefficient of x^k; zero above the lane's degree
    };

private:
    std::array<Block, kBlocks> blocks_;
    std::array<Block, kBlocks> slope_blocks_;  // the derivative polynomials, one degree less
    void (*kernel_)(const Block*, double, double*);
    void (*slope_kernel_)(const Block*, const Block*, double, double*, double*);
};

}  // namespace f15::model
