#pragma once
// Degree elevation of clamped NURBS curves without changing their shape, e.g. to make lines and
// quadratic arcs cubic like every face feature.
//
// The elevated curve lies in the spline space of degree p + t whose knot vector repeats every
// distinct knot t more times (continuity C^(p-s) is kept at a knot of multiplicity s). It is found
// as the unique curve in that space that interpolates the original (in homogeneous 4D) at the
// space's Greville abscissae, which satisfy the Schoenberg-Whitney condition: one banded solve,
// exact up to rounding, in place of the Bezier decomposition and knot removal of The NURBS Book
// A5.9.

#include "core/nurbs/banded_solver.h"
#include "core/nurbs/curve.h"

namespace mf {

template <class T>
bool isClamped(std::span<const T> knots, int degree) {
    const size_t order = static_cast<size_t>(degree) + 1;
    return knots.size() >= 2 * order && knotMultiplicity(knots, knots.front()) == static_cast<int>(order) &&
           knotMultiplicity(knots, knots.back()) == static_cast<int>(order);
}

template <class T>
Result<Curve<T>> elevateDegree(const Curve<T>& curve, int newDegree) {
    if (Status s = validateCurve(curve); !s) return s.error();
    const int p = curve.degree;
    if (newDegree < p || newDegree > kMaxDegree)
        return Error{"cannot elevate degree " + std::to_string(p) + " to " + std::to_string(newDegree) +
                     " (allowed: " + std::to_string(p) + " to " + std::to_string(kMaxDegree) + ")"};
    if (newDegree == p) return curve;
    if (!isClamped<T>(curve.knots, p)) return Error{"degree elevation needs a clamped knot vector"};

    const int t = newDegree - p;
    Curve<T> out;
    out.degree = newDegree;
    for (size_t i = 0; i < curve.knots.size(); ++i) {
        out.knots.push_back(curve.knots[i]);
        if (i + 1 == curve.knots.size() || curve.knots[i + 1] != curve.knots[i])
            out.knots.insert(out.knots.end(), static_cast<size_t>(t), curve.knots[i]);
    }
    const int count = static_cast<int>(out.knots.size()) - newDegree - 1;
    out.controlPoints.resize(static_cast<size_t>(count));

    BandedMatrix<T> collocation(count, newDegree, newDegree);
    for (int i = 0; i < count; ++i) {
        T greville = 0;
        for (int k = 1; k <= newDegree; ++k) greville += out.knots[static_cast<size_t>(i + k)];
        greville /= T(newDegree);
        const int span = findSpan<T>(out.knots, newDegree, greville);
        BasisDerivs<T> n;
        basisDerivatives<T>(out.knots, span, greville, newDegree, 0, n);
        for (int j = 0; j <= newDegree; ++j) {
            const int column = span - newDegree + j;
            if (collocation.inBand(i, column)) collocation.at(i, column) = n[0][j];
        }
        out.controlPoints[static_cast<size_t>(i)] = homogeneousCurveDerivatives(curve, greville, 0)[0];
    }
    if (Status s = collocation.factorise(); !s) return s.error();
    collocation.solve(std::span<Vec4<T>>(out.controlPoints));
    return out;
}

}  // namespace mf
