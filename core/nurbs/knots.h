#pragma once
// Knot vectors: validation with errors that name the broken rule, multiplicity, and the clamped
// uniform vector. A knot vector for n + 1 control points of degree p has n + p + 2 knots and the
// parameter domain [U[p], U[n + 1]].

#include "core/nurbs/basis.h"
#include "core/util/format.h"
#include "core/util/result.h"

#include <cmath>
#include <span>
#include <string>
#include <vector>

namespace mf {

// Checks, in this order: degree in [1, kMaxDegree]; at least degree + 1 control points;
// count == control points + degree + 1; every knot finite; non-decreasing; a non-empty domain;
// no knot value repeated more than degree + 1 times, nor more than degree times inside the domain
// (which would break the curve apart).
template <class T>
Status validateKnots(std::span<const T> knots, int degree, int numControlPoints) {
    if (degree < 1 || degree > kMaxDegree)
        return Error{"degree " + std::to_string(degree) + " is not supported (1 to " + std::to_string(kMaxDegree) +
                     ")"};
    if (numControlPoints < degree + 1)
        return Error{std::to_string(numControlPoints) + " control points are too few for degree " +
                     std::to_string(degree) + " (at least " + std::to_string(degree + 1) + ")"};
    const size_t expected = static_cast<size_t>(numControlPoints) + static_cast<size_t>(degree) + 1;
    if (knots.size() != expected)
        return Error{std::to_string(knots.size()) + " knots given, but " + std::to_string(numControlPoints) +
                     " control points of degree " + std::to_string(degree) + " need " + std::to_string(expected) +
                     " (control points + degree + 1)"};
    for (size_t i = 0; i < knots.size(); ++i)
        if (!std::isfinite(knots[i])) return Error{"knot " + std::to_string(i) + " is not finite"};
    for (size_t i = 1; i < knots.size(); ++i)
        if (knots[i] < knots[i - 1])
            return Error{"knot " + std::to_string(i) + " (" + formatNumber(knots[i]) + ") is less than knot " +
                         std::to_string(i - 1) + " (" + formatNumber(knots[i - 1]) + "): knots must be non-decreasing"};
    const T start = knots[degree];
    const T end = knots[numControlPoints];
    if (!(start < end))
        return Error{"the parameter domain [knot " + std::to_string(degree) + ", knot " +
                     std::to_string(numControlPoints) + "] = [" + formatNumber(start) + ", " + formatNumber(end) +
                     "] is empty"};
    for (size_t i = 0; i < knots.size();) {
        size_t j = i;
        while (j < knots.size() && knots[j] == knots[i]) ++j;
        const int multiplicity = static_cast<int>(j - i);
        const bool interior = knots[i] > start && knots[i] < end;
        const int limit = interior ? degree : degree + 1;
        if (multiplicity > limit)
            return Error{"knot value " + formatNumber(knots[i]) + " (knots " + std::to_string(i) + " to " +
                         std::to_string(j - 1) + ") has multiplicity " + std::to_string(multiplicity) + ", more than " +
                         std::to_string(limit) + (interior ? " (the degree) inside the domain" : " (degree + 1)")};
        i = j;
    }
    return {};
}

template <class T>
int knotMultiplicity(std::span<const T> knots, T value) {
    int count = 0;
    for (T k : knots) count += k == value;
    return count;
}

// degree + 1 zeros, uniformly spaced interior knots, degree + 1 ones.
template <class T>
std::vector<T> clampedUniformKnots(int numControlPoints, int degree) {
    std::vector<T> knots(static_cast<size_t>(numControlPoints + degree + 1), T(1));
    const int spans = numControlPoints - degree;
    for (int i = 0; i <= degree; ++i) knots[static_cast<size_t>(i)] = T(0);
    for (int i = 1; i < spans; ++i) knots[static_cast<size_t>(degree + i)] = T(i) / T(spans);
    return knots;
}

}  // namespace mf
