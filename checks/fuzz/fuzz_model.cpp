// libFuzzer target: the model at arbitrary finite and non-finite inputs (16 doubles from the
// bytes). The domain check must accept or reject cleanly; the fast and reference forms must
// evaluate without UB wherever the domain check accepts, and never crash where it rejects.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "f15/model/domain.hpp"
#include "f15/model/fast_model.hpp"
#include "f15/reference/model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 16 * sizeof(double)) return 0;
    double v[16];
    std::memcpy(v, data, sizeof v);
    f15::model::StateVector u(v);
    f15::model::ParamVector p(v + 8);
    static const f15::model::FastModel fast;
    bool inside = true;
    try {
        f15::model::check_state(u);
        f15::model::check_params(p);
    } catch (const f15::model::DomainError&) {
        inside = false;
    }
    // Evaluated either way: outside the domain the numbers mean nothing, but nothing may crash.
    f15::model::Jacobians jac;
    const auto f = fast.rhs_and_jacobians(u, p, jac);
    const auto g = fast.rhs(u, p);
    std::array<long double, 8> U, PAR;
    for (int i = 0; i < 8; ++i) U[i] = u[i], PAR[i] = p[i];
    const auto r = f15::reference::FUNX(U, PAR);
    if (inside && std::abs(p[0]) < 90 && std::abs(p[1]) < 90 && std::abs(p[2]) < 90) {
        // Inside the domain, with controls within any physical travel, both forms are finite.
        for (int i = 0; i < 8; ++i) {
            if (!std::isfinite(f[i]) || !std::isfinite(g[i]) || !std::isfinite(static_cast<double>(r[i]))) {
                // Finite inputs can still overflow (V^2 at V = 1e300): only flag moderate inputs.
                bool moderate = true;
                for (double x : v) moderate = moderate && std::abs(x) < 1e6;
                if (moderate) __builtin_trap();
            }
        }
    }
    return 0;
}
