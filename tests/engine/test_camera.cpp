#include "engine/camera.h"

#include <catch2/catch.hpp>

using namespace mf;

TEST_CASE("a framed box lies inside the view volume, centred", "[engine][camera]") {
    const glm::vec3 lo(-9, -12, -2), hi(9, 10, 11);
    for (View view : {View::Front, View::Left, View::Right, View::Top, View::ThreeQuarter}) {
        const Camera c = frameBox(lo, hi, view, 16.0f / 9.0f);
        const glm::vec4 centre = c.viewProjection() * glm::vec4((lo + hi) * 0.5f, 1.0f);
        CHECK(std::abs(centre.x / centre.w) < 1e-5);
        CHECK(std::abs(centre.y / centre.w) < 1e-5);
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
            const glm::vec4 clip = c.viewProjection() * glm::vec4(p, 1.0f);
            CHECK(clip.w > 0);
            CHECK(std::abs(clip.x / clip.w) <= 1.0f);
            CHECK(std::abs(clip.y / clip.w) <= 1.0f);
            CHECK(clip.z / clip.w >= 0.0f);
            CHECK(clip.z / clip.w <= 1.0f);
        }
    }
}

TEST_CASE("views look from the documented sides, +y up on screen", "[engine][camera]") {
    const glm::vec3 lo(-1), hi(1);
    CHECK(frameBox(lo, hi, View::Front, 1).eye.z > 0);
    CHECK(frameBox(lo, hi, View::Left, 1).eye.x < 0);
    CHECK(frameBox(lo, hi, View::Right, 1).eye.x > 0);
    CHECK(frameBox(lo, hi, View::Top, 1).eye.y > 0);
    // Vulkan's framebuffer y points down: a point above the centre has negative clip y.
    const Camera front = frameBox(lo, hi, View::Front, 1);
    const glm::vec4 up = front.viewProjection() * glm::vec4(0, 0.5f, 0, 1);
    CHECK(up.y / up.w < 0);
    CHECK(parseView("3q").ok());
    CHECK(parseView("back").error().message == "unknown view 'back' (front, left, right, top, 3q)");
}

TEST_CASE("pixelsPerUnit is the screen length of a unit segment facing the camera", "[engine][camera]") {
    const glm::vec3 lo(-9, -12, -2), hi(9, 10, 11);
    for (View view : {View::Front, View::ThreeQuarter}) {
        const Camera c = frameBox(lo, hi, view, 16.0f / 9.0f);
        const glm::vec3 right = glm::vec3(glm::inverse(c.view)[0]);  // the camera's +x in world space
        for (const glm::vec3& p : {(lo + hi) * 0.5f, lo, hi}) {
            const glm::vec4 a = c.viewProjection() * glm::vec4(p - right * 0.5f, 1.0f);
            const glm::vec4 b = c.viewProjection() * glm::vec4(p + right * 0.5f, 1.0f);
            // Normalised device x spans 2 over the width, 720 * 16 / 9 pixels.
            const float pixels = (b.x / b.w - a.x / a.w) * 0.5f * 720.0f * 16.0f / 9.0f;
            CHECK(pixelsPerUnit(c, p, 720.0f) == Approx(pixels).epsilon(1e-3));
        }
    }
}
