#include "f15/engine/stability.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace f15::engine {

Stability stability_of(const Matrix& fu) {
    Eigen::EigenSolver<Matrix> solver(fu, /*computeEigenvectors=*/false);
    Stability s;
    const auto& ev = solver.eigenvalues();
    s.eigenvalues.assign(ev.data(), ev.data() + ev.size());
    // Sort by real part descending, then imaginary part descending, so output is reproducible.
    std::sort(s.eigenvalues.begin(), s.eigenvalues.end(), [](const auto& a, const auto& b) {
        return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
    });
    for (const auto& l : s.eigenvalues) {
        const bool complex = l.imag() != 0.0;  // Eigen's real Schur form: real eigenvalues have Im = 0
        if (complex) ++s.complex_count;
        if (l.real() > 0.0) {
            ++s.unstable;
            if (complex) ++s.unstable_complex;
        }
    }
    return s;
}

int critical_complex_pair(const Eigenvalues& ev) {
    int best = -1;
    for (int i = 0; i < static_cast<int>(ev.size()); ++i) {
        if (ev[i].imag() > 0.0 && (best < 0 || std::abs(ev[i].real()) < std::abs(ev[best].real()))) best = i;
    }
    return best;
}

}  // namespace f15::engine
