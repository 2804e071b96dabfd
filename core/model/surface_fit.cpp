#include "core/model/surface_fit.h"

#include "core/nurbs/closest_point.h"
#include "core/nurbs/joints.h"
#include "core/util/envelope_cholesky.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mf {
namespace {

// One least-squares row over control points: columns >= 0 are unknowns (interior points), < 0
// fixed points (-(row * cols + col) - 1).
struct Row {
    std::vector<int> column;
    std::vector<double> coefficient;
    double weight = 1;
};

// Column of control point (i, j): the interior points are the unknowns.
struct Columns {
    int rows, cols;
    int operator()(int i, int j) const {
        return i >= 1 && i < rows - 1 && j >= 1 && j < cols - 1 ? (i - 1) * (cols - 2) + (j - 1) : -(i * cols + j) - 1;
    }
    int unknowns() const { return (rows - 2) * (cols - 2); }
};

bool touchesUnknown(const Row& r) {
    return std::any_of(r.column.begin(), r.column.end(), [](int c) { return c >= 0; });
}

// The row of S(u, v) - or of one of its derivatives - over the 16 control points it depends on.
Row surfaceRow(const Surface<double>& s, const Columns& column, int spanU, int spanV, const BasisDerivs<double>& bu,
               const BasisDerivs<double>& bv, int du, int dv, double scale) {
    Row r;
    for (int i = 0; i <= s.degreeU; ++i)
        for (int j = 0; j <= s.degreeV; ++j) {
            r.column.push_back(column(spanU - s.degreeU + i, spanV - s.degreeV + j));
            r.coefficient.push_back(scale * bu[du][i] * bv[dv][j]);
        }
    return r;
}

// Length of an isoline (u along, at v = other; or v along, at u = other), 64 chords.
double isolineLength(const Surface<double>& s, bool alongU, double other) {
    double length = 0;
    glm::dvec3 prev = alongU ? surfacePoint(s, s.uStart(), other) : surfacePoint(s, other, s.vStart());
    for (int k = 1; k <= 64; ++k) {
        const double t = k / 64.0;
        const glm::dvec3 p = alongU ? surfacePoint(s, s.uStart() + (s.uEnd() - s.uStart()) * t, other)
                                    : surfacePoint(s, other, s.vStart() + (s.vEnd() - s.vStart()) * t);
        length += glm::distance(prev, p), prev = p;
    }
    return length;
}

// Thin-plate energy, integrated over every knot span with 3 x 3 Gauss points (exact for a
// polynomial surface's second derivatives), in centimetres: u and v are scaled by the patch's mean
// isoline lengths, so the energy does not depend on the parameterisation's scale, and a narrow
// span (a knot inserted for a neighbour) cannot hide a sharp bend. `density`: points per cm^2, so
// that `smoothness` weighs the energy against the data alike on every patch.
std::vector<Row> thinPlateRows(const Surface<double>& s, const Columns& column, double smoothness, size_t points) {
    // Mean of the two sides and the middle isoline (a side may be collapsed to a point).
    auto meanLength = [&](bool alongU) {
        const double a = alongU ? s.vStart() : s.uStart(), b = alongU ? s.vEnd() : s.uEnd();
        return std::max(
            1e-6,
            (isolineLength(s, alongU, a) + isolineLength(s, alongU, 0.5 * (a + b)) + isolineLength(s, alongU, b)) / 3);
    };
    const double lu = meanLength(true) / (s.uEnd() - s.uStart()), lv = meanLength(false) / (s.vEnd() - s.vStart());
    const double density = static_cast<double>(points) / (lu * (s.uEnd() - s.uStart()) * lv * (s.vEnd() - s.vStart()));
    static constexpr double kGauss[3] = {-0.7745966692414834, 0.0, 0.7745966692414834},
                            kGaussWeight[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    std::vector<Row> out;
    for (size_t iu = 0; iu + 1 < s.knotsU.size(); ++iu)
        for (size_t iv = 0; iv + 1 < s.knotsV.size(); ++iv) {
            const double u0 = s.knotsU[iu], u1 = s.knotsU[iu + 1], v0 = s.knotsV[iv], v1 = s.knotsV[iv + 1];
            if (!(u1 > u0 && v1 > v0)) continue;
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) {
                    const double u = 0.5 * (u0 + u1 + (u1 - u0) * kGauss[a]),
                                 v = 0.5 * (v0 + v1 + (v1 - v0) * kGauss[b]);
                    const double w = smoothness * density * kGaussWeight[a] * kGaussWeight[b] * 0.25 * (u1 - u0) *
                                     (v1 - v0) * lu * lv;
                    BasisDerivs<double> bu, bv;
                    const int spanU = static_cast<int>(iu), spanV = static_cast<int>(iv);
                    basisDerivatives<double>(s.knotsU, spanU, u, s.degreeU, 2, bu);
                    basisDerivatives<double>(s.knotsV, spanV, v, s.degreeV, 2, bv);
                    // S_xx, S_xy (twice), S_yy with x = lu u, y = lv v.
                    for (Row r : {surfaceRow(s, column, spanU, spanV, bu, bv, 2, 0, 1 / (lu * lu)),
                                  surfaceRow(s, column, spanU, spanV, bu, bv, 1, 1, std::sqrt(2.0) / (lu * lv)),
                                  surfaceRow(s, column, spanU, spanV, bu, bv, 0, 2, 1 / (lv * lv))}) {
                        r.weight = w;
                        if (touchesUnknown(r)) out.push_back(std::move(r));
                    }
                }
        }
    return out;
}

// C1 across the representation's C0 joints (core/nurbs/joints.h), so that knots inserted for a
// neighbour's corner or a split do not let the fit crease the patch along a whole isoline.
std::vector<Row> jointRows(const Surface<double>& s, const Columns& column, double weight) {
    std::vector<Row> out;
    forEachC1Row(s.knotsU, s.degreeU, s.knotsV, s.degreeV, s.rows, s.cols,
                 [&](auto a, auto b, auto c, double ca, double cb, double cc) {
                     Row r{{column(a[0], a[1]), column(b[0], b[1]), column(c[0], c[1])}, {ca, cb, cc}, weight};
                     if (touchesUnknown(r)) out.push_back(std::move(r));
                 });
    return out;
}

// Solves the weighted least-squares system of the rows (targets: the data rows' points, zero for
// the others) for the interior control points, which it writes into `out`.
Status solveInterior(const Surface<double>& s, const Columns& column, const std::vector<Row>& rows,
                     const std::vector<glm::dvec3>& targets, Surface<double>& out) {
    const int unknowns = column.unknowns();
    SymmetricPattern pattern(unknowns);
    std::vector<int> free;
    for (const Row& r : rows) {
        free.clear();
        for (int c : r.column)
            if (c >= 0) free.push_back(c);
        pattern.couple(free);
    }
    EnvelopeCholesky system(pattern);
    std::vector<glm::dvec3> rhs(static_cast<size_t>(unknowns), glm::dvec3(0));
    std::vector<double> coefficient;
    for (size_t k = 0; k < rows.size(); ++k) {
        const Row& r = rows[k];
        glm::dvec3 target = k < targets.size() ? targets[k] : glm::dvec3(0);
        free.clear(), coefficient.clear();
        for (size_t t = 0; t < r.column.size(); ++t) {
            const int c = r.column[t];
            if (c < 0)
                target -= r.coefficient[t] * glm::dvec3(s.controlPoints[static_cast<size_t>(-c - 1)]);
            else
                free.push_back(c), coefficient.push_back(r.coefficient[t]);
        }
        system.addOuterProduct(free, coefficient, r.weight);
        for (size_t t = 0; t < free.size(); ++t)
            rhs[static_cast<size_t>(free[t])] += r.weight * coefficient[t] * target;
    }
    // Unknowns nothing touches stay where they are.
    for (int i = 1; i + 1 < s.rows; ++i)
        for (int j = 1; j + 1 < s.cols; ++j) {
            system.addDiagonal(column(i, j), 1e-9);
            rhs[static_cast<size_t>(column(i, j))] += 1e-9 * glm::dvec3(s.at(i, j));
        }
    if (Status st = system.factor(); !st) return Error{"the least-squares system: " + st.message()};
    std::vector<glm::dvec3> work;
    system.solve(rhs, work);
    for (int i = 1; i + 1 < s.rows; ++i)
        for (int j = 1; j + 1 < s.cols; ++j) out.at(i, j) = Vec4<double>(rhs[static_cast<size_t>(column(i, j))], 1.0);
    return {};
}

double rms(const Surface<double>& s, std::vector<FitSample>& samples, bool correct) {
    double sum = 0;
    for (FitSample& p : samples) {
        const SurfaceFoot f = refineClosestPoint(s, p.point, p.u, p.v);
        if (correct) p.u = f.u, p.v = f.v;
        sum += f.distance * f.distance;
    }
    return samples.empty() ? 0 : std::sqrt(sum / static_cast<double>(samples.size()));
}

}  // namespace

Result<SurfaceFitResult> fitSurfaceInterior(const Surface<double>& surface, std::span<const FitSample> given,
                                            const SurfaceFitOptions& options) {
    if (Status st = validateSurface(surface); !st) return st.error();
    for (const auto& p : surface.controlPoints)
        if (p.w != 1.0) return Error{"only polynomial surfaces (weights 1) are fitted"};
    std::vector<FitSample> samples(given.begin(), given.end());
    for (const FitSample& p : samples)
        if (!(p.u >= surface.uStart() && p.u <= surface.uEnd() && p.v >= surface.vStart() && p.v <= surface.vEnd()))
            return Error{"a point's parameters lie outside the surface's domain"};
    SurfaceFitResult out{surface, samples.size(), false, 0, 0};
    out.rmsBefore = out.rmsAfter = rms(surface, samples, false);
    if (surface.rows < 3 || surface.cols < 3 || samples.size() < options.minPoints) return out;
    out.fitted = true;

    const Surface<double>& s = surface;
    const Columns column{s.rows, s.cols};
    // The data rows come first (their targets are the points); the others do not depend on the parameters.
    std::vector<Row> regularisation = thinPlateRows(s, column, options.smoothness, samples.size());
    for (Row& r : jointRows(s, column, options.jointWeight * static_cast<double>(samples.size())))
        regularisation.push_back(std::move(r));
    std::vector<glm::dvec3> targets;
    for (const FitSample& p : samples) targets.push_back(p.point);
    for (int iteration = 0; iteration < std::max(1, options.iterations); ++iteration) {
        std::vector<Row> rows;
        for (const FitSample& p : samples) {
            BasisDerivs<double> bu, bv;
            const int spanU = findSpan<double>(s.knotsU, s.degreeU, p.u),
                      spanV = findSpan<double>(s.knotsV, s.degreeV, p.v);
            basisDerivatives<double>(s.knotsU, spanU, p.u, s.degreeU, 0, bu);
            basisDerivatives<double>(s.knotsV, spanV, p.v, s.degreeV, 0, bv);
            rows.push_back(surfaceRow(s, column, spanU, spanV, bu, bv, 0, 0, 1.0));
        }
        rows.insert(rows.end(), regularisation.begin(), regularisation.end());
        if (Status st = solveInterior(s, column, rows, targets, out.surface); !st) return st.error();
        out.rmsAfter = rms(out.surface, samples, true);
    }
    return out;
}

}  // namespace mf
