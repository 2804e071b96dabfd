#pragma once
// What shaping a face needs, read from the assets folder: the generic face (generic_face.zsm), its
// identity units (identities.zid) and landmarks (generic_face_landmarks.txt), which make the
// identity space, and the named proportions (proportions.txt). Errors name the file and line.

#include "core/model/identity_space.h"
#include "core/model/proportions.h"

#include <string>

namespace mf {

struct ShapeSpace {
    IdentitySpace identity;
    Proportions proportions;
};

Result<ShapeSpace> loadShapeSpace(const std::string& assetsDir);

// A face's measurements and ratios (core/model/proportions.h) at its landmarks.
struct FaceProportions {
    std::vector<glm::dvec3> landmarks;
    std::vector<double> measurements, ratios;
};
FaceProportions measureFace(const ShapeSpace& shape, const SurfaceModel& face);

}  // namespace mf
