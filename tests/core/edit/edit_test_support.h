#pragma once
// Shared by the core/edit tests: the generic face, scratch directories, and a camera built like
// engine/camera.h's frameBox (perspective, Vulkan depth [0, 1], y flipped) in double precision.

#include "core/edit/face_document.h"
#include "core/util/atomic_file.h"
#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <filesystem>
#include <string>

namespace mf::test {

inline const std::string kAssetsDir = MIMICFACE_ASSETS_DIR;
inline const std::string kGenericZsm = kAssetsDir + "/generic_face.zsm";
inline const std::string kGenericZcm = kAssetsDir + "/generic_face.zcm";

inline std::string readFile(const std::string& path) {
    Result<std::string> text = readTextFile(path);
    REQUIRE(text.ok());
    return *text;
}

inline void copyFile(const std::string& from, const std::string& to) {
    std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
}

// The generic face (surfaces and curves) opened from copies in `dir`, so that tests may save over them.
inline FaceDocument openGenericCopy(const ScratchDir& dir) {
    copyFile(kGenericZsm, dir.file("face.zsm"));
    copyFile(kGenericZcm, dir.file("face.zcm"));
    Result<FaceDocument> doc = FaceDocument::open(dir.file("face.zsm"));
    REQUIRE(doc.ok());
    return std::move(doc).value();
}

inline FaceDocument openGeneric() {
    Result<FaceDocument> doc = FaceDocument::open(kGenericZsm);
    REQUIRE(doc.ok());
    return std::move(doc).value();
}

// projection * view of a camera looking at `centre` from `eye` (vertical field of view 30
// degrees), in Vulkan clip space as engine/camera.h builds it.
inline glm::dmat4 vulkanViewProjection(const glm::dvec3& eye, const glm::dvec3& centre, double aspect, double nearPlane,
                                       double farPlane, const glm::dvec3& up = {0, 1, 0}) {
    glm::dmat4 projection = glm::perspectiveRH_ZO(glm::radians(30.0), aspect, nearPlane, farPlane);
    projection[1][1] *= -1;  // Vulkan's framebuffer y points down
    return projection * glm::lookAt(eye, centre, up);
}

// The front view of a document's control points, as frameBox frames it (90 % of the smaller side).
inline glm::dmat4 frontViewOf(const FaceDocument& doc, double aspect) {
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const glm::dvec3& p : doc.logicalPositions()) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const glm::dvec3 centre = (lo + hi) * 0.5;
    const double radius = glm::length(hi - lo) * 0.5;
    const double halfFov = std::min(glm::radians(30.0), 2 * std::atan(std::tan(glm::radians(15.0)) * aspect)) / 2;
    const double distance = radius / std::sin(halfFov) / 0.9;
    return vulkanViewProjection(centre + glm::dvec3(0, 0, distance), centre, aspect,
                                std::max(distance - 2 * radius, distance * 0.01), distance + 2 * radius);
}

// Lines of two texts that differ, by line number (0-based); the texts must have as many lines.
inline std::vector<size_t> differingLines(const std::string& a, const std::string& b) {
    auto split = [](const std::string& s) {
        std::vector<std::string> out;
        size_t start = 0;
        while (start <= s.size()) {
            const size_t end = s.find('\n', start);
            out.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
            if (end == std::string::npos) break;
            start = end + 1;
        }
        return out;
    };
    const auto la = split(a), lb = split(b);
    REQUIRE(la.size() == lb.size());
    std::vector<size_t> out;
    for (size_t i = 0; i < la.size(); ++i)
        if (la[i] != lb[i]) out.push_back(i);
    return out;
}

// The line of a ZSM text holding surface `feature`'s control point (row, col): "* ID ROW COL ...".
inline std::string zsmPointPrefix(int feature, int row, int col) {
    return "* " + std::to_string(feature) + " " + std::to_string(row) + " " + std::to_string(col) + " ";
}
inline std::string zcmPointPrefix(int feature, int index) {
    return "c " + std::to_string(feature) + " " + std::to_string(index) + " ";
}

}  // namespace mf::test
