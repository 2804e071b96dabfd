#pragma once
// The generic face's expression units (assets/expressions.zex): the ICT-FaceKit's 53 ARKit-named
// shapes (assets/third_party/ict-face/expressions_displacements.txt) fitted as control-net
// deltas of the generic face (core/model/expression_fit.h), deterministically: the committed asset
// is this function's output, whether the shapes come from the OBJs or from the committed file.

#include "core/mesh/obj_mesh.h"
#include "core/mesh/scan_displacements.h"
#include "core/model/expression_fit.h"

#include <span>
#include <string>
#include <vector>

namespace mf {

// The comments of the committed shape file (assets/third_party/ict-face/expressions_displacements.txt).
extern const std::vector<std::string> kExpressionShapeComments;

// The generic face's fit: smoothness 0.01, the mouth line closed (the lips stay joined), deltas
// under 10 um zero, rounded to 1e-10 cm.
ExpressionFitOptions genericExpressionFitOptions();

// The vertices whose displacements the committed shape file holds: those with a foot on the face
// within twice the fit's distance (a margin, so that a slightly changed face still finds its data).
std::vector<std::pair<int, int>> genericDisplacementCoverage(const SurfaceModel& model, const ObjMesh& neutralScan);

struct GenericExpressions {
    ExpressionSet set;
    std::vector<ExpressionFitStats> stats;  // stats[i] belongs to set.units[i]
    size_t vertices = 0;                    // mapped scan vertices
    double neutralRms = 0, neutralMax = 0;  // their distances to the neutral face, cm
};

// built: the surfaces as buildGenericSurfaces makes them from the curves and topology, for their
// seams (boundaries); `model` must have their boundary control points and their knots, or a
// refinement of them (knots inserted after the neutral fit: the same surfaces with more control
// points; its interiors are fitted to the scan). Refuses shapes that do not cover a mapped vertex.
Result<GenericExpressions> fitGenericExpressions(const SurfaceModel& model, const GenericSurfaces& built,
                                                 const ObjMesh& neutralScan, const ScanDisplacements& shapes);

// The largest G0 gap of the model posed with each unit at weight 1 (sharedEdges of `built` with
// the posed model; built.model is not used), cm, and its unit.
struct ExpressedGap {
    double gap = 0;
    int unit = -1;
};
Result<ExpressedGap> largestExpressedGap(const GenericSurfaces& built, const SurfaceModel& model,
                                         const ExpressionSet& set);

}  // namespace mf
