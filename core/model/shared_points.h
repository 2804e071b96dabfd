#pragma once
// Logical control points: a control point that sits on a boundary shared by several surfaces (and
// by a curve of the curve model) is stored once per feature but is one point to the user. Edits
// and expression deltas act on logical points so that shared boundaries stay identical, which is
// what keeps the face watertight (docs/ARCHITECTURE.md, convention 7, "crack-free by construction").
//
// Copies are found geometrically: stored points whose Cartesian positions lie within a tolerance
// of each other and whose weights are equal within the same relative tolerance. This works for
// any model a user opens, not only the generic face, whose shared boundaries are bit-identical.

#include "core/model/face_model.h"

#include <span>
#include <vector>

namespace mf {

// One stored control point: of surface feature `feature` at (row, col), or of curve feature
// `feature` at index `col` (row 0).
struct ControlPointRef {
    enum class Kind { Surface, Curve };
    Kind kind = Kind::Surface;
    int feature = 0;
    int row = 0;
    int col = 0;
    friend bool operator==(const ControlPointRef&, const ControlPointRef&) = default;
};

class SharedPoints {
public:
    // tolerance is relative to the bounding-box diagonal of all control points. Either model may be
    // null. Both must be valid (validateSurfaceModel / validateCurveModel).
    static SharedPoints find(const SurfaceModel* surfaces, const CurveModel* curves, double relativeTolerance = 1e-9);

    int logicalCount() const { return firstCopy_.empty() ? 0 : static_cast<int>(firstCopy_.size()) - 1; }
    int storedCount() const { return static_cast<int>(refs_.size()); }
    // The logical point a stored point belongs to, or -1 for a reference outside the models.
    int logicalPoint(const ControlPointRef& ref) const;
    // Every stored copy of a logical point (at least one), surfaces first, in feature order.
    std::span<const ControlPointRef> copies(int logical) const;

private:
    // Stored index of (kind, feature, row, col): surface points first, then curve points.
    std::vector<int> surfaceOffset_, surfaceCols_, curveOffset_;
    std::vector<int> logicalOf_;         // per stored index
    std::vector<ControlPointRef> refs_;  // grouped by logical point
    std::vector<int> firstCopy_;         // logical l's copies are refs_[firstCopy_[l] .. firstCopy_[l + 1])
    int storedIndex(const ControlPointRef& ref) const;
};

}  // namespace mf
