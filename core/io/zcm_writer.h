#pragma once
// Writing curve face models in the source document's ZCM format (Appendix A):
//   # comment            h NUM (curve features in the model)      f ID DESCRIPTION
//   - ID NUM (control points)   = ID NUM (knots = control points + order)
//   c ID INDEX X Y Z [W]        u ID INDEX t
// The optional fifth number W on `c` lines is MimicFace's backwards-compatible extension for
// rational curves; it is omitted when all weights of a curve are 1. Numbers are written in the
// shortest form that reads back exactly.

#include "core/nurbs/curve.h"

#include <span>
#include <string>

namespace mf {

struct CurveFeatureRecord {
    int id = 0;
    std::string description;
    Curve<double> curve;
};

std::string formatZcm(std::span<const CurveFeatureRecord> curves, int featureCount, const std::string& comment);
Status writeZcm(const std::string& path, std::span<const CurveFeatureRecord> curves, int featureCount,
                const std::string& comment);

}  // namespace mf
