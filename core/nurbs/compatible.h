#pragma once
// Making clamped curves compatible: one degree, one parameter domain and one knot vector for all,
// without changing any shape. Opposite boundaries of a surface must be compatible before a control net
// can span them (the source document's section 5.4.2 does this by inserting control points,
// which moves the curves; knot refinement does not).

#include "core/nurbs/degree_elevation.h"
#include "core/nurbs/knot_ops.h"

namespace mf {

template <class T>
Status makeCompatible(std::span<Curve<T>> curves) {
    if (curves.empty()) return {};
    int degree = 0;
    for (size_t i = 0; i < curves.size(); ++i) {
        if (Status s = validateCurve(curves[i]); !s) return Error{"curve " + std::to_string(i) + ": " + s.message()};
        if (!isClamped<T>(curves[i].knots, curves[i].degree))
            return Error{"curve " + std::to_string(i) +
                         ": compatible curves must be clamped (end knots of multiplicity degree + 1)"};
        degree = std::max(degree, curves[i].degree);
    }
    const T start = curves[0].domainStart(), end = curves[0].domainEnd();
    // Knots closer than this after reparameterisation are one knot that rounding split.
    const T tolerance = T(64) * std::numeric_limits<T>::epsilon() * (end - start);
    std::vector<T> merged;
    for (size_t i = 0; i < curves.size(); ++i) {
        auto elevated = elevateDegree(curves[i], degree);
        if (!elevated) return Error{"curve " + std::to_string(i) + ": " + elevated.error().message};
        curves[i] = *reparameterise(std::move(*elevated), start, end);  // valid curve, start < end
        merged = i == 0 ? curves[i].knots : mergeKnotVectors<T>(merged, curves[i].knots, tolerance);
    }
    for (size_t i = 0; i < curves.size(); ++i) {
        const std::vector<T> missing = missingKnots<T>(curves[i].knots, merged, tolerance);
        auto refined = refineKnots<T>(curves[i], missing);
        if (!refined) return Error{"curve " + std::to_string(i) + ": " + refined.error().message};
        curves[i] = std::move(*refined);
        curves[i].knots = merged;  // identical values, not merely equal within tolerance
    }
    return {};
}

}  // namespace mf
