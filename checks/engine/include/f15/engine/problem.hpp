#pragma once
// The engine's view of a problem: u' = f(u, lambda) with its exact Jacobians. The engine knows
// nothing else about what it continues (no aircraft here).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

namespace f15::engine {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

class Problem {
public:
    virtual ~Problem() = default;
    virtual int dimension() const = 0;
    virtual Vector f(const Vector& u, double lambda) const = 0;
    // f, df/du and df/dlambda at one point.
    virtual void jacobians(const Vector& u, double lambda, Vector& f, Matrix& fu, Vector& flambda) const = 0;

    // A reason when (u, lambda) is outside the problem's domain (the continuation stops there).
    virtual std::optional<std::string> outside_domain(const Vector& /*u*/, double /*lambda*/) const { return {}; }
    // Identifies the smooth piece (u, lambda) lies in; problems with non-smooth right-hand sides
    // (piecewise curve fits) return a different value on each side of a breakpoint.
    virtual std::uint64_t smooth_piece(const Vector& /*u*/, double /*lambda*/) const { return 0; }
    // A short description of the breakpoint between two pieces, for reports.
    virtual std::string describe_breakpoint(std::uint64_t /*a*/, std::uint64_t /*b*/) const { return "breakpoint"; }
};

}  // namespace f15::engine
