#pragma once
// C++ side of the shared basis source (shared_basis.h): the same text the shaders compile, as
// templates on the scalar, plus span-based conveniences.

#include <span>

namespace mf {
#include "core/nurbs/shared_basis.h"

inline constexpr int kMaxOrder = MF_MAX_ORDER;  // largest supported degree + 1
inline constexpr int kMaxDegree = MF_MAX_ORDER - 1;
inline constexpr int kMaxDerivative = MF_MAX_DERIV;  // highest derivative the evaluators return

template <class T>
using BasisDerivs = T[kMaxDerivative + 1][kMaxOrder];

// Binomial coefficients binom(k, i) for k, i <= kMaxDerivative, for Leibniz's rule in the rational
// derivative formulas.
inline constexpr int kBinomial[kMaxDerivative + 1][kMaxDerivative + 1] = {{1, 0, 0}, {1, 1, 0}, {1, 2, 1}};
static_assert(kMaxDerivative == 2, "kBinomial covers orders 0..2");

// A parameter clamped to the domain [start, end]: evaluation outside it would extrapolate the
// first or last polynomial piece, where a rational weight may even reach zero.
template <class T>
T clampToDomain(T u, T start, T end) {
    return u < start ? start : u > end ? end : u;
}

// Span of u in a knot vector for degree p (n + 1 = knots.size() - p - 1 control points).
template <class T>
int findSpan(std::span<const T> knots, int p, T u) {
    return mfFindSpan(static_cast<int>(knots.size()) - p - 2, p, u, knots.data());
}

// The span of u in [knots[start], knots[start + 1]], scanning forward from `start`.
template <class T>
int findSpanFrom(std::span<const T> knots, int p, int start, T u) {
    return mfFindSpanFrom(static_cast<int>(knots.size()) - p - 2, start, u, knots.data());
}

// ders[k][j] = k-th derivative of N[span - p + j] at u, k <= nDerivs <= kMaxDerivative.
template <class T>
void basisDerivatives(std::span<const T> knots, int span, T u, int p, int nDerivs, BasisDerivs<T>& ders) {
    mfBasisDerivs(span, u, p, nDerivs, knots.data(), ders);
}

}  // namespace mf
