#pragma once
// The two face models of the source document (section 5.3.2): a curve face model (a ZCM file) and
// a surface face model (a ZSM file). Feature i of a model has id i; the document's models hold
// kCurveFeatureCount curves and kSurfaceFeatureCount surfaces, but a model may hold fewer (e.g.
// one fitted curve) or more. Comments are the file's leading `#` lines, kept so that a model read
// from a file writes back byte for byte.

#include "core/model/feature_ids.h"
#include "core/nurbs/curve.h"
#include "core/nurbs/surface.h"
#include "core/util/result.h"

#include <string>
#include <vector>

namespace mf {

struct CurveFeature {
    CurveFeatureID id = cfNull;
    std::string description;  // one line, e.g. "forehead"
    Curve<double> curve;
};

struct CurveModel {
    std::vector<std::string> comments;  // one line each, without the leading "# "
    std::vector<CurveFeature> features;  // features[i].id == i
};

struct SurfaceFeature {
    SurfaceFeatureID id = sfNull;
    std::string description;  // one line, e.g. "Left Upper Eyebrow"
    Surface<double> surface;
};

struct SurfaceModel {
    std::vector<std::string> comments;
    std::string countDescription = "number of features";  // the text of the ZSM `f NUM DESCRIPTION` line
    std::vector<SurfaceFeature> features;  // features[i].id == i
};

// What every model must satisfy to be written: ids 0, 1, 2, ... in order; descriptions and
// comments on one line, descriptions without leading or trailing blanks (a reader trims them);
// every curve or surface valid (validateCurve / validateSurface).
Status validateCurveModel(const CurveModel& model);
Status validateSurfaceModel(const SurfaceModel& model);

// The model's surfaces in feature order (what the GPU model and the evaluators take).
std::vector<Surface<double>> surfacesOf(const SurfaceModel& model);

}  // namespace mf
