#pragma once
// Rational B-spline (NURBS) curves of any degree up to kMaxDegree: validation, points, and
// derivatives up to second order (The NURBS Book A3.2 on the homogeneous curve, then A4.2).

#include "core/nurbs/basis.h"
#include "core/nurbs/homogeneous.h"
#include "core/nurbs/knots.h"

#include <algorithm>
#include <array>
#include <vector>

namespace mf {

template <class T>
struct Curve {
    int degree = 3;
    std::vector<T> knots;                // numControlPoints() + degree + 1 values
    std::vector<Vec4<T>> controlPoints;  // homogeneous (w*x, w*y, w*z, w)

    int numControlPoints() const { return static_cast<int>(controlPoints.size()); }
    T domainStart() const { return knots[static_cast<size_t>(degree)]; }
    T domainEnd() const { return knots[controlPoints.size()]; }
};

template <class T>
Status validateCurve(const Curve<T>& curve) {
    if (Status s = validateKnots<T>(curve.knots, curve.degree, curve.numControlPoints()); !s) return s;
    return validateControlPoints<T>(curve.controlPoints, [](size_t i) { return "control point " + std::to_string(i); });
}

// derivs[k] = k-th derivative of the curve at u, k = 0..order (order is clamped to
// kMaxDerivative; u to the domain).
template <class T>
using CurveDerivs = std::array<Vec3<T>, kMaxDerivative + 1>;

// The homogeneous curve's derivatives A^(k)(u) (The NURBS Book A3.2).
template <class T>
std::array<Vec4<T>, kMaxDerivative + 1> homogeneousCurveDerivatives(const Curve<T>& curve, T u, int order) {
    order = std::clamp(order, 0, kMaxDerivative);
    u = clampToDomain(u, curve.domainStart(), curve.domainEnd());
    const int p = curve.degree;
    const int span = findSpan<T>(curve.knots, p, u);
    BasisDerivs<T> ders;
    basisDerivatives<T>(curve.knots, span, u, p, order, ders);
    std::array<Vec4<T>, kMaxDerivative + 1> a{};
    for (int k = 0; k <= order; ++k)
        for (int j = 0; j <= p; ++j) a[k] += ders[k][j] * curve.controlPoints[static_cast<size_t>(span - p + j)];
    return a;
}

// Rational derivatives from homogeneous ones (The NURBS Book eq. 4.8, A4.2):
// C^(k) = (A^(k) - sum_{i=1..k} binom(k,i) w^(i) C^(k-i)) / w.
template <class T>
CurveDerivs<T> curveDerivatives(const Curve<T>& curve, T u, int order) {
    order = std::clamp(order, 0, kMaxDerivative);
    const auto a = homogeneousCurveDerivatives(curve, u, order);
    CurveDerivs<T> c{};
    for (int k = 0; k <= order; ++k) {
        Vec3<T> v(a[k]);
        for (int i = 1; i <= k; ++i) v -= T(kBinomial[k][i]) * a[i].w * c[k - i];
        c[k] = v / a[0].w;
    }
    return c;
}

template <class T>
Vec3<T> curvePoint(const Curve<T>& curve, T u) {
    return cartesian(homogeneousCurveDerivatives(curve, u, 0)[0]);
}

}  // namespace mf
