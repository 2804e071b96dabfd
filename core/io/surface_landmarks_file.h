#pragma once
// Surface landmark files (assets/generic_face_landmarks.txt): the 68 iBUG landmarks of a face model
// as surface points (core/model/surface_landmarks.h). Lines:
//   # TEXT                  comment; those before the n line are kept
//   n COUNT                 the number of landmarks
//   l INDEX SURFACE U V     landmark INDEX (0 .. COUNT-1, each once) at (U, V) of surface SURFACE
// Reading needs the model: surface ids inside it, (U, V) inside the surface's domain. Errors are
// "FILE:LINE: rule", every one found. Writing is canonical (index order, shortest round-trip numbers).

#include "core/model/surface_landmarks.h"
#include "core/util/result.h"

#include <string>
#include <string_view>
#include <vector>

namespace mf {

inline constexpr int kMaxSurfaceLandmarks = 1000;

struct SurfaceLandmarks {
    std::vector<std::string> comments;
    std::vector<SurfacePoint> points;  // points[i]: landmark i
};

Result<SurfaceLandmarks> parseSurfaceLandmarks(std::string_view text, const std::string& fileName,
                                               const SurfaceModel& model);
Result<SurfaceLandmarks> readSurfaceLandmarks(const std::string& path, const SurfaceModel& model);
std::string formatSurfaceLandmarks(const SurfaceLandmarks& landmarks);
Status writeSurfaceLandmarks(const std::string& path, const SurfaceLandmarks& landmarks);  // atomic

}  // namespace mf
