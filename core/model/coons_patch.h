#pragma once
// Surfaces from boundary curves by exact operations (the source document's section 5.4.2 builds
// them by inserting control points, which moves the boundary curves; nothing here moves them):
// pieces of curves are cut out by knot insertion (splitCurve), reversed, and joined C0 into one
// side curve; opposite sides are made compatible (degree elevation + knot refinement,
// makeCompatible); the patch is the bilinearly blended Coons patch of the four sides (The NURBS
// Book section 10.5; Farin, Curves and Surfaces for CAGD, ch. 22), whose control net is
//   P_ij = (1 - s_j) A_i + s_j C_i + (1 - r_i) B_j + r_i D_j - bilinear(corners; r_i, s_j)
// with A, C the bottom and top control points, B, D the left and right ones, and r_i, s_j the
// Greville abscissae of the u and v knots (a linear blend in B-spline form, exact for
// polynomial curves). The boundary rows of the net are the side curves' own control points, so
// the patch boundary is exactly the (compatible) side curve.
//
// Weights must be 1 (the generic face's curves are non-rational), and curves cubic or lower.

#include "core/nurbs/curve.h"
#include "core/nurbs/surface.h"
#include "core/util/result.h"

#include <array>
#include <span>
#include <utility>
#include <vector>

namespace mf {

// The part of curve between parameters t0 and t1, running from t0 to t1 (reversed when t1 < t0),
// keeping the original parameters (over [min, max]).
Result<Curve<double>> curvePiece(const Curve<double>& curve, double t0, double t1);

// The curve run backwards over the same domain: C'(t) = C(a + b - t).
Curve<double> reverseCurve(const Curve<double>& curve);

// One curve through the pieces in order (each must start where the one before ends, to
// tolerance), C0 at the joins, over [0, 1]: piece k takes [breaks[k], breaks[k+1]], its share
// proportional to its length. A piece's end point is replaced by the next piece's start point.
struct JoinedCurve {
    Curve<double> curve;
    std::vector<double> breaks;  // pieces.size() + 1 values, 0 .. 1
};
Result<JoinedCurve> joinCurves(std::span<const Curve<double>> pieces, double tolerance);

// A cubic "curve" that stays at p (a collapsed side), over [0, 1].
Curve<double> pointCurve(const glm::dvec3& p);

// The Coons patch of the sides, each over [0, 1]: bottom (v = 0) and top (v = 1) along u, left
// (u = 0) and right (u = 1) along v. Corners must agree within tolerance.
Result<Surface<double>> coonsPatch(const Curve<double>& bottom, const Curve<double>& right, const Curve<double>& top,
                                   const Curve<double>& left, double tolerance);

// The surface split along the isoparameter line v: the parts over [vStart, v] and [v, vEnd],
// sharing the control points of that line (knot insertion, parameters kept).
Result<std::pair<Surface<double>, Surface<double>>> splitSurfaceV(const Surface<double>& s, double v);

}  // namespace mf
