#include "f15/engine/stability.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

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
    s.hopf_test = hopf_test(s.eigenvalues);
    s.noise = 1e3 * std::numeric_limits<double>::epsilon() * fu.norm();
    return s;
}

int Stability::unstable_beyond_noise() const {
    int n = 0;
    for (const auto& l : eigenvalues) n += l.real() > noise;
    return n;
}

int critical_complex_pair(const Eigenvalues& ev) {
    int best = -1;
    for (int i = 0; i < static_cast<int>(ev.size()); ++i) {
        if (ev[i].imag() > 0.0 && (best < 0 || std::abs(ev[i].real()) < std::abs(ev[best].real()))) best = i;
    }
    return best;
}

namespace {
// Eigen's real Schur form gives the two members of a complex pair as exact conjugates.
bool conjugates(const std::complex<double>& a, const std::complex<double>& b) {
    return a.imag() != 0.0 && a.real() == b.real() && a.imag() == -b.imag();
}
}  // namespace

double hopf_test(const Eigenvalues& ev) {
    // Only real factors can be negative: a sum involving one member of a complex pair has its
    // conjugate sum among the factors too, and the two multiply to |sum|^2 > 0.
    bool negative = false;
    double smallest = std::numeric_limits<double>::infinity();
    const int n = static_cast<int>(ev.size());
    for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
            const std::complex<double> sum = ev[i] + ev[j];
            smallest = std::min(smallest, std::abs(sum));
            const bool real_factor = (ev[i].imag() == 0.0 && ev[j].imag() == 0.0) || conjugates(ev[i], ev[j]);
            if (real_factor && sum.real() < 0.0) negative = !negative;
        }
    }
    if (n < 2) return 1.0;  // no pair: never a Hopf point
    return negative ? -smallest : smallest;
}

SmallestSum smallest_eigenvalue_sum(const Eigenvalues& ev) {
    SmallestSum s;
    double smallest = std::numeric_limits<double>::infinity();
    const int n = static_cast<int>(ev.size());
    for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
            const double m = std::abs(ev[i] + ev[j]);
            if (m < smallest) {
                smallest = m;
                s.i = i;
                s.j = j;
                s.complex_pair = conjugates(ev[i], ev[j]);
            }
        }
    }
    return s;
}

}  // namespace f15::engine
