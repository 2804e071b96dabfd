#pragma once
// Edit commands with undo and redo on a FaceDocument: set position, move by a delta, set weight,
// reset to generic, each on one or many logical points, and drags (begin, many updates, end) that
// become ONE undo step. Every command records the before- and after-values of every stored copy it
// touches, so undo and redo restore them bit for bit (nothing is computed back by subtracting a
// delta). A new command clears redo. Every call reports the changed control points (ChangedRanges)
// so that the renderer uploads only those.
//
// Mirror editing (core/edit/mirror.h): when on, each command also acts on the mirror partner of
// each target point, with x negated (a delta (dx, dy, dz) becomes (-dx, dy, dz), a position
// (x, y, z) becomes (-x, y, z)); for a point on the symmetry plane only the y/z part applies and
// its x stays put. A partner that is itself a target is moved once, as a target. Points without a
// partner move alone. Weights and resets apply to the partner unchanged.
//
// Soft selection (core/edit/soft_selection.h): when on, a move of targets (moveBy, a drag, a
// setPosition of one point) also moves every point within the radius over the face by the falloff
// of its distance to the nearest target; with mirror on, each moved point's partner gets the
// mirrored move with the same weight unless it moves more on its own. Still one undo step.
//
// Commands refuse, changing nothing, a non-finite position or delta, a weight that is not finite
// and > 0, an unknown logical point, and any command while a drag is in progress.

#include "core/edit/changed_ranges.h"
#include "core/edit/face_document.h"
#include "core/edit/soft_selection.h"
#include "core/util/result.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace mf {

class EditHistory {
public:
    // Edits `document`, which must stay where it is while this history lives (it keeps a pointer).
    explicit EditHistory(FaceDocument& document) : document_(&document) {}

    FaceDocument& document() { return *document_; }
    const FaceDocument& document() const { return *document_; }

    void setMirrorEnabled(bool enabled) { mirror_ = enabled; }
    bool mirrorEnabled() const { return mirror_; }
    // Refuses a radius that is not finite and > 0 (nothing changes).
    Status setSoftSelection(const SoftSelection& soft);
    const SoftSelection& softSelection() const { return soft_; }
    // The surface pairs whose seams are creases the falloff stops at (e.g. the mouth line).
    void setCreases(std::vector<std::pair<int, int>> creases);
    // The points a move of `targets` acts on, with their weights (1: fully; soft selection off:
    // the targets and mirror partners, all 1), ascending by point.
    std::vector<std::pair<int, double>> movedPoints(std::span<const int> targets) const;
    // The points a command on `targets` acts on: the targets (deduplicated, in order), then with
    // mirror on the partners that are not targets themselves.
    std::vector<int> affectedPoints(std::span<const int> targets) const;

    Result<ChangedRanges> setPosition(int logical, const glm::dvec3& position);
    // positions[k] for logicals[k]; the sizes must match.
    Result<ChangedRanges> setPositions(std::span<const int> logicals, std::span<const glm::dvec3> positions);
    Result<ChangedRanges> moveBy(std::span<const int> logicals, const glm::dvec3& delta);
    // Keeps each point's Cartesian position; refuses NaN, infinities and weights <= 0 with
    // "weight W refused: weights must be finite and > 0".
    Result<ChangedRanges> setWeight(std::span<const int> logicals, double weight);
    // Back to the document's generic reference (FaceDocument::genericStored), copy for copy.
    Result<ChangedRanges> resetToGeneric(std::span<const int> logicals);
    Result<ChangedRanges> resetFeatureToGeneric(ModelKind kind, int feature);
    Result<ChangedRanges> resetAllToGeneric();

    // A drag: beginDrag stores the points' values; each update sets every point to its value at
    // the start plus the total displacement since the start (mirrored as above) and, after
    // updateDragWeight, that weight; endDrag records it as one undo step (none if nothing changed);
    // cancelDrag restores the start values. beginDrag refuses an empty or unknown point set.
    Status beginDrag(std::span<const int> logicals);
    Result<ChangedRanges> updateDrag(const glm::dvec3& totalDisplacement);
    Result<ChangedRanges> updateDragWeight(double weight);
    // A soft drag's new radius: the neighbourhood found again from the targets as they were at the
    // start, and moved by the drag so far (the wheel during a drag). Without soft selection, a drag's
    // radius only changes the setting.
    Result<ChangedRanges> setDragRadius(double radius);
    // A drag that sets `logicals` to positions (a shape slider): begin records them exactly (no soft
    // selection, no mirror partners), each update gives every one its new position, and endDrag
    // makes it one undo step.
    Status beginPositionDrag(std::span<const int> logicals);
    Result<ChangedRanges> updateDragPositions(std::span<const glm::dvec3> positions);
    ChangedRanges endDrag();
    ChangedRanges cancelDrag();
    bool dragging() const { return drag_.active; }
    // The points the drag moves (targets and, with mirror on, partners), empty when not dragging.
    const std::vector<int>& draggedPoints() const { return drag_.points; }

    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    std::size_t undoDepth() const { return undo_.size(); }
    std::size_t redoDepth() const { return redo_.size(); }
    // For menu items: "move 3 points", "set weight of 1 point", ... (empty when nothing to do).
    std::string undoDescription() const { return undo_.empty() ? std::string() : undo_.back().description; }
    std::string redoDescription() const { return redo_.empty() ? std::string() : redo_.back().description; }
    // "nothing to undo" / "nothing to redo" / a drag is in progress: an error, nothing changes.
    Result<ChangedRanges> undo();
    Result<ChangedRanges> redo();
    // Forgets every step (e.g. after opening another document). Not allowed while dragging.
    void clear();
    // The oldest steps are dropped beyond this many (default 1000).
    void setMaxSteps(std::size_t steps);

private:
    struct PointChange {
        int logical = -1;
        std::vector<glm::dvec4> before, after;  // per copy, FaceDocument::copies order
    };
    struct Step {
        std::string description;
        std::vector<PointChange> changes;
    };
    struct Drag {
        bool active = false;
        std::vector<int> targets;   // as given to beginDrag
        bool positions = false;     // a position drag: each point set, not moved
        std::vector<int> points;    // targets then mirror partners (and, soft, their neighbourhood)
        std::vector<int> mirrored;  // per point: its Role (edit_history.cpp)
        std::vector<double> weights;  // per point: how much of the displacement it takes
        std::vector<std::vector<glm::dvec4>> start;  // per point, per copy
        std::vector<glm::dvec4> startValue;          // per point: its logical value at the start
        glm::dvec3 displacement{0.0};
        double weight = 0.0;  // 0: unchanged
        std::string description;
    };

    // A point a move acts on: its role under mirror editing and its share of the move.
    struct Moved {
        int logical = 0;
        int role = 0;  // Role (edit_history.cpp)
        double weight = 1.0;
    };
    std::vector<Moved> moves(std::span<const int> targets) const;
    const SurfaceGraph& graph() const;

    Status checkIdle() const;
    Status checkPoints(std::span<const int> logicals) const;
    // Applies new logical values (one per point) as one step.
    Result<ChangedRanges> commit(std::string description, const std::vector<int>& points,
                                 const std::vector<glm::dvec4>& values);
    Result<ChangedRanges> commitCopies(std::string description, std::vector<PointChange> changes);
    Result<ChangedRanges> applyDrag();
    void push(Step step);

    FaceDocument* document_;
    bool mirror_ = false;
    SoftSelection soft_;
    std::vector<std::pair<int, int>> creases_;
    mutable std::optional<SurfaceGraph> graph_;  // built at the first soft move
    std::vector<Step> undo_, redo_;
    std::size_t maxSteps_ = 1000;
    Drag drag_;
};

}  // namespace mf
