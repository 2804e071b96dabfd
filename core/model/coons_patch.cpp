#include "core/model/coons_patch.h"

#include "core/nurbs/compatible.h"
#include "core/nurbs/knot_ops.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>

namespace mf {
namespace {

std::string describe(const glm::dvec3& p) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.9g, %.9g, %.9g)", p.x, p.y, p.z);
    return text;
}

bool isPolynomial(const Curve<double>& c) {
    return std::all_of(c.controlPoints.begin(), c.controlPoints.end(), [](const Vec4<double>& p) { return p.w == 1.0; });
}

// Greville abscissae of a knot vector: the parameters at which the control points "sit"; the
// B-spline with control values xi_i is the identity function, so linear blends are exact.
std::vector<double> greville(const std::vector<double>& knots, int degree, int count) {
    std::vector<double> xi(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) {
        double sum = 0;
        for (int k = 1; k <= degree; ++k) sum += knots[static_cast<size_t>(i + k)];
        xi[static_cast<size_t>(i)] = sum / degree;
    }
    return xi;
}

// Approximate arc length from 64 chords per knot span (only shares of the joined domain depend on it).
double curveLength(const Curve<double>& c) {
    double length = 0;
    const int samples = 64 * std::max(1, c.numControlPoints() - c.degree);
    Vec3<double> prev = curvePoint(c, c.domainStart());
    for (int k = 1; k <= samples; ++k) {
        const double t = k == samples ? c.domainEnd() : c.domainStart() + (c.domainEnd() - c.domainStart()) * k / samples;
        const Vec3<double> p = curvePoint(c, t);
        length += glm::distance(prev, p);
        prev = p;
    }
    return length;
}

}  // namespace

Curve<double> reverseCurve(const Curve<double>& curve) {
    Curve<double> r = curve;
    const double sum = curve.domainStart() + curve.domainEnd();
    std::reverse(r.controlPoints.begin(), r.controlPoints.end());
    std::reverse(r.knots.begin(), r.knots.end());
    for (double& k : r.knots) k = sum - k;
    // The clamped ends must be exactly the domain ends again (sum - a may round).
    const double a = curve.domainStart(), b = curve.domainEnd();
    for (int k = 0; k <= r.degree; ++k) {
        r.knots[static_cast<size_t>(k)] = a;
        r.knots[r.knots.size() - 1 - static_cast<size_t>(k)] = b;
    }
    return r;
}

Result<Curve<double>> curvePiece(const Curve<double>& curve, double t0, double t1) {
    const double lo = std::min(t0, t1), hi = std::max(t0, t1);
    if (!(lo < hi) || lo < curve.domainStart() || hi > curve.domainEnd())
        return Error{"piece [" + std::to_string(t0) + ", " + std::to_string(t1) + "] is not a proper part of the curve's domain"};
    Curve<double> piece = curve;
    if (lo > piece.domainStart()) {
        auto split = splitCurve(piece, lo);
        if (!split) return split.error();
        piece = std::move(split->second);
    }
    if (hi < piece.domainEnd()) {
        auto split = splitCurve(piece, hi);
        if (!split) return split.error();
        piece = std::move(split->first);
    }
    return t1 < t0 ? reverseCurve(piece) : piece;
}

Curve<double> pointCurve(const glm::dvec3& p) {
    Curve<double> c;
    c.degree = 3;
    c.knots = {0, 0, 0, 0, 1, 1, 1, 1};
    c.controlPoints.assign(4, Vec4<double>(p, 1.0));
    return c;
}

Result<JoinedCurve> joinCurves(std::span<const Curve<double>> pieces, double tolerance) {
    if (pieces.empty()) return Error{"no pieces to join"};
    std::vector<Curve<double>> parts(pieces.begin(), pieces.end());
    int degree = 0;
    for (const auto& p : parts) degree = std::max(degree, p.degree);
    for (size_t k = 0; k < parts.size(); ++k) {
        auto elevated = elevateDegree(parts[k], degree);
        if (!elevated) return Error{"piece " + std::to_string(k) + ": " + elevated.error().message};
        parts[k] = std::move(*elevated);
    }
    std::vector<double> lengths;
    double total = 0;
    for (const auto& p : parts) total += lengths.emplace_back(curveLength(p));
    if (!(total > 0)) return Error{"the pieces have no length"};
    JoinedCurve out;
    out.breaks.push_back(0);
    double acc = 0;
    for (size_t k = 0; k < parts.size(); ++k) {
        acc += lengths[k];
        out.breaks.push_back(k + 1 == parts.size() ? 1.0 : acc / total);
    }
    Curve<double>& joined = out.curve;
    joined.degree = degree;
    for (size_t k = 0; k < parts.size(); ++k) {
        auto mapped = reparameterise(parts[k], out.breaks[k], out.breaks[k + 1]);
        if (!mapped) return Error{"piece " + std::to_string(k) + ": " + mapped.error().message};
        const Curve<double>& part = *mapped;
        if (k == 0) {
            joined = part;
            continue;
        }
        const Vec3<double> end = cartesian(joined.controlPoints.back()), start = cartesian(part.controlPoints.front());
        if (glm::distance(end, start) > tolerance)
            return Error{"piece " + std::to_string(k) + " starts at " + describe(start) + ", not where piece " + std::to_string(k - 1) +
                         " ends " + describe(end)};
        // Knots: the join value `degree` times (C0); control points: the shared one once.
        joined.knots.pop_back();
        joined.knots.insert(joined.knots.end(), part.knots.begin() + degree + 1, part.knots.end());
        joined.controlPoints.back() = part.controlPoints.front();
        joined.controlPoints.insert(joined.controlPoints.end(), part.controlPoints.begin() + 1, part.controlPoints.end());
    }
    if (Status s = validateCurve(joined); !s) return Error{"joined curve: " + s.message()};
    return out;
}

Result<Surface<double>> coonsPatch(const Curve<double>& bottom, const Curve<double>& right, const Curve<double>& top,
                                   const Curve<double>& left, double tolerance) {
    std::array<Curve<double>, 2> alongU{bottom, top}, alongV{left, right};
    for (const Curve<double>* c : {&bottom, &right, &top, &left}) {
        if (Status s = validateCurve(*c); !s) return s.error();
        if (!isPolynomial(*c)) return Error{"Coons patch sides must have weights 1"};
        if (c->domainStart() != 0.0 || c->domainEnd() != 1.0) return Error{"Coons patch sides must be parameterised over [0, 1]"};
    }
    const Vec3<double> p00 = curvePoint(bottom, 0.0), p10 = curvePoint(bottom, 1.0);
    const Vec3<double> p01 = curvePoint(top, 0.0), p11 = curvePoint(top, 1.0);
    const struct {
        Vec3<double> a, b;
        const char* name;
    } corners[] = {{p00, curvePoint(left, 0.0), "bottom-left"},
                   {p10, curvePoint(right, 0.0), "bottom-right"},
                   {p11, curvePoint(right, 1.0), "top-right"},
                   {p01, curvePoint(left, 1.0), "top-left"}};
    for (const auto& c : corners)
        if (glm::distance(c.a, c.b) > tolerance)
            return Error{std::string("the sides do not meet at the ") + c.name + " corner: " + describe(c.a) + " and " + describe(c.b)};
    if (Status s = makeCompatible<double>(alongU); !s) return Error{"bottom and top: " + s.message()};
    if (Status s = makeCompatible<double>(alongV); !s) return Error{"left and right: " + s.message()};
    if (alongU[0].degree != alongV[0].degree) {
        // Both directions take one degree (the ZSM format has one order per surface).
        const int degree = std::max(alongU[0].degree, alongV[0].degree);
        for (auto* pair : {&alongU, &alongV})
            for (Curve<double>& c : *pair) {
                auto elevated = elevateDegree(c, degree);
                if (!elevated) return elevated.error();
                c = std::move(*elevated);
            }
    }
    const Curve<double>&A = alongU[0], &C = alongU[1], &B = alongV[0], &D = alongV[1];
    Surface<double> s;
    s.degreeU = A.degree;
    s.degreeV = B.degree;
    s.knotsU = A.knots;
    s.knotsV = B.knots;
    s.rows = A.numControlPoints();
    s.cols = B.numControlPoints();
    s.controlPoints.assign(static_cast<size_t>(s.rows) * static_cast<size_t>(s.cols), Vec4<double>(0));
    const std::vector<double> r = greville(s.knotsU, s.degreeU, s.rows), sv = greville(s.knotsV, s.degreeV, s.cols);
    for (int i = 0; i < s.rows; ++i)
        for (int j = 0; j < s.cols; ++j) {
            const double ri = r[static_cast<size_t>(i)], sj = sv[static_cast<size_t>(j)];
            const Vec3<double> a = cartesian(A.controlPoints[static_cast<size_t>(i)]), c = cartesian(C.controlPoints[static_cast<size_t>(i)]);
            const Vec3<double> b = cartesian(B.controlPoints[static_cast<size_t>(j)]), d = cartesian(D.controlPoints[static_cast<size_t>(j)]);
            const Vec3<double> ruledV = (1 - sj) * a + sj * c, ruledU = (1 - ri) * b + ri * d;
            const Vec3<double> bilinear = (1 - ri) * (1 - sj) * p00 + ri * (1 - sj) * p10 + (1 - ri) * sj * p01 + ri * sj * p11;
            s.at(i, j) = Vec4<double>(ruledV + ruledU - bilinear, 1.0);
        }
    // The boundary rows and columns are the sides' own control points (bottom and top win at the corners).
    for (int j = 0; j < s.cols; ++j) {
        s.at(0, j) = B.controlPoints[static_cast<size_t>(j)];
        s.at(s.rows - 1, j) = D.controlPoints[static_cast<size_t>(j)];
    }
    for (int i = 0; i < s.rows; ++i) {
        s.at(i, 0) = A.controlPoints[static_cast<size_t>(i)];
        s.at(i, s.cols - 1) = C.controlPoints[static_cast<size_t>(i)];
    }
    if (Status st = validateSurface(s); !st) return st.error();
    return s;
}

Result<std::pair<Surface<double>, Surface<double>>> splitSurfaceV(const Surface<double>& s, double v) {
    Surface<double> lower = s, upper = s;
    for (int i = 0; i < s.rows; ++i) {
        Curve<double> row;
        row.degree = s.degreeV;
        row.knots = s.knotsV;
        for (int j = 0; j < s.cols; ++j) row.controlPoints.push_back(s.at(i, j));
        auto split = splitCurve(row, v);
        if (!split) return split.error();
        if (i == 0) {
            lower.knotsV = split->first.knots, upper.knotsV = split->second.knots;
            lower.cols = split->first.numControlPoints(), upper.cols = split->second.numControlPoints();
            lower.controlPoints.assign(static_cast<size_t>(s.rows) * static_cast<size_t>(lower.cols), Vec4<double>(0));
            upper.controlPoints.assign(static_cast<size_t>(s.rows) * static_cast<size_t>(upper.cols), Vec4<double>(0));
        }
        for (int j = 0; j < lower.cols; ++j) lower.at(i, j) = split->first.controlPoints[static_cast<size_t>(j)];
        for (int j = 0; j < upper.cols; ++j) upper.at(i, j) = split->second.controlPoints[static_cast<size_t>(j)];
    }
    return std::pair{std::move(lower), std::move(upper)};
}

}  // namespace mf
