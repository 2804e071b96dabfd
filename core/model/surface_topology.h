#pragma once
// The generic face's surface topology as data (assets/generic_face_surfaces.txt): every surface
// feature is a four-sided patch, or one half of one, whose sides are chains of pieces of the
// curve features. The file's own header documents the syntax; in short:
//
//   point NAME VERTEX           name a scan vertex (index or lmN)
//   patch NAME SIDE PIECE...    SIDE is bottom|right|top|left; PIECE is CURVE/FROM/TO or @VERTEX
//   surface ID PATCH PART       PART is whole|lower|upper
//
// Checks: pieces name data points of their curve (a vertex that occurs twice on a curve must be
// written start or end), the pieces of a side connect end to start, the four sides of a patch meet
// at its corners (bottom and left start together, bottom ends where right starts, top and right
// end together, left ends where top starts), every surface feature is defined once, and a patch
// used whole is not also used in halves.

#include "core/model/feature_ids.h"
#include "core/model/segmentation.h"
#include "core/util/result.h"

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mf {

struct CurvePiece {
    CurveFeatureID curve = cfNull;
    int from = 0, to = 0;  // data point indices on the curve; to < from runs the curve backwards
};

// A side is either a chain of pieces or, for a collapsed side, one vertex.
struct PatchSide {
    std::vector<CurvePiece> pieces;
    int collapsedVertex = -1;
};

enum PatchSideIndex : int { kBottom = 0, kRight = 1, kTop = 2, kLeft = 3 };

struct PatchTopology {
    std::string name;
    std::array<PatchSide, 4> sides;  // indexed by PatchSideIndex
};

enum class PatchPart { Whole, Lower, Upper };

struct SurfaceTopology {
    SurfaceFeatureID id = sfNull;
    int patch = -1;  // index into FaceTopology::patches
    PatchPart part = PatchPart::Whole;
};

struct FaceTopology {
    std::vector<PatchTopology> patches;
    std::vector<SurfaceTopology> surfaces;  // surfaces[i].id == i, kSurfaceFeatureCount of them
};

Result<FaceTopology> parseFaceTopology(std::string_view text, const std::string& fileName, std::span<const int> landmarks,
                                       std::span<const CurveDataPoints> segmentation);
Result<FaceTopology> readFaceTopology(const std::string& path, std::span<const int> landmarks,
                                      std::span<const CurveDataPoints> segmentation);

}  // namespace mf
