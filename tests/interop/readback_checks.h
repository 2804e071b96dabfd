#pragma once
// What every read-back must show, whichever format carried the model: the kernel's load and
// transfer report no fails, one face per surface and one edge per curve arrive, named by the
// features' descriptions in id order, as B-splines with the same degrees, control points,
// weights, knots and domains, evaluating to the product's points, derivatives and normals
// within kToleranceCm on a 9 x 9 grid (9 points per curve).

#include "core/model/face_model.h"
#include "tests/interop/occt_readback.h"

namespace mf::interop {

inline constexpr double kToleranceCm = 1e-9;
// Normals on collapsed edges (occt_readback.h): at the same nudged parameter (where the normal
// turns fastest, as at the lips' corners, two double evaluators agree to about 1e-7), and against
// OCCT's limit normal, which MimicFace's nudge approximates to a few 1e-6.
inline constexpr double kSingularNormalTolerance = 2e-7;
inline constexpr double kLimitNormalTolerance = 1e-5;

int countShapes(const TopoDS_Shape& shape, TopAbs_ShapeEnum type);
void checkReadBack(const ReadBack& rb, const SurfaceModel& surfaces, const CurveModel& curves);

}  // namespace mf::interop
