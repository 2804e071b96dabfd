#pragma once
// Banded linear systems A x = b with kl sub- and ku super-diagonals: LU factorisation with partial
// pivoting inside the band (as LAPACK's gbtf2), O(n (kl + ku) kl) work, then any number of
// right-hand sides of any vector type. Interpolation and degree elevation produce such systems
// (B-spline collocation matrices have bandwidth of the degree); a dense inverse would be O(n^3).

#include "core/util/result.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace mf {

template <class T>
class BandedMatrix {
public:
    BandedMatrix(int n, int kl, int ku)
        : n_(n),
          kl_(kl),
          ku_(ku),
          width_(2 * kl + ku + 1),
          band_(static_cast<size_t>(n) * static_cast<size_t>(width_), T(0)),
          pivots_(static_cast<size_t>(n)) {}

    int size() const { return n_; }
    bool inBand(int i, int j) const { return j >= i - kl_ && j <= i + ku_; }

    // Element (i, j); j must lie in [i - kl, i + ku] (the extra kl columns hold pivoting fill-in).
    T& at(int i, int j) { return band_[index(i, j)]; }
    T at(int i, int j) const { return band_[index(i, j)]; }

    // Factorises in place. Fails when a pivot vanishes relative to the matrix's largest entry.
    Status factorise() {
        T largest = 0;
        for (T v : band_) largest = std::max(largest, std::abs(v));
        const T tiny = largest * T(16) * std::numeric_limits<T>::epsilon();
        for (int c = 0; c < n_; ++c) {
            const int lastRow = std::min(n_ - 1, c + kl_);
            const int lastCol = std::min(n_ - 1, c + ku_ + kl_);
            int pivot = c;
            for (int r = c + 1; r <= lastRow; ++r)
                if (std::abs(at(r, c)) > std::abs(at(pivot, c))) pivot = r;
            pivots_[static_cast<size_t>(c)] = pivot;
            if (!(std::abs(at(pivot, c)) > tiny))
                return Error{"the linear system is singular (no pivot in column " + std::to_string(c) + ")"};
            if (pivot != c)
                for (int j = c; j <= lastCol; ++j) std::swap(at(c, j), at(pivot, j));
            for (int r = c + 1; r <= lastRow; ++r) {
                const T factor = at(r, c) / at(c, c);
                at(r, c) = factor;  // kept for solve()
                if (factor != T(0))
                    for (int j = c + 1; j <= lastCol; ++j) at(r, j) -= factor * at(c, j);
            }
        }
        return {};
    }

    // Solves in place, after a successful factorise(), for one right-hand side of any type with
    // V - T * V and V / T.
    template <class V>
    void solve(std::span<V> b) const {
        for (int c = 0; c < n_; ++c) {
            const int pivot = pivots_[static_cast<size_t>(c)];
            if (pivot != c) std::swap(b[static_cast<size_t>(c)], b[static_cast<size_t>(pivot)]);
            const int lastRow = std::min(n_ - 1, c + kl_);
            for (int r = c + 1; r <= lastRow; ++r) b[static_cast<size_t>(r)] -= at(r, c) * b[static_cast<size_t>(c)];
        }
        for (int i = n_ - 1; i >= 0; --i) {
            V x = b[static_cast<size_t>(i)];
            const int lastCol = std::min(n_ - 1, i + ku_ + kl_);
            for (int j = i + 1; j <= lastCol; ++j) x -= at(i, j) * b[static_cast<size_t>(j)];
            b[static_cast<size_t>(i)] = x / at(i, i);
        }
    }

private:
    size_t index(int i, int j) const {
        return static_cast<size_t>(i) * static_cast<size_t>(width_) + static_cast<size_t>(j - i + kl_);
    }

    int n_, kl_, ku_, width_;
    std::vector<T> band_;
    std::vector<int> pivots_;
};

}  // namespace mf
