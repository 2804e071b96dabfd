#pragma once
// The generic face's surface model: each of the 21 surface features is a Coons patch of curve
// pieces (assets/generic_face_surfaces.txt), or one half of one, built from the reverse-computed
// curves by exact operations only (core/model/coons_patch.h). A piece of a curve that bounds two
// surfaces is cut from the same curve for both, so their shared edge is that curve: the G0 gap is
// zero up to rounding by construction, and sharedEdges() measures it.
//
// Beyond the same curve, neighbours get the same control points along it: the patches' knots are
// refined until every shared range carries the same knots on both sides
// (core/model/knot_harmonisation.h), and the curves are refined to match, so a point on a seam is
// one logical point of every surface and curve through it (core/model/shared_points.h); the copies
// are then made bit-identical. The knots that arrive from all round the face give every patch
// enough control points to follow the scan (more knots only made the fit worse).
//
// fitGenericSurfaces then moves each patch's interior control points towards the scan by least
// squares (core/model/surface_fit.h), boundary rows fixed, so the joins stay exact. A patch that
// is two surface features is fitted whole and split afterwards, so its halves join C2.

#include "core/mesh/obj_mesh.h"
#include "core/model/face_model.h"
#include "core/model/generic_face.h"
#include "core/model/knot_harmonisation.h"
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
    CurveModel curves;  // the 34 curves refined to carry the surfaces' boundary knots (same curves)
    // The patches the features are made of (whole; a split patch is two features), their sides'
    // records, and which patch and part each feature is.
    std::vector<Surface<double>> patches;
    std::vector<PatchBoundary> patchBoundaries;
    std::vector<SurfaceTopology> parts;  // parts[i] belongs to model.features[i]
};

inline constexpr double kGenericJoinTolerance = 1e-9;  // cm: curve ends that must meet, do so to this

Result<GenericSurfaces> buildGenericSurfaces(const GenericCurves& curves, const FaceTopology& topology);

// Fits every patch's interior to the scan vertices of its region (core/model/scan_region.h;
// boundary fixed), inserts a knot across each lip beside the mouth line (room for the
// expressions), then splits the patches into the features again. result[i] belongs to patch i.
struct SurfaceRegionFit {
    size_t pointsUsed = 0;
    bool fitted = false;
    double rmsBefore = 0, rmsAfter = 0;  // cm
};
inline constexpr SurfaceFitOptions kGenericSurfaceFitOptions{};
Result<std::vector<SurfaceRegionFit>> fitGenericSurfaces(GenericSurfaces& surfaces, const ObjMesh& scan);

// Two surfaces meeting along (part of) one curve, and the largest distance between their
// boundaries there, sampled at `samples` points of the common parameter range.
struct SharedEdge {
    SurfaceFeatureID a = sfNull, b = sfNull;
    PatchSideIndex sideA = kBottom, sideB = kBottom;
    int curve = cfNull;  // as SurfaceBoundary::curve
    double t0 = 0, t1 = 0;
    double gap = 0;  // cm
    // Whether both sides hold the same control points along the edge, to the last bit (then every
    // point there is one logical point, and edits keep the edge closed), and how many points that is.
    bool sameControlPoints = false;
    int controlPoints = 0;
};

std::vector<SharedEdge> sharedEdges(const GenericSurfaces& surfaces, int samples = 33);

// The edges as text, one per line: "SURFACE_A SIDE_A SURFACE_B SIDE_B CURVE SHARING" (CURVE is a
// curve feature ID, or split:PATCH for the isoparameter line between the two halves of a patch;
// SHARING is "shared" where both sides hold the same control points, else "own"), with a header;
// no gaps or parameters, so that the file is the same wherever it is built.
std::string formatSharedEdges(std::span<const SharedEdge> edges);

}  // namespace mf
