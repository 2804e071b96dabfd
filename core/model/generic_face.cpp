#include "core/model/generic_face.h"

namespace mf {

Result<GenericCurves> buildGenericCurves(const ObjMesh& scan, std::span<const CurveDataPoints> segmentation) {
    if (segmentation.size() != static_cast<size_t>(kCurveFeatureCount))
        return Error{"the segmentation has " + std::to_string(segmentation.size()) + " curves, expected " +
                     std::to_string(kCurveFeatureCount)};
    GenericCurves out;
    out.model.comments = {"MimicFace generic face: 34 curve features reverse-computed (cubic, chord length, Bessel ends)",
                          "through their data points on the ICT Face Model Light neutral scan (assets/generic_face_curves.txt)"};
    for (int id = 0; id < kCurveFeatureCount; ++id) {
        const CurveDataPoints& data = segmentation[static_cast<size_t>(id)];
        if (data.id != id) return Error{"segmentation entry " + std::to_string(id) + " holds curve " + std::to_string(data.id)};
        GenericCurve curve;
        for (int v : data.vertices) {
            if (v < 0 || static_cast<size_t>(v) >= scan.vertices.size())
                return Error{"curve " + std::to_string(id) + ": vertex " + std::to_string(v) + " is outside the scan"};
            curve.dataPoints.push_back(scan.vertices[static_cast<size_t>(v)]);
        }
        auto fit = interpolateCurve(curve.dataPoints, kGenericCurveFitOptions);
        if (!fit) return Error{"curve " + std::to_string(id) + " (" + data.name + "): " + fit.error().message};
        curve.parameters = std::move(fit->parameters);
        curve.maxResidual = fit->maxResidual;
        out.model.features.push_back({CurveFeatureID{id}, std::string(featureDescription(CurveFeatureID{id})), std::move(fit->curve)});
        out.curves.push_back(std::move(curve));
    }
    return out;
}

}  // namespace mf
