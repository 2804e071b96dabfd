#pragma once
// The generic face's curve model from a real scan (the source document's section 5.4.1): each of
// the 34 curve features is reverse-computed as a clamped cubic through its data points on the
// scan (assets/generic_face_curves.txt), weights 1.
//
// Parameterisation: chord length, the document's choice (eq. 5.4). End condition: Bessel (end
// tangents of the parabola through the first / last three points), not the document's flat ends
// (P_1 = P_0, i.e. C'(0) = 0): a zero end derivative gives a curve that stops dead at every
// corner, so the surfaces built from these curves would have degenerate boundary tangents and
// normals exactly where curves meet; Bessel ends keep the tangent the data shows and stay local
// (unlike natural ends, which straighten the last span).

#include "core/mesh/obj_mesh.h"
#include "core/model/face_model.h"
#include "core/model/segmentation.h"
#include "core/nurbs/interpolate.h"

#include <span>
#include <vector>

namespace mf {

inline constexpr CurveFitOptions kGenericCurveFitOptions{Parameterisation::ChordLength, EndCondition::Bessel};

struct GenericCurve {
    std::vector<glm::dvec3> dataPoints;  // the scan vertices, in curve order
    std::vector<double> parameters;      // t_k of each data point on the curve
    double maxResidual = 0;              // max |C(t_k) - q_k|, cm
};

struct GenericCurves {
    CurveModel model;                  // 34 features, ids and descriptions of table 5.3
    std::vector<GenericCurve> curves;  // curves[i] belongs to model.features[i]
};

Result<GenericCurves> buildGenericCurves(const ObjMesh& scan, std::span<const CurveDataPoints> segmentation);

}  // namespace mf
