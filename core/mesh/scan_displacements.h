#pragma once
// Scan displacement files: the expression shapes of a scan as displacements of its neutral
// vertices, compact enough to commit (assets/third_party/ict-face/expressions_displacements.txt
// holds the ICT-FaceKit's 53 shapes: ~2 MB instead of 14 MB of OBJ files). Lines:
//   # TEXT                      comment; those before the n line are kept
//   n VERTICES UNITS            the neutral scan's vertex count, and the number of shapes
//   r FIRST LAST                vertices FIRST..LAST (inclusive) are covered: their displacements
//                               are in the file (the face region); ranges ascending, disjoint
//   e NAME                      starts a shape (names as in expression files)
//   v VERTEX DX DY DZ           its displacement of a covered vertex, in whole steps of
//                               kScanDisplacementStep cm; covered vertices without a v line do not move
// Displacements are quantised to the step (1 um; the ICT OBJs' six significant digits resolve
// 1 um at the face's 10 cm depth), the same whether they come from this file or from the OBJs
// (scanDisplacementsFrom), so both give the same expression fit. Errors: "FILE:LINE: rule".

#include "core/util/result.h"

#include <glm/vec3.hpp>

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mf {

inline constexpr double kScanDisplacementStep = 1e-4;  // cm
inline constexpr double kScanDisplacementSteps = 1e4;  // steps per cm: value = steps / this, exactly rounded
inline constexpr int kMaxScanVertices = 1 << 22;
inline constexpr int kMaxScanShapes = 1000;
inline constexpr int kMaxScanSteps = 1'000'000'000;               // |DX| etc.: 1 km, far above any face
inline constexpr size_t kMaxScanDisplacements = size_t{1} << 24;  // UNITS x VERTICES held in memory

struct ScanShape {
    std::string name;
    std::vector<glm::ivec3> steps;  // one per scan vertex; zero outside the covered ranges
};

struct ScanDisplacements {
    std::vector<std::string> comments;
    int vertexCount = 0;
    std::vector<std::pair<int, int>> covered;  // inclusive, ascending, disjoint
    std::vector<ScanShape> shapes;

    bool covers(int vertex) const;
    std::vector<glm::dvec3> displacements(size_t shape) const;  // cm, one per vertex
};

// The covered ranges of a sorted list of distinct vertices.
std::vector<std::pair<int, int>> vertexRanges(std::span<const int> sortedVertices);

// expressed[k] has the neutral scan's vertex order; displacements outside `covered` are dropped.
struct ExpressedScan {
    std::string name;
    std::span<const glm::dvec3> vertices;
};
Result<ScanDisplacements> scanDisplacementsFrom(std::span<const glm::dvec3> neutral,
                                                std::span<const ExpressedScan> expressed,
                                                std::vector<std::pair<int, int>> covered);

Result<ScanDisplacements> parseScanDisplacements(std::string_view text, const std::string& fileName);
Result<ScanDisplacements> readScanDisplacements(const std::string& path);
std::string formatScanDisplacements(const ScanDisplacements& displacements);
Status writeScanDisplacements(const std::string& path, const ScanDisplacements& displacements);  // atomic

}  // namespace mf
