#include "f15/engine/condensed_solver.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace f15::engine {

namespace {

// A usable diagonal (no exactly singular pivot): every |d_k| above 1e-14 of the largest.
bool full_rank(const double* diag, int stride, int k) {
    double largest = 0.0;
    for (int d = 0; d < k; ++d) largest = std::max(largest, std::abs(diag[d * stride]));
    for (int d = 0; d < k; ++d)
        if (!(std::abs(diag[d * stride]) > 1e-14 * largest)) return false;
    return largest > 0.0 && std::isfinite(largest);
}

// Gaussian elimination with partial pivoting of the first k columns of the rows x cols
// column-major A (leading dimension rows), in place; the other columns are transformed alike.
// piv[c]: the row swapped with row c. Returns the sign of the permutation.
int lu_eliminate(double* A, int rows, int cols, int k, int* piv) {
    int sign = 1;
    for (int c = 0; c < k; ++c) {
        double* col = A + std::size_t(c) * rows;
        int p = c;
        double best = std::abs(col[c]);
        for (int i = c + 1; i < rows; ++i)
            if (std::abs(col[i]) > best) best = std::abs(col[i]), p = i;
        piv[c] = p;
        if (p != c) {
            sign = -sign;
            for (int q = 0; q < cols; ++q) std::swap(A[std::size_t(q) * rows + c], A[std::size_t(q) * rows + p]);
        }
        const double pivot = col[c];
        if (pivot == 0.0) continue;  // singular: caught by full_rank
        const double inv = 1.0 / pivot;
        for (int i = c + 1; i < rows; ++i) col[i] *= inv;
        for (int q = c + 1; q < cols; ++q) {
            double* dst = A + std::size_t(q) * rows;
            const double a = dst[c];
            if (a == 0.0) continue;
            for (int i = c + 1; i < rows; ++i) dst[i] -= col[i] * a;
        }
    }
    return sign;
}

// The same transformation (P then L^-1) applied to a vector of length rows: every interchange
// first (the stored multipliers were swapped along with their rows), then the unit lower L.
void lu_apply(const double* A, int rows, int k, const int* piv, double* v) {
    for (int c = 0; c < k; ++c)
        if (piv[c] != c) std::swap(v[c], v[piv[c]]);
    for (int c = 0; c < k; ++c) {
        const double a = v[c];
        if (a == 0.0) continue;
        const double* col = A + std::size_t(c) * rows;
        for (int i = c + 1; i < rows; ++i) v[i] -= col[i] * a;
    }
}

// Householder QR of the first k columns of the rows x cols column-major A, in place (the
// reflections' vectors below the diagonal with an implicit 1, R on and above it; Eigen's and
// LAPACK's convention), the other columns transformed alike. Returns det(Q) (-1 per reflection).
int qr_eliminate(double* A, int rows, int cols, int k, double* tau) {
    int sign = 1;
    for (int c = 0; c < k; ++c) {
        double* col = A + std::size_t(c) * rows;
        const double c0 = col[c];
        double tail = 0.0;
        for (int i = c + 1; i < rows; ++i) tail += col[i] * col[i];
        if (tail <= std::numeric_limits<double>::min()) {
            tau[c] = 0.0;
            for (int i = c + 1; i < rows; ++i) col[i] = 0.0;
            continue;
        }
        double beta = std::sqrt(c0 * c0 + tail);
        if (c0 >= 0.0) beta = -beta;
        const double scale = 1.0 / (c0 - beta);
        for (int i = c + 1; i < rows; ++i) col[i] *= scale;
        tau[c] = (beta - c0) / beta;
        col[c] = beta;
        sign = -sign;
        for (int q = c + 1; q < cols; ++q) {
            double* dst = A + std::size_t(q) * rows;
            double w = dst[c];
            for (int i = c + 1; i < rows; ++i) w += col[i] * dst[i];
            w *= tau[c];
            dst[c] -= w;
            for (int i = c + 1; i < rows; ++i) dst[i] -= w * col[i];
        }
    }
    return sign;
}

// Q^T applied to a vector of length rows.
void qr_apply(const double* A, int rows, int k, const double* tau, double* v) {
    for (int c = 0; c < k; ++c) {
        if (tau[c] == 0.0) continue;
        const double* col = A + std::size_t(c) * rows;
        double w = v[c];
        for (int i = c + 1; i < rows; ++i) w += col[i] * v[i];
        w *= tau[c];
        v[c] -= w;
        for (int i = c + 1; i < rows; ++i) v[i] -= w * col[i];
    }
}

// K = B U^-1 for the 2 x k B (leading dimension 2) and the upper triangular k x k U inside A
// (leading dimension lda): K U = B column by column.
void right_solve_upper(const double* U, int lda, int k, const double* B, int ldb, double* K) {
    for (int c = 0; c < k; ++c)
        for (int r = 0; r < 2; ++r) {
            double s = B[std::size_t(c) * ldb + r];
            for (int d = 0; d < c; ++d) s -= K[std::size_t(d) * 2 + r] * U[std::size_t(c) * lda + d];
            K[std::size_t(c) * 2 + r] = s / U[std::size_t(c) * lda + c];
        }
}

// x = U^-1 (x) in place, U upper k x k inside A (leading dimension lda).
void solve_upper(const double* U, int lda, int k, double* x) {
    for (int c = k - 1; c >= 0; --c) {
        const double v = (x[c] /= U[std::size_t(c) * lda + c]);
        if (v == 0.0) continue;
        const double* col = U + std::size_t(c) * lda;
        for (int i = 0; i < c; ++i) x[i] -= col[i] * v;
    }
}

// D (2 x cols, leading dimension ldd) -= K (2 x k) T (k x cols, leading dimension ldt).
void subtract_product(const double* K, int k, const double* T, int ldt, int cols, double* D, int ldd) {
    for (int q = 0; q < cols; ++q) {
        double s0 = 0.0, s1 = 0.0;
        const double* t = T + std::size_t(q) * ldt;
        for (int d = 0; d < k; ++d) {
            s0 += K[2 * d] * t[d];
            s1 += K[2 * d + 1] * t[d];
        }
        D[std::size_t(q) * ldd] -= s0;
        D[std::size_t(q) * ldd + 1] -= s1;
    }
}

}  // namespace

CondensedSolver::CondensedSolver(int n, int ntst, int ncol)
    : n_(n), N_(ntst), m_(ncol), ni_(n * (ncol - 1)), nm_(n * ncol), w_(2 * n + 2),
      interior_(ntst, Matrix(n * ncol, n * (ncol - 1) + 2 * n + 2)),
      interior_piv_(ntst, std::vector<int>(n * (ncol - 1))),
      interior_K_(ntst, Matrix(2, n * (ncol - 1))),
      chain_(ntst, Matrix(2 * n, 3 * n + 2)),
      chain_tau_(ntst, Vector(n)),
      chain_K_(ntst, Matrix(2, n)),
      final_(2 * n + 2),
      Eb_(2, n * (ntst + 1)), Eg_(2, 2), X_(n, n), Y_(n, n), Z_(n, 2), F_(2 * n + 2, 2 * n + 2),
      t_(n * ncol, ntst), v_(2 * n, ntst), frhs_(2 * n + 2), y_(2 * n + 2), ends_(2 * n + 2) {}

bool CondensedSolver::factorize(const std::vector<Matrix>& blocks, const std::vector<Matrix>& globals, const Matrix& border) {
    const int n = n_, nm = nm_, ni = ni_, w = w_;
    // The border rows on the end nodes and the globals, updated as unknowns are eliminated.
    for (int j = 0; j <= N_; ++j) Eb_.middleCols(n * j, n) = border.middleCols(n * (j * m_), n);
    Eg_ = border.rightCols(2);
    sign_ = 1;
    log_abs_det_ = 0.0;
    // Stage 1: per interval, the interior nodes; left: [P_j Q_j G_j] on (u_j, u_j+1, g).
    for (int j = 0; j < N_; ++j) {
        Matrix& A = interior_[j];
        const Matrix& B = blocks[j];
        A.leftCols(ni) = B.middleCols(n, ni);
        A.middleCols(ni, n) = B.leftCols(n);
        A.middleCols(ni + n, n) = B.rightCols(n);
        A.rightCols(2) = globals[j];
        sign_ *= lu_eliminate(A.data(), nm, ni + w, ni, interior_piv_[j].data());
        if (!full_rank(A.data(), nm + 1, ni)) return false;
        for (int d = 0; d < ni; ++d) {
            if (A(d, d) < 0.0) sign_ = -sign_;
            log_abs_det_ += std::log(std::abs(A(d, d)));
        }
        double* K = interior_K_[j].data();
        right_solve_upper(A.data(), nm, ni, border.data() + std::size_t(n * (j * m_ + 1)) * 2, 2, K);
        const double* top = A.data() + std::size_t(ni) * nm;
        subtract_product(K, ni, top, nm, n, Eb_.data() + std::size_t(n * j) * 2, 2);
        subtract_product(K, ni, top + std::size_t(n) * nm, nm, n, Eb_.data() + std::size_t(n * (j + 1)) * 2, 2);
        subtract_product(K, ni, top + std::size_t(2 * n) * nm, nm, 2, Eg_.data(), 2);
    }
    // Stage 2: the running equation X u_0 + Y u_j + Z g, and u_j eliminated against interval j.
    {
        const Matrix& A = interior_[0];
        X_ = A.block(ni, ni, n, n);
        Y_ = A.block(ni, ni + n, n, n);
        Z_ = A.block(ni, ni + 2 * n, n, 2);
    }
    for (int j = 1; j < N_; ++j) {
        Matrix& C = chain_[j];  // columns: u_j | u_0, u_j+1, g
        const Matrix& A = interior_[j];
        C.setZero();
        C.topLeftCorner(n, n) = Y_;
        C.bottomLeftCorner(n, n) = A.block(ni, ni, n, n);
        C.block(0, n, n, n) = X_;
        C.block(0, 3 * n, n, 2) = Z_;
        C.block(n, 2 * n, n, n) = A.block(ni, ni + n, n, n);
        C.block(n, 3 * n, n, 2) = A.block(ni, ni + 2 * n, n, 2);
        sign_ *= qr_eliminate(C.data(), 2 * n, n + w, n, chain_tau_[j].data());
        if (!full_rank(C.data(), 2 * n + 1, n)) return false;
        for (int d = 0; d < n; ++d) {
            if (C(d, d) < 0.0) sign_ = -sign_;
            log_abs_det_ += std::log(std::abs(C(d, d)));
        }
        X_ = C.block(n, n, n, n);
        Y_ = C.block(n, 2 * n, n, n);
        Z_ = C.block(n, 3 * n, n, 2);
        double* K = chain_K_[j].data();
        right_solve_upper(C.data(), 2 * n, n, Eb_.data() + std::size_t(n * j) * 2, 2, K);
        const double* top = C.data() + std::size_t(n) * 2 * n;
        subtract_product(K, n, top, 2 * n, n, Eb_.data(), 2);
        subtract_product(K, n, top + std::size_t(n) * 2 * n, 2 * n, n, Eb_.data() + std::size_t(n * (j + 1)) * 2, 2);
        subtract_product(K, n, top + std::size_t(2 * n) * 2 * n, 2 * n, 2, Eg_.data(), 2);
    }
    // Stage 3: the running equation, periodicity u_N - u_0 and the border rows.
    F_.setZero();
    F_.block(0, 0, n, n) = X_;
    F_.block(0, n, n, n) = Y_;
    F_.block(0, 2 * n, n, 2) = Z_;
    F_.block(n, 0, n, n).diagonal().setConstant(-1.0);
    F_.block(n, n, n, n).diagonal().setConstant(1.0);
    F_.block(2 * n, 0, 2, n) = Eb_.leftCols(n);
    F_.block(2 * n, n, 2, n) = Eb_.rightCols(n);
    F_.block(2 * n, 2 * n, 2, 2) = Eg_;
    if (!F_.allFinite()) return false;
    final_.compute(F_);
    const double det = final_.determinant();
    if (det < 0.0) sign_ = -sign_;
    for (int d = 0; d < w; ++d) log_abs_det_ += std::log(std::abs(final_.matrixLU()(d, d)));
    return std::abs(det) > 0.0 && final_.rcond() > 1e-15;
}

Vector CondensedSolver::solve(const Vector& rhs) const {
    Vector x(size());
    solve_into(rhs, x);
    return x;
}

void CondensedSolver::solve_into(const Vector& rhs, Vector& x) const {
    const int n = n_, nm = nm_, ni = ni_, w = w_;
    if (x.size() != size()) x.resize(size());
    double rb0 = rhs[size() - 2], rb1 = rhs[size() - 1];
    for (int j = 0; j < N_; ++j) {
        double* t = t_.data() + std::size_t(j) * nm;
        std::copy(rhs.data() + std::size_t(nm) * j, rhs.data() + std::size_t(nm) * (j + 1), t);
        lu_apply(interior_[j].data(), nm, ni, interior_piv_[j].data(), t);
        const double* K = interior_K_[j].data();
        for (int d = 0; d < ni; ++d) rb0 -= K[2 * d] * t[d], rb1 -= K[2 * d + 1] * t[d];
    }
    // The chain: v_j = Q_j^T [s; reduced_j], rho2_j its first n, s its last n.
    const double* s = t_.data() + ni;  // reduced_0
    for (int j = 1; j < N_; ++j) {
        double* v = v_.data() + std::size_t(j) * 2 * n;
        std::copy(s, s + n, v);
        std::copy(t_.data() + std::size_t(j) * nm + ni, t_.data() + std::size_t(j) * nm + nm, v + n);
        qr_apply(chain_[j].data(), 2 * n, n, chain_tau_[j].data(), v);
        const double* K = chain_K_[j].data();
        for (int d = 0; d < n; ++d) rb0 -= K[2 * d] * v[d], rb1 -= K[2 * d + 1] * v[d];
        s = v + n;
    }
    for (int a = 0; a < n; ++a) {
        frhs_[a] = s[a];
        frhs_[n + a] = rhs[std::size_t(nm) * N_ + a];
    }
    frhs_[2 * n] = rb0;
    frhs_[2 * n + 1] = rb1;
    y_ = final_.solve(frhs_);
    // Back substitution: u_0, u_N and g, then u_(N-1) .. u_1, then every interval's interior.
    const auto node = [&](int j) { return x.data() + std::size_t(n) * (j * m_); };
    std::copy(y_.data(), y_.data() + n, node(0));
    std::copy(y_.data() + n, y_.data() + 2 * n, node(N_));
    x[size() - 2] = y_[2 * n];
    x[size() - 1] = y_[2 * n + 1];
    // ends_ = (u_0 or u_j, u_j+1, g).
    for (int j = N_ - 1; j >= 1; --j) {
        const Matrix& C = chain_[j];
        double* u = node(j);
        const double* v = v_.data() + std::size_t(j) * 2 * n;
        std::copy(v, v + n, u);
        for (int q = 0; q < w; ++q) {
            const double e = q < n ? y_[q] : q < 2 * n ? node(j + 1)[q - n] : y_[q];
            if (e == 0.0) continue;
            const double* col = C.data() + std::size_t(n + q) * 2 * n;
            for (int i = 0; i < n; ++i) u[i] -= col[i] * e;
        }
        solve_upper(C.data(), 2 * n, n, u);
    }
    for (int j = 0; j < N_; ++j) {
        const Matrix& A = interior_[j];
        double* xi = x.data() + std::size_t(n) * (j * m_ + 1);
        const double* t = t_.data() + std::size_t(j) * nm;
        std::copy(t, t + ni, xi);
        for (int q = 0; q < w; ++q) {
            const double e = q < n ? node(j)[q] : q < 2 * n ? node(j + 1)[q - n] : y_[q];
            if (e == 0.0) continue;
            const double* col = A.data() + std::size_t(ni + q) * nm;
            for (int i = 0; i < ni; ++i) xi[i] -= col[i] * e;
        }
        solve_upper(A.data(), nm, ni, xi);
    }
}

}  // namespace f15::engine
