#include "core/edit/shape_editor.h"

namespace mf {
namespace {

std::vector<int> allPoints(const FaceDocument& document) {
    std::vector<int> points(static_cast<size_t>(document.logicalCount()));
    for (size_t p = 0; p < points.size(); ++p) points[p] = static_cast<int>(p);
    return points;
}

}  // namespace

Result<ShapeEditor> ShapeEditor::create(const ShapeSpace& space, const FaceDocument& document) {
    if (!document.surfaces()) return Error{"the document has no surface model to shape"};
    auto displacer = IdentityDisplacer::create(document, space.identity.units());
    if (!displacer) return displacer.error();
    return ShapeEditor(space, std::move(*displacer));
}

const IdentitySpace::Projection& ShapeEditor::projection(const FaceDocument& document) {
    if (projected_ != document.revision()) {
        if (auto p = space_->identity.project(*document.surfaces())) projection_ = std::move(*p);
        projected_ = document.revision();
    }
    return projection_;
}

FaceProportions ShapeEditor::measure(const FaceDocument& document) const {
    return measureFace(*space_, *document.surfaces());
}

std::vector<glm::dvec3> ShapeEditor::shaped(const std::vector<glm::dvec3>& start, std::span<const double> from,
                                            std::span<const double> to) const {
    std::vector<double> change(to.size());
    for (size_t i = 0; i < to.size(); ++i) change[i] = to[i] - (i < from.size() ? from[i] : 0.0);
    std::vector<glm::dvec3> out = displacer_.displacements(change);
    for (size_t p = 0; p < out.size(); ++p) out[p] += start[p];
    return out;
}

Result<std::vector<double>> ShapeEditor::proportionWeights(std::span<const glm::dvec3> landmarks,
                                                           std::span<const double> weights, int measurement,
                                                           double deltaCm, bool hold) const {
    const std::vector<Measurement>& all = space_->proportions.measurements;
    if (measurement < 0 || static_cast<size_t>(measurement) >= all.size())
        return Error{"no measurement " + std::to_string(measurement)};
    return space_->identity.changeMeasurement(landmarks, weights, all[static_cast<size_t>(measurement)], deltaCm,
                                              hold ? std::span<const Measurement>(all) : std::span<const Measurement>());
}

Result<ChangedRanges> ShapeEditor::setWeights(EditHistory& history, std::span<const double> weights) {
    const FaceDocument& document = history.document();
    if (weights.size() != static_cast<size_t>(space_->identity.modes()))
        return Error{std::to_string(weights.size()) + " identity weights for " +
                     std::to_string(space_->identity.modes()) + " modes"};
    // A position drag of one update: every point set as computed (mirror editing and soft selection
    // are for moves of selections), one undo step.
    const std::vector<double> from = projection(document).weights;
    const std::vector<glm::dvec3> positions = shaped(document.logicalPositions(), from, weights);
    if (Status s = history.beginPositionDrag(allPoints(document)); !s) return s.error();
    auto changes = history.updateDragPositions(positions);
    if (!changes) {
        history.cancelDrag();
        return changes;
    }
    history.endDrag();
    projection_.weights.assign(weights.begin(), weights.end());  // known: no need to project again
    projected_ = document.revision();
    return changes;
}

Result<ChangedRanges> ShapeEditor::setWeight(EditHistory& history, int mode, double weight) {
    if (mode < 0 || mode >= space_->identity.modes())
        return Error{"identity mode " + std::to_string(mode) + " is outside 0.." +
                     std::to_string(space_->identity.modes() - 1)};
    std::vector<double> weights = projection(history.document()).weights;
    weights[static_cast<size_t>(mode)] = weight;
    return setWeights(history, weights);
}

Result<ChangedRanges> ShapeEditor::changeProportion(EditHistory& history, int measurement, double deltaCm, bool hold) {
    const FaceDocument& document = history.document();
    auto weights = proportionWeights(measure(document).landmarks, projection(document).weights, measurement, deltaCm, hold);
    if (!weights) return weights.error();
    return setWeights(history, *weights);
}

Result<ChangedRanges> ShapeEditor::randomFace(EditHistory& history, unsigned long long seed, double sigma) {
    return setWeights(history, randomIdentityWeights(seed, sigma, space_->identity.modes()));
}

Status ShapeEditor::beginDrag(EditHistory& history) {
    const FaceDocument& document = history.document();
    if (Status s = history.beginPositionDrag(allPoints(document)); !s) return s;
    drag_ = Drag{projection(document).weights, measure(document).landmarks, document.logicalPositions()};
    return {};
}

Result<ChangedRanges> ShapeEditor::dragWeights(EditHistory& history, std::span<const double> weights) {
    if (!drag_) return Error{"no shape drag in progress"};
    auto changes = history.updateDragPositions(shaped(drag_->positions, drag_->weights, weights));
    if (!changes) return changes;
    projection_.weights.assign(weights.begin(), weights.end());
    projected_ = history.document().revision();
    return changes;
}

Result<ChangedRanges> ShapeEditor::dragProportion(EditHistory& history, int measurement, double deltaCm, bool hold) {
    if (!drag_) return Error{"no shape drag in progress"};
    auto weights = proportionWeights(drag_->landmarks, drag_->weights, measurement, deltaCm, hold);
    if (!weights) return weights.error();
    return dragWeights(history, *weights);
}

ChangedRanges ShapeEditor::endDrag(EditHistory& history) {
    drag_.reset();
    return history.endDrag();
}

}  // namespace mf
