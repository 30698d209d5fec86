#pragma once
// The fast form of the model: double precision, Horner evaluation, the same piece selection as
// the reference, and the exact Jacobian of F with respect to the 8 states and the 8 parameters.
#include <array>
#include <memory>
#include <string>

#include "f15/model/evaluation_record.hpp"
#include "f15/model/types.hpp"
#include "f15/model/variant.hpp"

namespace f15::model {

class AlphaPolynomials;  // the families' alpha polynomials as one batch (model/src)

struct Jacobians {
    StateJacobian states;  // dF/dU
    ParamJacobian params;  // dF/dPAR
};

class FastModel {
public:
    explicit FastModel(ModelVariant variant = ModelVariant{});

    const ModelVariant& variant() const { return variant_; }
    // The variant's literals re-expanded about each piece's middle, as the families read them.
    const std::array<double, generated::kExpandedCount>& expanded_literals() const { return expanded_; }

    // F(U, PAR) in the listing's units. Inputs are not validated here (see domain.hpp): the
    // analysis calls this in its inner loops on states it has already checked. Every call, this
    // and rhs_and_jacobians, counts in the calling thread's EvaluationRecord.
    StateVector rhs(const StateVector& u, const ParamVector& p, Coefficients* coefficients = nullptr) const;

    // F and its exact Jacobians in one pass (forward mode over the assembly, analytic partials of
    // every coefficient family).
    StateVector rhs_and_jacobians(const StateVector& u, const ParamVector& p, Jacobians& jac,
                                  Coefficients* coefficients = nullptr) const;

private:
    ModelVariant variant_;
    std::array<double, generated::kExpandedCount> expanded_;
    std::shared_ptr<const AlphaPolynomials> alpha_polynomials_;  // built from expanded_, immutable
};

// The sine and cosine kernel the fast form runs on this machine: "libmvec AVX2", "libmvec SSE4"
// or "libm" (glibc picks libmvec's kernel by the CPU; the kernels differ in the last bits, so
// results computed on machines with different kernels differ in the last bits too).
std::string trigonometry_kernel();

}  // namespace f15::model
