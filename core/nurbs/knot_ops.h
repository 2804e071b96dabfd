#pragma once
// Knot insertion, refinement, splitting and reparameterisation of NURBS curves, and refinement of
// surfaces in one direction. None of these moves the curve or surface: they change its
// representation only (tests check this to 1e-12). Rational curves are handled by applying the
// polynomial algorithms to the homogeneous control points.

#include "core/nurbs/curve.h"
#include "core/nurbs/surface.h"

#include <algorithm>
#include <utility>

namespace mf {

// Checks that X (knots to insert) is sorted, finite, strictly inside the curve's domain, and keeps
// every knot's multiplicity <= degree.
template <class T>
Status validateKnotsToInsert(std::span<const T> knots, int degree, std::span<const T> x) {
    const T start = knots[static_cast<size_t>(degree)];
    const T end = knots[knots.size() - static_cast<size_t>(degree) - 1];
    for (size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i])) return Error{"knot to insert " + std::to_string(i) + " is not finite"};
        if (!(x[i] > start && x[i] < end))
            return Error{"knot to insert " + formatNumber(x[i]) + " is not inside the domain (" + formatNumber(start) +
                         ", " + formatNumber(end) + ")"};
        if (i > 0 && x[i] < x[i - 1]) return Error{"knots to insert must be sorted in non-decreasing order"};
        if (i == 0 || x[i] != x[i - 1]) {
            const int total = knotMultiplicity(knots, x[i]) + knotMultiplicity(x, x[i]);
            if (total > degree)
                return Error{"inserting " + formatNumber(x[i]) + " would make its multiplicity " +
                             std::to_string(total) + ", more than the degree " + std::to_string(degree)};
        }
    }
    return {};
}

// Inserts all knots of X at once (The NURBS Book A5.4, RefineKnotVectCurve). X must pass
// validateKnotsToInsert.
template <class T>
Result<Curve<T>> refineKnots(const Curve<T>& curve, std::span<const T> x) {
    if (Status s = validateCurve(curve); !s) return s.error();
    if (Status s = validateKnotsToInsert<T>(curve.knots, curve.degree, x); !s) return s.error();
    if (x.empty()) return curve;
    const int p = curve.degree;
    const int n = curve.numControlPoints() - 1;
    const int m = n + p + 1;
    const int r = static_cast<int>(x.size()) - 1;
    const auto& U = curve.knots;
    const auto& Pw = curve.controlPoints;
    const int a = findSpan<T>(U, p, x.front());
    const int b = findSpan<T>(U, p, x.back()) + 1;

    Curve<T> out;
    out.degree = p;
    out.knots.resize(static_cast<size_t>(m + r + 2));
    out.controlPoints.resize(static_cast<size_t>(n + r + 2));
    auto& Ubar = out.knots;
    auto& Qw = out.controlPoints;
    for (int j = 0; j <= a - p; ++j) Qw[j] = Pw[j];
    for (int j = b - 1; j <= n; ++j) Qw[j + r + 1] = Pw[j];
    for (int j = 0; j <= a; ++j) Ubar[j] = U[j];
    for (int j = b + p; j <= m; ++j) Ubar[j + r + 1] = U[j];
    int i = b + p - 1;
    int k = b + p + r;
    for (int j = r; j >= 0; --j) {
        while (x[j] <= U[i] && i > a) {
            Qw[k - p - 1] = Pw[i - p - 1];
            Ubar[k] = U[i];
            --k;
            --i;
        }
        Qw[k - p - 1] = Qw[k - p];
        for (int l = 1; l <= p; ++l) {
            const int ind = k - p + l;
            T alpha = Ubar[k + l] - x[j];
            if (alpha == T(0)) {
                Qw[ind - 1] = Qw[ind];
            } else {
                alpha /= Ubar[k + l] - U[i - p + l];
                Qw[ind - 1] = alpha * Qw[ind - 1] + (T(1) - alpha) * Qw[ind];
            }
        }
        Ubar[k] = x[j];
        --k;
    }
    return out;
}

// Inserts the knot u `times` times (The NURBS Book section 5.2; done through A5.4).
template <class T>
Result<Curve<T>> insertKnot(const Curve<T>& curve, T u, int times = 1) {
    if (times < 1) return Error{"a knot must be inserted at least once, not " + std::to_string(times) + " times"};
    if (times > curve.degree)
        return Error{"inserting a knot " + std::to_string(times) + " times exceeds the degree " +
                     std::to_string(curve.degree)};
    const std::vector<T> x(static_cast<size_t>(times), u);
    return refineKnots<T>(curve, x);
}

// Splits the curve at u into the pieces over [start, u] and [u, end] (parameters are kept, not
// rescaled): u is inserted until its multiplicity equals the degree, and the two pieces share the
// control point at C(u).
template <class T>
Result<std::pair<Curve<T>, Curve<T>>> splitCurve(const Curve<T>& curve, T u) {
    if (Status s = validateCurve(curve); !s) return s.error();
    if (!std::isfinite(u) || !(u > curve.domainStart() && u < curve.domainEnd()))
        return Error{"split parameter " + formatNumber(u) + " is not inside the domain (" +
                     formatNumber(curve.domainStart()) + ", " + formatNumber(curve.domainEnd()) + ")"};
    const int p = curve.degree;
    const int existing = knotMultiplicity<T>(curve.knots, u);
    Curve<T> full = curve;
    if (existing < p) {
        auto refined = insertKnot<T>(curve, u, p - existing);
        if (!refined) return refined.error();
        full = std::move(*refined);
    }
    const auto first = static_cast<size_t>(std::find(full.knots.begin(), full.knots.end(), u) - full.knots.begin());
    // Knots first .. first + p - 1 equal u; the left piece ends with control point first - 1.
    Curve<T> left, right;
    left.degree = right.degree = p;
    left.knots.assign(full.knots.begin(), full.knots.begin() + static_cast<std::ptrdiff_t>(first + p));
    left.knots.push_back(u);
    left.controlPoints.assign(full.controlPoints.begin(),
                              full.controlPoints.begin() + static_cast<std::ptrdiff_t>(first));
    right.knots.push_back(u);
    right.knots.insert(right.knots.end(), full.knots.begin() + static_cast<std::ptrdiff_t>(first), full.knots.end());
    right.controlPoints.assign(full.controlPoints.begin() + static_cast<std::ptrdiff_t>(first - 1),
                               full.controlPoints.end());
    return std::pair{std::move(left), std::move(right)};
}

// Maps the knots affinely onto [start, end]; the shape is unchanged, derivatives scale.
template <class T>
Result<Curve<T>> reparameterise(Curve<T> curve, T start, T end) {
    if (Status s = validateCurve(curve); !s) return s.error();
    if (!std::isfinite(start) || !std::isfinite(end) || !(start < end))
        return Error{"cannot map a curve onto [" + formatNumber(start) + ", " + formatNumber(end) + "]"};
    const T oldStart = curve.domainStart(), oldEnd = curve.domainEnd();
    const T scale = (end - start) / (oldEnd - oldStart);
    for (T& k : curve.knots) k = k == oldEnd ? end : start + (k - oldStart) * scale;
    return curve;
}

// The union of two knot vectors over the same domain, each value with the larger of its two
// multiplicities. Values closer than `tolerance` count as equal (after reparameterisation the same
// knot may differ in its last bits).
template <class T>
std::vector<T> mergeKnotVectors(std::span<const T> a, std::span<const T> b, T tolerance = T(0)) {
    std::vector<T> merged;
    size_t i = 0, j = 0;
    while (i < a.size() || j < b.size()) {
        if (j == b.size() || (i < a.size() && a[i] < b[j] - tolerance)) {
            merged.push_back(a[i++]);
        } else if (i == a.size() || b[j] < a[i] - tolerance) {
            merged.push_back(b[j++]);
        } else {
            merged.push_back(a[i]);
            ++i;
            ++j;
        }
    }
    return merged;
}

// The knots of `target` that `knots` lacks (counting multiplicity), for refineKnots.
template <class T>
std::vector<T> missingKnots(std::span<const T> knots, std::span<const T> target, T tolerance = T(0)) {
    std::vector<T> missing;
    size_t i = 0;
    for (T t : target) {
        if (i < knots.size() && std::abs(knots[i] - t) <= tolerance)
            ++i;
        else
            missing.push_back(t);
    }
    return missing;
}

enum class Direction { U, V };

// Inserts the knots X into the surface's u or v knot vector (The NURBS Book A5.5, done as A5.4 on
// every column or row of the control net).
template <class T>
Result<Surface<T>> refineSurfaceKnots(const Surface<T>& s, Direction direction, std::span<const T> x) {
    if (Status v = validateSurface(s); !v) return v.error();
    const bool alongU = direction == Direction::U;
    const int lines = alongU ? s.cols : s.rows;  // each line is a curve in the refined direction
    const int length = alongU ? s.rows : s.cols;
    Surface<T> out = s;
    for (int line = 0; line < lines; ++line) {
        Curve<T> c;
        c.degree = alongU ? s.degreeU : s.degreeV;
        c.knots = alongU ? s.knotsU : s.knotsV;
        for (int k = 0; k < length; ++k) c.controlPoints.push_back(alongU ? s.at(k, line) : s.at(line, k));
        auto refined = refineKnots<T>(c, x);
        if (!refined) return Error{(alongU ? "u " : "v ") + refined.error().message};
        if (line == 0) {
            const int newLength = refined->numControlPoints();
            (alongU ? out.knotsU : out.knotsV) = refined->knots;
            (alongU ? out.rows : out.cols) = newLength;
            out.controlPoints.assign(static_cast<size_t>(out.rows) * static_cast<size_t>(out.cols), Vec4<T>(0));
        }
        for (int k = 0; k < refined->numControlPoints(); ++k)
            (alongU ? out.at(k, line) : out.at(line, k)) = refined->controlPoints[static_cast<size_t>(k)];
    }
    return out;
}

}  // namespace mf
