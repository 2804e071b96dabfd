#pragma once
// FaceDocument: the face open in the editor. It holds the surface model (ZSM) and, when there is
// one, the curve model (ZCM), their paths, a pristine copy of both for "reset to generic", the
// logical control points (core/model/shared_points.h) and their mirror images
// (core/edit/mirror.h), and whether anything changed since the last save.
//
// Watertightness: a control point on a boundary shared by several surfaces and by a curve is one
// logical point; the only way to change the models is setCopies / setLogical, which write every
// stored copy of a logical point at once, so shared boundaries stay identical. The logical points
// and mirror map are computed once, from the models as opened, and kept for the document's life
// (an edit may move a point onto another without merging them).
//
// Edits belong in EditHistory (core/edit/edit_history.h), which makes them undoable; this class
// only stores, reports what changed (ChangedRanges) and saves.

#include "core/edit/changed_ranges.h"
#include "core/edit/mirror.h"
#include "core/model/face_model.h"
#include "core/model/shared_points.h"
#include "core/util/result.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace mf {

enum class ModelKind { Surfaces, Curves };

class FaceDocument {
public:
    // Appendix D's "Open face model": PATH is a .zsm or a .zcm (by extension, case-insensitive);
    // the model of the other kind with the same stem beside it (face.zsm <-> face.zcm) is opened
    // too when it exists. An error names the file and line (the readers' messages); a companion
    // that exists but fails to read is an error too, not silently dropped.
    static Result<FaceDocument> open(const std::string& path);
    // From models in memory (tests, a new face); either may be absent, not both. The paths may be
    // empty (save then needs a path). Both models must pass validateSurfaceModel / validateCurveModel.
    static Result<FaceDocument> fromModels(std::optional<SurfaceModel> surfaces, std::optional<CurveModel> curves,
                                           std::string surfacePath = {}, std::string curvePath = {});

    // The current models; null when the document has none of that kind.
    const SurfaceModel* surfaces() const { return surfaces_ ? &*surfaces_ : nullptr; }
    const CurveModel* curves() const { return curves_ ? &*curves_ : nullptr; }
    // The models as opened (or as given to setGenericReference): what "reset to generic" restores.
    const SurfaceModel* genericSurfaces() const { return genericSurfaces_ ? &*genericSurfaces_ : nullptr; }
    const CurveModel* genericCurves() const { return genericCurves_ ? &*genericCurves_ : nullptr; }
    // Replaces the reset reference (e.g. with assets/generic_face.* while editing a personalised
    // face); refused unless the models have the same features and control-net sizes as the open ones.
    Status setGenericReference(std::optional<SurfaceModel> surfaces, std::optional<CurveModel> curves);

    const std::string& surfacePath() const { return surfacePath_; }  // empty when never saved/opened
    const std::string& curvePath() const { return curvePath_; }

    // Logical control points.
    const SharedPoints& sharedPoints() const { return shared_; }
    const MirrorMap& mirrorMap() const { return mirror_; }
    int logicalCount() const { return shared_.logicalCount(); }
    int logicalPoint(const ControlPointRef& ref) const { return shared_.logicalPoint(ref); }  // -1 if none
    std::span<const ControlPointRef> copies(int logical) const { return shared_.copies(logical); }
    // Every logical point with a copy in the feature, ascending (for "reset feature", feature
    // selection and highlighting); empty for a feature the document lacks.
    std::vector<int> logicalPointsOf(ModelKind kind, int feature) const;

    // One stored copy, homogeneous (w x, w y, w z, w) as the models store it. ref must be valid.
    glm::dvec4 stored(const ControlPointRef& ref) const;
    glm::dvec4 genericStored(const ControlPointRef& ref) const;
    // A logical point's value is that of its first copy (all copies agree after any edit).
    glm::dvec4 homogeneousPoint(int logical) const { return stored(copies(logical).front()); }
    glm::dvec3 position(int logical) const;  // Cartesian
    double weight(int logical) const { return homogeneousPoint(logical).w; }
    // Cartesian positions of all logical points, index = logical point (for picking and drawing).
    std::vector<glm::dvec3> logicalPositions() const;
    // Bounding-box diagonal of the control points as opened (the scale for relative tolerances).
    double diagonal() const { return diagonal_; }

    // Every stored copy's value in copies(logical) order: what undo needs to restore bit for bit.
    std::vector<glm::dvec4> copyValues(int logical) const;
    std::vector<glm::dvec4> genericCopyValues(int logical) const;
    // Writes copy k of `logical` with values[k] (values.size() must equal copies(logical).size());
    // records the changed stored points in `changes` and marks the document dirty. Refuses (changing
    // nothing) a value with a non-finite coordinate or a weight that is not finite and > 0.
    Status setCopies(int logical, std::span<const glm::dvec4> values, ChangedRanges& changes);
    // Writes every copy of `logical` with one homogeneous value; same checks.
    Status setLogical(int logical, const glm::dvec4& homogeneousValue, ChangedRanges& changes);

    // Counts the changes of any control point: what is derived from the models (a projection on
    // the identity space, measurements) is stale when it differs.
    unsigned long long revision() const { return revision_; }

    // Unsaved changes: per model and in all. Undoing back to the saved state still counts as a change.
    bool dirty() const { return surfacesDirty_ || curvesDirty_; }
    bool dirty(ModelKind kind) const { return kind == ModelKind::Surfaces ? surfacesDirty_ : curvesDirty_; }
    bool has(ModelKind kind) const { return kind == ModelKind::Surfaces ? surfaces_.has_value() : curves_.has_value(); }

    // Appendix D's "Save surface model" / "Save curve model": writes the model (atomically) to
    // `path`, or to its current path when `path` is empty; on success the path becomes the model's
    // path and its dirty flag clears. On failure (no model of that kind, no path, a write error)
    // nothing changes: the old file, the path and the dirty flag stay as they were.
    Status save(ModelKind kind, const std::string& path = {});
    // Both models to their current paths (those the document has); stops at the first failure.
    Status saveAll();

private:
    FaceDocument() = default;
    glm::dvec4& storedRef(const ControlPointRef& ref);
    void markDirty(ControlPointRef::Kind kind);

    std::optional<SurfaceModel> surfaces_, genericSurfaces_;
    std::optional<CurveModel> curves_, genericCurves_;
    std::string surfacePath_, curvePath_;
    SharedPoints shared_;
    MirrorMap mirror_;
    double diagonal_ = 0.0;
    bool surfacesDirty_ = false, curvesDirty_ = false;
    unsigned long long revision_ = 0;
};

}  // namespace mf
