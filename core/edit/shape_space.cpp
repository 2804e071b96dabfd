#include "core/edit/shape_space.h"

#include "core/io/identity_file.h"
#include "core/io/proportions_file.h"
#include "core/io/surface_landmarks_file.h"
#include "core/io/zsm.h"

#include <filesystem>

namespace mf {

Result<ShapeSpace> loadShapeSpace(const std::string& assetsDir) {
    const std::filesystem::path dir(assetsDir);
    auto generic = readZsm((dir / "generic_face.zsm").string());
    if (!generic) return generic.error();
    auto units = readIdentities((dir / "identities.zid").string(), *generic);
    if (!units) return units.error();
    auto landmarks = readSurfaceLandmarks((dir / "generic_face_landmarks.txt").string(), *generic);
    if (!landmarks) return landmarks.error();
    auto proportions = readProportions((dir / "proportions.txt").string());
    if (!proportions) return proportions.error();
    auto space = IdentitySpace::create(*generic, *units, std::move(landmarks->points));
    if (!space) return space.error();
    return ShapeSpace{std::move(*space), std::move(*proportions)};
}

FaceProportions measureFace(const ShapeSpace& shape, const SurfaceModel& face) {
    FaceProportions out;
    for (const SurfacePoint& p : shape.identity.landmarkPoints()) out.landmarks.push_back(pointOn(face, p));
    out.measurements = measureAll(shape.proportions, out.landmarks);
    out.ratios = ratiosOf(shape.proportions, out.measurements);
    return out;
}

}  // namespace mf
