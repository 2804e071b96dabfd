#pragma once
// Shaping a document's face through the identity space (core/edit/shape_space.h), as the editor's
// Shape panel, edit scripts and `mimicface shape` do: identity weights set, proportions changed at
// the least prior cost, random faces, each one undo step of EditHistory; a slider's drag is one step
// for the whole drag (a position drag). Edits outside the identity space are kept: every change
// moves the face by the units' deltas of the weights' change.

#include "core/edit/edit_history.h"
#include "core/edit/identity_edit.h"
#include "core/edit/shape_space.h"

#include <optional>
#include <vector>

namespace mf {

class ShapeEditor {
public:
    // `space` must outlive the editor; the document's nets must fit its identity units.
    static Result<ShapeEditor> create(const ShapeSpace& space, const FaceDocument& document);

    const ShapeSpace& space() const { return *space_; }
    // The document's identity weights (its projection on the space) and what lies outside it,
    // projected again when the document changed.
    const IdentitySpace::Projection& projection(const FaceDocument& document);
    // The document's measurements and ratios now.
    FaceProportions measure(const FaceDocument& document) const;

    Result<ChangedRanges> setWeights(EditHistory& history, std::span<const double> weights);
    Result<ChangedRanges> setWeight(EditHistory& history, int mode, double weight);
    // held: the file's other measurements stay; else they follow as the space correlates them.
    Result<ChangedRanges> changeProportion(EditHistory& history, int measurement, double deltaCm, bool hold);
    Result<ChangedRanges> randomFace(EditHistory& history, unsigned long long seed, double sigma);

    // A slider's drag: begin, then the weights (or a proportion's change since begin) on every move.
    Status beginDrag(EditHistory& history);
    bool dragging() const { return drag_.has_value(); }
    Result<ChangedRanges> dragWeights(EditHistory& history, std::span<const double> weights);
    Result<ChangedRanges> dragProportion(EditHistory& history, int measurement, double deltaCm, bool hold);
    ChangedRanges endDrag(EditHistory& history);
    const std::vector<double>& dragStartWeights() const { return drag_->weights; }

private:
    ShapeEditor(const ShapeSpace& space, IdentityDisplacer displacer)
        : space_(&space), displacer_(std::move(displacer)) {}
    // The weights that change `measurement` by deltaCm from the face with `weights` and `landmarks`.
    Result<std::vector<double>> proportionWeights(std::span<const glm::dvec3> landmarks, std::span<const double> weights,
                                                  int measurement, double deltaCm, bool hold) const;
    // Every logical point's position for weights `to`, from `start` positions at weights `from`.
    std::vector<glm::dvec3> shaped(const std::vector<glm::dvec3>& start, std::span<const double> from,
                                   std::span<const double> to) const;

    const ShapeSpace* space_;
    IdentityDisplacer displacer_;
    IdentitySpace::Projection projection_;
    unsigned long long projected_ = ~0ull;  // the document revision projection_ is of
    struct Drag {
        std::vector<double> weights;
        std::vector<glm::dvec3> landmarks, positions;
    };
    std::optional<Drag> drag_;
};

}  // namespace mf
