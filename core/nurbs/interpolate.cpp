#include "core/nurbs/interpolate.h"

#include "core/nurbs/banded_solver.h"

#include <algorithm>
#include <cmath>

namespace mf {
namespace {

constexpr int kDegree = 3;

std::string pointName(size_t i) {
    return "point " + std::to_string(i);
}

// Parameters in [0, 1] from the segment lengths raised to `power` (0 uniform, 1 chord, 1/2
// centripetal). Returns false when the points span no length at all.
bool rawParameters(std::span<const glm::dvec3> points, Parameterisation method, std::vector<double>& t) {
    const size_t count = points.size();
    t.assign(count, 0.0);
    for (size_t k = 1; k < count; ++k) {
        const double length = glm::length(points[k] - points[k - 1]);
        const double step = method == Parameterisation::Uniform       ? 1.0
                            : method == Parameterisation::Centripetal ? std::sqrt(length)
                                                                      : length;
        t[k] = t[k - 1] + step;
    }
    const double total = t.back();
    if (!(total > 0)) return false;
    for (double& value : t) value /= total;
    t.back() = 1.0;
    return true;
}

// The (m + 3) x (m + 3) system of a cubic through m + 1 points at parameters t, factorised:
// row 0 is P_0 = q_0, row 1 the start condition, rows 2..m the interior points, row m + 1 the end
// condition, row m + 2 P_n = q_m. The derivative rows grow like 1/t_1 and 1/t_1^2, so every row is
// scaled to a largest entry of 1 (equilibration), lest one short segment make the solver's pivot
// threshold reject legitimate pivots; rowScale scales the right-hand side the same way.
struct InterpolationSystem {
    std::vector<double> knots;
    BandedMatrix<double> matrix;
    std::vector<double> rowScale;
};

Result<InterpolationSystem> buildSystem(std::span<const double> t, EndCondition end) {
    const int m = static_cast<int>(t.size()) - 1;
    const int count = m + 3;
    std::vector<double> knots(kDegree + 1, 0.0);
    knots.insert(knots.end(), t.begin() + 1, t.end() - 1);
    knots.insert(knots.end(), kDegree + 1, 1.0);

    BandedMatrix<double> a(count, 2, 2);
    std::vector<double> rowScale(static_cast<size_t>(count), 1.0);
    auto basisRow = [&](int row, double u, int derivative) {
        const int span = findSpan<double>(knots, kDegree, u);
        BasisDerivs<double> ders;
        basisDerivatives<double>(knots, span, u, kDegree, derivative, ders);
        double largest = 0;
        for (int j = 0; j <= kDegree; ++j) largest = std::max(largest, std::abs(ders[derivative][j]));
        rowScale[static_cast<size_t>(row)] = 1.0 / largest;
        for (int j = 0; j <= kDegree; ++j)
            if (ders[derivative][j] != 0.0) a.at(row, span - kDegree + j) = ders[derivative][j] / largest;
    };
    const int endDerivative = end == EndCondition::Natural ? 2 : 1;
    a.at(0, 0) = 1.0;
    basisRow(1, 0.0, endDerivative);
    for (int k = 1; k < m; ++k) basisRow(k + 1, t[static_cast<size_t>(k)], 0);
    basisRow(m + 1, 1.0, endDerivative);
    a.at(m + 2, m + 2) = 1.0;
    if (Status s = a.factorise(); !s) return Error{"interpolation system: " + s.message()};
    return InterpolationSystem{std::move(knots), std::move(a), std::move(rowScale)};
}

// Bessel's end condition: the derivative at t[a] of the parabola through the points a, b, c (the
// chord's direction when there are only two points, b = c).
glm::dvec3 besselDerivative(std::span<const glm::dvec3> q, std::span<const double> t, size_t a, size_t b, size_t c) {
    if (b == c) return (q[b] - q[a]) / (t[b] - t[a]);
    const double t0 = t[a], t1 = t[b], t2 = t[c];
    return q[a] * ((2 * t0 - t1 - t2) / ((t0 - t1) * (t0 - t2))) + q[b] * ((t0 - t2) / ((t1 - t0) * (t1 - t2))) +
           q[c] * ((t0 - t1) / ((t2 - t0) * (t2 - t1)));
}

// Solves for the control points through q (any linear end condition keeps the result linear in
// q, so rows and then columns of a grid can be solved one after the other).
std::vector<glm::dvec3> solvePoints(const InterpolationSystem& system, std::span<const glm::dvec3> q,
                                    std::span<const double> t, const CurveFitOptions& options) {
    const size_t m = q.size() - 1;
    std::vector<glm::dvec3> b(m + 3, glm::dvec3(0.0));
    b[0] = q[0];
    for (size_t k = 1; k < m; ++k) b[k + 1] = q[k];
    b[m + 2] = q[m];
    if (options.end == EndCondition::Bessel) {
        b[1] = besselDerivative(q, t, 0, 1, std::min<size_t>(2, m));
        b[m + 1] = besselDerivative(q, t, m, m - 1, m >= 2 ? m - 2 : m - 1);
    } else if (options.end == EndCondition::Tangents) {
        b[1] = options.startDerivative;
        b[m + 1] = options.endDerivative;
    }
    for (size_t k = 0; k < b.size(); ++k) b[k] *= system.rowScale[k];
    system.matrix.solve(std::span<glm::dvec3>(b));
    return b;
}

Status checkFinite(std::span<const glm::dvec3> points, const std::string& what) {
    for (size_t i = 0; i < points.size(); ++i)
        if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y) || !std::isfinite(points[i].z))
            return Error{what + " " + std::to_string(i) + " is not finite"};
    return {};
}

Status checkIncreasing(std::span<const double> t, const std::string& what) {
    for (size_t k = 1; k < t.size(); ++k)
        if (!(t[k] > t[k - 1]))
            return Error{what + " " + std::to_string(k - 1) + " and " + std::to_string(k) +
                         " get the same parameter: they coincide in every row"};
    return {};
}

// Parameters averaged over the lines of a grid (The NURBS Book eq. 9.8-9.9); lines of zero length
// (collapsed edges) do not vote.
Result<std::vector<double>> averagedParameters(std::span<const std::vector<glm::dvec3>> grid, bool alongRows,
                                               Parameterisation method) {
    const size_t lines = alongRows ? grid.size() : grid[0].size();
    const size_t length = alongRows ? grid[0].size() : grid.size();
    std::vector<double> sum(length, 0.0), t;
    std::vector<glm::dvec3> line(length);
    size_t voters = 0;
    for (size_t l = 0; l < lines; ++l) {
        for (size_t k = 0; k < length; ++k) line[k] = alongRows ? grid[l][k] : grid[k][l];
        if (!rawParameters(line, method, t)) continue;
        for (size_t k = 0; k < length; ++k) sum[k] += t[k];
        ++voters;
    }
    if (voters == 0) return Error{"the grid's points all coincide"};
    for (double& value : sum) value /= static_cast<double>(voters);
    sum.back() = 1.0;
    if (Status s = checkIncreasing(sum, alongRows ? "grid columns" : "grid rows"); !s) return s.error();
    return sum;
}

}  // namespace

Result<std::vector<double>> parameterise(std::span<const glm::dvec3> points, Parameterisation method) {
    if (points.size() < 2) return Error{"at least 2 points are needed, got " + std::to_string(points.size())};
    if (Status s = checkFinite(points, "point"); !s) return s.error();
    glm::dvec3 lo = points[0], hi = points[0];
    for (const auto& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const double tolerance = 1e-12 * glm::length(hi - lo);
    for (size_t k = 1; k < points.size(); ++k)
        if (!(glm::length(points[k] - points[k - 1]) > tolerance))
            return Error{pointName(k - 1) + " and " + pointName(k) + " coincide: consecutive points must differ"};
    std::vector<double> t;
    rawParameters(points, method, t);
    return t;
}

Result<CurveFit> interpolateCurve(std::span<const glm::dvec3> points, const CurveFitOptions& options) {
    auto t = parameterise(points, options.parameterisation);
    if (!t) return t.error();
    if (options.end == EndCondition::Tangents) {
        const glm::dvec3 d[2] = {options.startDerivative, options.endDerivative};
        if (Status s = checkFinite(d, "end derivative"); !s) return s.error();
    }
    auto system = buildSystem(*t, options.end);
    if (!system) return system.error();
    const std::vector<glm::dvec3> p = solvePoints(*system, points, *t, options);

    CurveFit fit;
    fit.curve.degree = kDegree;
    fit.curve.knots = system->knots;
    for (const auto& point : p) fit.curve.controlPoints.push_back(homogeneous(point, 1.0));
    for (size_t k = 0; k < points.size(); ++k)
        fit.maxResidual = std::max(fit.maxResidual, glm::length(curvePoint(fit.curve, (*t)[k]) - points[k]));
    fit.parameters = std::move(*t);
    return fit;
}

Result<SurfaceFit> interpolateSurface(std::span<const std::vector<glm::dvec3>> grid, const CurveFitOptions& options) {
    if (options.end == EndCondition::Tangents)
        return Error{"surface interpolation supports the thesis, bessel and natural end conditions, not tangents"};
    if (grid.size() < 2) return Error{"a surface needs at least 2 rows of points, got " + std::to_string(grid.size())};
    for (size_t i = 0; i < grid.size(); ++i) {
        if (grid[i].size() != grid[0].size())
            return Error{"grid row " + std::to_string(i) + " has " + std::to_string(grid[i].size()) +
                         " points, row 0 has " + std::to_string(grid[0].size())};
        if (Status s = checkFinite(grid[i], "grid row " + std::to_string(i) + " point"); !s) return s.error();
    }
    if (grid[0].size() < 2) return Error{"grid rows need at least 2 points, got " + std::to_string(grid[0].size())};

    auto tv = averagedParameters(grid, true, options.parameterisation);
    if (!tv) return tv.error();
    auto tu = averagedParameters(grid, false, options.parameterisation);
    if (!tu) return tu.error();
    auto systemV = buildSystem(*tv, options.end);
    if (!systemV) return systemV.error();
    auto systemU = buildSystem(*tu, options.end);
    if (!systemU) return systemU.error();

    const size_t rows = grid.size(), cols = grid[0].size();
    std::vector<std::vector<glm::dvec3>> rowNets;  // rows x (cols + 2)
    for (const auto& row : grid) rowNets.push_back(solvePoints(*systemV, row, *tv, options));

    SurfaceFit fit;
    Surface<double>& s = fit.surface;
    s.degreeU = s.degreeV = kDegree;
    s.knotsU = systemU->knots;
    s.knotsV = systemV->knots;
    s.rows = static_cast<int>(rows + 2);
    s.cols = static_cast<int>(cols + 2);
    s.controlPoints.resize(static_cast<size_t>(s.rows) * static_cast<size_t>(s.cols));
    std::vector<glm::dvec3> column(rows);
    for (int k = 0; k < s.cols; ++k) {
        for (size_t i = 0; i < rows; ++i) column[i] = rowNets[i][static_cast<size_t>(k)];
        const std::vector<glm::dvec3> p = solvePoints(*systemU, column, *tu, options);
        for (int i = 0; i < s.rows; ++i) s.at(i, k) = homogeneous(p[static_cast<size_t>(i)], 1.0);
    }
    for (size_t i = 0; i < rows; ++i)
        for (size_t j = 0; j < cols; ++j)
            fit.maxResidual = std::max(fit.maxResidual, glm::length(surfacePoint(s, (*tu)[i], (*tv)[j]) - grid[i][j]));
    fit.parametersU = std::move(*tu);
    fit.parametersV = std::move(*tv);
    return fit;
}

Result<Parameterisation> parseParameterisation(std::string_view name) {
    if (name == "uniform") return Parameterisation::Uniform;
    if (name == "chord") return Parameterisation::ChordLength;
    if (name == "centripetal") return Parameterisation::Centripetal;
    return Error{"unknown parameterisation '" + std::string(name) + "' (uniform, chord, centripetal)"};
}

Result<EndCondition> parseEndCondition(std::string_view name) {
    if (name == "thesis") return EndCondition::Thesis;
    if (name == "bessel") return EndCondition::Bessel;
    if (name == "natural") return EndCondition::Natural;
    if (name == "tangents") return EndCondition::Tangents;
    return Error{"unknown end condition '" + std::string(name) + "' (thesis, bessel, natural, tangents)"};
}

}  // namespace mf
