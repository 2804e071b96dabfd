#pragma once
// Seeded random NURBS curves and surfaces for invariant tests.

#include "core/nurbs/curve.h"
#include "core/nurbs/surface.h"

#include <algorithm>
#include <random>

namespace mf::test {

// Clamped knots over [start, end] with `count` control points; interior knots random, some
// repeated (multiplicity up to the degree) when allowRepeats.
inline std::vector<double> randomClampedKnots(std::mt19937& rng, int count, int degree, double start = 0,
                                              double end = 1, bool allowRepeats = true) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> interior;
    while (static_cast<int>(interior.size()) < count - degree - 1) {
        const double t = start + (end - start) * (0.05 + 0.9 * unit(rng));
        int repeat = allowRepeats && unit(rng) < 0.2 ? 2 : 1;
        repeat = std::min({repeat, degree, count - degree - 1 - static_cast<int>(interior.size())});
        interior.insert(interior.end(), static_cast<size_t>(repeat), t);
    }
    std::sort(interior.begin(), interior.end());
    std::vector<double> knots(static_cast<size_t>(degree + 1), start);
    knots.insert(knots.end(), interior.begin(), interior.end());
    knots.insert(knots.end(), static_cast<size_t>(degree + 1), end);
    return knots;
}

inline Vec4<double> randomControlPoint(std::mt19937& rng, bool rational) {
    std::uniform_real_distribution<double> coordinate(-1.0, 1.0), weight(0.5, 2.0);
    const Vec3<double> p(coordinate(rng), coordinate(rng), coordinate(rng));
    return homogeneous(p, rational ? weight(rng) : 1.0);
}

inline Curve<double> randomCurve(std::mt19937& rng, int degree, int count, bool rational = true, double start = 0,
                                 double end = 1) {
    Curve<double> c;
    c.degree = degree;
    c.knots = randomClampedKnots(rng, count, degree, start, end);
    for (int i = 0; i < count; ++i) c.controlPoints.push_back(randomControlPoint(rng, rational));
    return c;
}

inline Surface<double> randomSurface(std::mt19937& rng, int degreeU, int degreeV, int rows, int cols,
                                     bool rational = true) {
    Surface<double> s;
    s.degreeU = degreeU;
    s.degreeV = degreeV;
    s.rows = rows;
    s.cols = cols;
    s.knotsU = randomClampedKnots(rng, rows, degreeU);
    s.knotsV = randomClampedKnots(rng, cols, degreeV, -1.0, 2.0);
    for (int i = 0; i < rows * cols; ++i) s.controlPoints.push_back(randomControlPoint(rng, rational));
    return s;
}

// Parameters spread over [start, end] including both ends and every knot value.
inline std::vector<double> sampleParameters(const std::vector<double>& knots, double start, double end,
                                            int count = 101) {
    std::vector<double> t;
    for (int i = 0; i < count; ++i) t.push_back(start + (end - start) * i / (count - 1));
    for (double k : knots)
        if (k >= start && k <= end) t.push_back(k);
    return t;
}

}  // namespace mf::test
