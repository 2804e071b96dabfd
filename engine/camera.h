#pragma once
// Cameras that frame a bounding box from a standard view, with Vulkan's clip conventions
// (y down in framebuffer space, depth in [0, 1]).
//
// Views (the face looks along +z, +y up): front looks from +z; left from -x and right from +x
// (the viewer's left and right); top from +y; 3q is the front view turned 35 degrees towards +x
// and raised 15 degrees.

#include "core/util/result.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <string_view>

namespace mf {

enum class View { Front, Left, Right, Top, ThreeQuarter };

Result<View> parseView(std::string_view name);

struct Camera {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};  // Vulkan clip space
    glm::vec3 eye{0.0f};
    glm::mat4 viewProjection() const { return projection * view; }
};

// A perspective camera (vertical field of view 30 degrees) whose view of [lo, hi] fills about
// 90 % of the smaller image side.
Camera frameBox(const glm::vec3& lo, const glm::vec3& hi, View view, float aspect);

// How many pixels of a viewport `viewportHeight` high a unit length spans at `point`, facing the camera.
float pixelsPerUnit(const Camera& camera, const glm::vec3& point, float viewportHeight);

}  // namespace mf
