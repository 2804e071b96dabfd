#include "engine/camera.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <string>

namespace mf {

Result<View> parseView(std::string_view name) {
    if (name == "front") return View::Front;
    if (name == "left") return View::Left;
    if (name == "right") return View::Right;
    if (name == "top") return View::Top;
    if (name == "3q") return View::ThreeQuarter;
    return Error{"unknown view '" + std::string(name) + "' (front, left, right, top, 3q)"};
}

Camera frameBox(const glm::vec3& lo, const glm::vec3& hi, View view, float aspect) {
    const glm::vec3 centre = (lo + hi) * 0.5f;
    const float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-6f);
    glm::vec3 direction(0, 0, 1), up(0, 1, 0);
    switch (view) {
        case View::Front:
            break;
        case View::Left:
            direction = {-1, 0, 0};
            break;
        case View::Right:
            direction = {1, 0, 0};
            break;
        case View::Top:
            direction = {0, 1, 0}, up = {0, 0, -1};
            break;
        case View::ThreeQuarter: {
            const float yaw = glm::radians(35.0f), pitch = glm::radians(15.0f);
            direction = {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
            break;
        }
    }
    const float fovY = glm::radians(30.0f);
    // Distance at which the bounding sphere fits 90 % of the smaller field of view.
    const float halfFov = std::min(fovY, 2 * std::atan(std::tan(fovY / 2) * aspect)) / 2;
    const float distance = radius / std::sin(halfFov) / 0.9f;
    Camera c;
    c.eye = centre + direction * distance;
    c.view = glm::lookAt(c.eye, centre, up);
    c.projection =
        glm::perspectiveRH_ZO(fovY, aspect, std::max(distance - 2 * radius, distance * 0.01f), distance + 2 * radius);
    c.projection[1][1] *= -1;  // Vulkan's framebuffer y points down
    return c;
}

float pixelsPerUnit(const Camera& camera, const glm::vec3& point, float viewportHeight) {
    const float depth = std::max(-(camera.view * glm::vec4(point, 1.0f)).z, 1e-6f);
    return std::abs(camera.projection[1][1]) * viewportHeight * 0.5f / depth;
}

}  // namespace mf
