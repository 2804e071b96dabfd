#pragma once
// The generic face's surface model: each of the 21 surface features is a Coons patch of curve
// pieces (assets/generic_face_surfaces.txt), or one half of one, built from the reverse-computed
// curves by exact operations only (core/model/coons_patch.h). A piece of a curve that bounds two
// surfaces is cut from the same curve for both, so their shared edge is that curve: the G0 gap is
// zero up to rounding by construction, and sharedEdges() measures it.
//
// fitGenericSurfaces then moves each surface's interior control points towards the scan by least
// squares (core/model/surface_fit.h), boundary rows fixed, so the joins stay exact.

#include "core/io/obj_mesh.h"
#include "core/model/face_model.h"
#include "core/model/generic_face.h"
#include "core/model/surface_fit.h"
#include "core/model/surface_topology.h"

#include <span>
#include <string>
#include <vector>

namespace mf {

// Where a curve piece (or a patch's split line) lies on a surface's boundary: along side `side`,
// the side parameter s in [s0, s1] is the curve parameter t in [t0, t1], affinely.
struct SurfaceBoundary {
    SurfaceFeatureID surface = sfNull;
    PatchSideIndex side = kBottom;
    int curve = cfNull;  // a CurveFeatureID, or -1 - patch index for the line that splits a patch in halves
    double t0 = 0, t1 = 0;
    double s0 = 0, s1 = 0;
};

struct GenericSurfaces {
    SurfaceModel model;  // 21 features, ids and descriptions of table 5.4
    std::vector<SurfaceBoundary> boundaries;
};

inline constexpr double kGenericJoinTolerance = 1e-9;  // cm: curve ends that must meet, do so to this

Result<GenericSurfaces> buildGenericSurfaces(const GenericCurves& curves, const FaceTopology& topology);

// Fits every surface's interior to the scan vertices of its region (boundary fixed). The generic
// face's options: smoothness 0.05, 3 passes, at least one point per unknown. result[i] belongs to surface i.
struct SurfaceRegionFit {
    size_t pointsUsed = 0;
    bool fitted = false;
    double rmsBefore = 0, rmsAfter = 0;  // cm
};
inline constexpr SurfaceFitOptions kGenericSurfaceFitOptions{0.05, 1.0, 0.5, 24, 3, 1.0};
Result<std::vector<SurfaceRegionFit>> fitGenericSurfaces(GenericSurfaces& surfaces, const ObjMesh& scan);

// Two surfaces meeting along (part of) one curve, and the largest distance between their
// boundaries there, sampled at `samples` points of the common parameter range.
struct SharedEdge {
    SurfaceFeatureID a = sfNull, b = sfNull;
    PatchSideIndex sideA = kBottom, sideB = kBottom;
    int curve = cfNull;  // as SurfaceBoundary::curve
    double t0 = 0, t1 = 0;
    double gap = 0;  // cm
};

std::vector<SharedEdge> sharedEdges(const GenericSurfaces& surfaces, int samples = 33);

// The edges as text, one per line: "SURFACE_A SIDE_A SURFACE_B SIDE_B CURVE" (CURVE is a curve
// feature ID, or split:PATCH for the isoparameter line between the two halves of a patch), with a
// header; no gaps or parameters, so that the file is the same wherever it is built.
std::string formatSharedEdges(std::span<const SharedEdge> edges);

}  // namespace mf
