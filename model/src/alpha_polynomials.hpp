#pragma once
// The coefficient families' polynomials in alpha, evaluated together: every polynomial group of
// degree >= 1 in RAL, of every piece (generated_slots.hpp's kAlphaLanes, 62 of them), four at a
// time in SIMD lanes. The families then select their piece's value from the batch (NAME_h in
// generated_families.hpp) instead of each running its own Horner chain.
//
// Why: the fast RHS was bound by those chains (about half its time), one scalar multiply and add
// after another. The batch runs the very same Horner steps on the same doubles (a lane of lower
// degree than its block starts with zeros, and 0 * x + c = c exactly), so every value is
// bit-identical to the family's own evaluation; crosscheck_generated.cpp asserts that. The same
// holds for the slopes, which the Jacobian path reads.
#include <array>

#include "f15/model/generated_slots.hpp"

namespace f15::model {

class AlphaPolynomials {
public:
    static constexpr int kWidth = 4;  // lanes per block
    static constexpr int kBlocks = (generated::kAlphaLaneCount + kWidth - 1) / kWidth;
    static constexpr int kMaxDegree = 9;
    static constexpr std::size_t kValues = kBlocks * kWidth;

    // From the expanded literal table E (FastModel::expanded_literals).
    explicit AlphaPolynomials(const double* E);

    // H[i] = lane i's polynomial at RAL (rad), for i < kAlphaLaneCount; DH[i] its derivative in
    // RAL, as the families' _d forms compute it.
    void evaluate(double RAL, double* H) const;
    void evaluate_with_slopes(double RAL, double* H, double* DH) const;

    struct alignas(32) Block {
        double centre[kWidth];
        double c[kMaxDegree + 1][kWidth];  // c[k][lane]: the coefficient of x^k; zero above the lane's degree
    };

private:
    std::array<Block, kBlocks> blocks_;
    std::array<Block, kBlocks> slope_blocks_;  // the derivative polynomials, one degree less
};

}  // namespace f15::model
