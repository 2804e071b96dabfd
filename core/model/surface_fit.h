#pragma once
// Fitting a surface's interior to scan points by least squares, its boundary fixed (issue 3:
// "fit each surface's interior control points to the scan vertices of its region by least
// squares, boundary rows fixed, with a small smoothness term").
//
// Each point gets the parameters of its closest point on the surface (grid search, then
// Gauss-Newton on |S(u, v) - q|^2), and the projection and the solve are repeated from the
// fitted surface (`iterations` times). It is used if that foot point lies inside the domain (not on
// the boundary: such points belong to a neighbour), within maxDistance, and where the point's
// normal agrees with the surface's (so the inside of a nostril does not pull the nose). The
// interior control points P minimise
//   sum_k |S(u_k, v_k) - q_k|^2 + smoothness * n_points / n_terms * sum |second differences of the net|^2
// (a discrete bending energy of the control net, so sparse regions stay near the Coons blend's
// curvature), solved as one dense symmetric positive definite system (Cholesky). The boundary
// rows and columns are untouched, so neighbours stay exactly joined. Polynomial surfaces only.

#include "core/nurbs/surface.h"
#include "core/util/result.h"

#include <glm/vec3.hpp>

#include <span>

namespace mf {

struct SurfaceFitOptions {
    double smoothness = 0.05;
    double maxDistance = 1.0;      // cm
    double minNormalCosine = 0.5;  // point normal . surface normal
    int searchGrid = 24;           // samples per direction for the first guess
    int iterations = 3;            // project, solve; again from the new surface
    double minPointsPerUnknown = 1.0;  // fit only regions with at least this many points per interior control point
};

struct SurfaceFitResult {
    Surface<double> surface;
    size_t pointsUsed = 0;
    bool fitted = false;  // false: too few points (or no interior), the surface is returned unchanged
    double rmsBefore = 0;  // the used points' closest-point distances to the given surface
    double rmsAfter = 0;   // their distances to the fitted surface at the last pass's parameters
};

// normals[i] belongs to points[i] (unit or not; only its direction is used).
Result<SurfaceFitResult> fitSurfaceInterior(const Surface<double>& surface, std::span<const glm::dvec3> points,
                                            std::span<const glm::dvec3> normals, const SurfaceFitOptions& options = {});

}  // namespace mf
