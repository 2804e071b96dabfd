#pragma once
// The 68 iBUG (Multi-PIE) landmarks on a face model as surface points (surface, u, v): what the
// proportion sliders measure and what a photo's landmarks are fitted to. They are found once, on the
// generic face, as the closest points of the scan's landmark vertices (the inner lip landmarks
// 61-63 on the upper lip and 65-67 on the lower lip, so that they part with the lips), and then
// stay at their parameters: however the face is shaped or expressed, a landmark moves with its
// surface.

#include "core/mesh/obj_mesh.h"
#include "core/model/face_model.h"

#include <glm/vec3.hpp>

#include <span>
#include <string>
#include <vector>

namespace mf {

struct SurfacePoint {
    int surface = 0;  // index into the model's features
    double u = 0, v = 0;
};

// landmarkVertices: the scan's 68 landmark vertices (core/io/landmarks.h), in iBUG order.
Result<std::vector<SurfacePoint>> findSurfaceLandmarks(const SurfaceModel& model, const ObjMesh& scan,
                                                       std::span<const int> landmarkVertices);

// The comments of the generic face's landmark file (assets/generic_face_landmarks.txt).
extern const std::vector<std::string> kGenericLandmarkComments;

// The point on the model; p.surface must be one of its features, (u, v) inside its domain.
glm::dvec3 pointOn(const SurfaceModel& model, const SurfacePoint& p);

}  // namespace mf
