#pragma once
// Fitting a surface's interior to scan points by least squares, its boundary fixed (issue 3:
// "fit each surface's interior control points to the scan vertices of its region by least
// squares, boundary rows fixed, with a small smoothness term").
//
// Each point comes with first-guess parameters (core/model/scan_region.h maps a region onto the
// patch's domain). The interior control points P minimise
//   sum_k |S(u_k, v_k) - q_k|^2 + smoothness * n_points / n_terms * sum |second differences of the net - those of the
//   given net|^2
// (a discrete bending energy of the change, so sparse regions keep the given net's shape), plus
// jointWeight * n_points * |C1 defect|^2 at every control point where an interior knot of full multiplicity
// makes the surface only C0 (knots inserted for neighbours' corners or a split), solved
// as one sparse symmetric positive definite system (core/util/envelope_cholesky.h). Then every
// point's parameters are corrected to its closest point on the fitted surface (Gauss-Newton from
// its parameters, so it stays in its place) and the system is solved again (Hoschek's parameter
// correction), `iterations` times. The boundary rows and columns are untouched, so neighbours
// stay exactly joined. Polynomial surfaces only.

#include "core/nurbs/surface.h"
#include "core/util/result.h"

#include <glm/vec3.hpp>

#include <span>

namespace mf {

struct SurfaceFitOptions {
    double smoothness = 0.0003;
    double jointWeight = 1000;  // of C1 across interior C0 knots, per term, times the number of points (each weighs 1)
    int iterations = 4;         // solves; after each but the last, parameters are corrected
    size_t minPoints = 16;      // fewer points: the surface is returned unchanged
};

struct FitSample {
    glm::dvec3 point{0};
    double u = 0, v = 0;  // first guess, inside the surface's domain
};

struct SurfaceFitResult {
    Surface<double> surface;
    size_t pointsUsed = 0;
    bool fitted = false;   // false: too few points (or no interior), the surface is returned unchanged
    double rmsBefore = 0;  // the points' distances to the given surface (closest points from their guesses)
    double rmsAfter = 0;   // their closest-point distances to the fitted surface
};

Result<SurfaceFitResult> fitSurfaceInterior(const Surface<double>& surface, std::span<const FitSample> samples,
                                            const SurfaceFitOptions& options = {});

}  // namespace mf
