#include "core/edit/edit_history.h"

#include "core/nurbs/homogeneous.h"
#include "core/util/format.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mf {
namespace {

// How a command's change reaches a point of affectedPoints (the mirror rule of the header).
enum class Role {
    Target,         // as given
    TargetOnPlane,  // mirror on, the point is its own mirror image: x stays put
    Partner,        // mirror on, the image of a target: x negated
};

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string points(size_t count) {
    return std::to_string(count) + (count == 1 ? " point" : " points");
}

glm::dvec3 mirrorDelta(const glm::dvec3& delta, Role role) {
    switch (role) {
        case Role::Target:
            return delta;
        case Role::TargetOnPlane:
            return {0.0, delta.y, delta.z};
        case Role::Partner:
            return {-delta.x, delta.y, delta.z};
    }
    return delta;
}

// A new position for a point playing `role` when its target is set to `position`.
glm::dvec3 mirrorPosition(const glm::dvec3& position, const glm::dvec3& current, Role role) {
    switch (role) {
        case Role::Target:
            return position;
        case Role::TargetOnPlane:
            return {current.x, position.y, position.z};
        case Role::Partner:
            return {-position.x, position.y, position.z};
    }
    return position;
}

bool bitIdentical(const std::vector<glm::dvec4>& a, const std::vector<glm::dvec4>& b) {
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(), [](const glm::dvec4& x, const glm::dvec4& y) {
               return std::memcmp(&x, &y, sizeof(glm::dvec4)) == 0;
           });
}

}  // namespace

std::vector<int> EditHistory::affectedPoints(std::span<const int> targets) const {
    std::vector<int> out;
    for (int t : targets)
        if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
    if (!mirror_) return out;
    const size_t targetCount = out.size();
    for (size_t k = 0; k < targetCount; ++k) {
        const int m = document_->mirrorMap().mirrorOf(out[k]);
        if (m >= 0 && std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
    }
    return out;
}

Status EditHistory::setSoftSelection(const SoftSelection& soft) {
    if (Status s = checkSoftRadius(soft.radius); !s) return s;
    soft_ = soft;
    return {};
}

void EditHistory::setCreases(std::vector<std::pair<int, int>> creases) {
    creases_ = std::move(creases);
    graph_.reset();
}

const SurfaceGraph& EditHistory::graph() const {
    if (!graph_) graph_ = SurfaceGraph::build(*document_, creases_);
    return *graph_;
}

std::vector<EditHistory::Moved> EditHistory::moves(std::span<const int> targets) const {
    const MirrorMap& mirror = document_->mirrorMap();
    std::vector<Moved> out;
    if (!soft_.enabled) {
        for (int l : affectedPoints(targets)) {
            const bool isTarget = std::find(targets.begin(), targets.end(), l) != targets.end();
            const Role role = !isTarget                         ? Role::Partner
                              : mirror_ && mirror.onPlane(l) ? Role::TargetOnPlane
                                                             : Role::Target;
            out.push_back({l, static_cast<int>(role), 1.0});
        }
        return out;
    }
    // Soft: the targets' neighbourhood, then the partners that do not move more on their own.
    std::vector<double> weight(static_cast<size_t>(document_->logicalCount()), 0.0);
    std::vector<int> role(weight.size(), static_cast<int>(Role::Target));
    for (const auto& [l, w] : softWeights(graph(), *document_, targets, soft_)) {
        weight[static_cast<size_t>(l)] = w;
        role[static_cast<size_t>(l)] = static_cast<int>(mirror_ && mirror.onPlane(l) ? Role::TargetOnPlane : Role::Target);
    }
    if (mirror_) {
        const std::vector<double> own = weight;
        for (size_t l = 0; l < own.size(); ++l) {
            const int m = mirror.mirrorOf(static_cast<int>(l));
            if (own[l] == 0 || m < 0 || m == static_cast<int>(l) || own[static_cast<size_t>(m)] >= own[l] ||
                weight[static_cast<size_t>(m)] >= own[l])
                continue;
            weight[static_cast<size_t>(m)] = own[l];
            role[static_cast<size_t>(m)] = static_cast<int>(Role::Partner);
        }
    }
    for (size_t l = 0; l < weight.size(); ++l)
        if (weight[l] > 0) out.push_back({static_cast<int>(l), role[l], weight[l]});
    return out;
}

std::vector<std::pair<int, double>> EditHistory::movedPoints(std::span<const int> targets) const {
    std::vector<std::pair<int, double>> out;
    for (const Moved& m : moves(targets)) out.emplace_back(m.logical, m.weight);
    std::sort(out.begin(), out.end());
    return out;
}

Status EditHistory::checkIdle() const {
    if (drag_.active) return Error{"a drag is in progress: end or cancel it first"};
    return {};
}

Status EditHistory::checkPoints(std::span<const int> logicals) const {
    if (logicals.empty()) return Error{"no control points given"};
    for (int l : logicals)
        if (l < 0 || l >= document_->logicalCount())
            return Error{"no control point " + std::to_string(l) + " (the face has " +
                         std::to_string(document_->logicalCount()) + " logical control points)"};
    return {};
}

Result<ChangedRanges> EditHistory::setPosition(int logical, const glm::dvec3& position) {
    if (soft_.enabled) {  // a move of the one point by the difference, with its neighbourhood
        if (Status s = checkPoints(std::span<const int>(&logical, 1)); !s) return s.error();
        if (!finite(position)) return Error{"position refused: coordinates must be finite"};
        return moveBy(std::span<const int>(&logical, 1), position - document_->position(logical));
    }
    return setPositions(std::span<const int>(&logical, 1), std::span<const glm::dvec3>(&position, 1));
}

Result<ChangedRanges> EditHistory::setPositions(std::span<const int> logicals, std::span<const glm::dvec3> positions) {
    if (Status s = checkIdle(); !s) return s.error();
    if (Status s = checkPoints(logicals); !s) return s.error();
    if (logicals.size() != positions.size())
        return Error{std::to_string(logicals.size()) + " points but " + std::to_string(positions.size()) +
                     " positions"};
    for (const glm::dvec3& p : positions)
        if (!finite(p)) return Error{"position refused: coordinates must be finite"};
    // The last position given for a point wins; a partner follows its target unless it is a target too.
    const std::vector<int> affected = affectedPoints(logicals);
    auto indexOf = [&](int l) {
        return static_cast<size_t>(std::find(affected.begin(), affected.end(), l) - affected.begin());
    };
    auto isTarget = [&](int l) { return std::find(logicals.begin(), logicals.end(), l) != logicals.end(); };
    std::vector<glm::dvec4> values(affected.size());
    for (size_t k = 0; k < logicals.size(); ++k) {
        const int l = logicals[k];
        const Role role = mirror_ && document_->mirrorMap().onPlane(l) ? Role::TargetOnPlane : Role::Target;
        const glm::dvec4 current = document_->homogeneousPoint(l);
        values[indexOf(l)] = homogeneous(mirrorPosition(positions[k], cartesian(current), role), current.w);
        const int m = mirror_ ? document_->mirrorMap().mirrorOf(l) : -1;
        if (m < 0 || m == l || isTarget(m)) continue;
        const glm::dvec4 mirrorCurrent = document_->homogeneousPoint(m);
        values[indexOf(m)] =
            homogeneous(mirrorPosition(positions[k], cartesian(mirrorCurrent), Role::Partner), mirrorCurrent.w);
    }
    return commit("set position of " + points(affected.size()), affected, values);
}

Result<ChangedRanges> EditHistory::moveBy(std::span<const int> logicals, const glm::dvec3& delta) {
    if (Status s = checkIdle(); !s) return s.error();
    if (Status s = checkPoints(logicals); !s) return s.error();
    if (!finite(delta)) return Error{"move refused: the displacement must be finite"};
    std::vector<int> affected;
    std::vector<glm::dvec4> values;
    for (const Moved& m : moves(logicals)) {
        const glm::dvec4 current = document_->homogeneousPoint(m.logical);
        affected.push_back(m.logical);
        values.push_back(
            homogeneous(cartesian(current) + m.weight * mirrorDelta(delta, static_cast<Role>(m.role)), current.w));
    }
    return commit("move " + points(affected.size()), affected, values);
}

Result<ChangedRanges> EditHistory::setWeight(std::span<const int> logicals, double weight) {
    if (Status s = checkIdle(); !s) return s.error();
    if (!std::isfinite(weight) || !(weight > 0.0))
        return Error{"weight " + formatNumber(weight) + " refused: weights must be finite and > 0"};
    if (Status s = checkPoints(logicals); !s) return s.error();
    const std::vector<int> affected = affectedPoints(logicals);
    std::vector<glm::dvec4> values;
    for (int l : affected) values.push_back(homogeneous(document_->position(l), weight));
    return commit("set weight of " + points(affected.size()), affected, values);
}

Result<ChangedRanges> EditHistory::resetToGeneric(std::span<const int> logicals) {
    if (Status s = checkIdle(); !s) return s.error();
    if (Status s = checkPoints(logicals); !s) return s.error();
    std::vector<PointChange> changes;
    for (int l : affectedPoints(logicals))
        changes.push_back({l, document_->copyValues(l), document_->genericCopyValues(l)});
    return commitCopies("reset " + points(changes.size()) + " to generic", std::move(changes));
}

Result<ChangedRanges> EditHistory::resetFeatureToGeneric(ModelKind kind, int feature) {
    const std::vector<int> logicals = document_->logicalPointsOf(kind, feature);
    if (logicals.empty())
        return Error{std::string("the document has no ") + (kind == ModelKind::Surfaces ? "surface " : "curve ") +
                     std::to_string(feature)};
    return resetToGeneric(logicals);
}

Result<ChangedRanges> EditHistory::resetAllToGeneric() {
    std::vector<int> all(static_cast<size_t>(document_->logicalCount()));
    for (int l = 0; l < document_->logicalCount(); ++l) all[static_cast<size_t>(l)] = l;
    return resetToGeneric(all);
}

Result<ChangedRanges> EditHistory::commit(std::string description, const std::vector<int>& points,
                                          const std::vector<glm::dvec4>& values) {
    std::vector<PointChange> changes;
    for (size_t k = 0; k < points.size(); ++k)
        changes.push_back({points[k], document_->copyValues(points[k]),
                           std::vector<glm::dvec4>(document_->copies(points[k]).size(), values[k])});
    return commitCopies(std::move(description), std::move(changes));
}

Result<ChangedRanges> EditHistory::commitCopies(std::string description, std::vector<PointChange> changes) {
    // Check every value before writing any, so that a refused command changes nothing.
    for (const PointChange& c : changes)
        for (const glm::dvec4& v : c.after)
            if (!finite(glm::dvec3(v)) || !std::isfinite(v.w) || !(v.w > 0.0))
                return Error{"control point " + std::to_string(c.logical) +
                             " would get a non-finite coordinate or weight: refused"};
    std::erase_if(changes, [](const PointChange& c) { return bitIdentical(c.before, c.after); });
    ChangedRanges ranges;
    if (changes.empty()) return ranges;  // nothing changes: no undo step
    for (const PointChange& c : changes)
        if (Status s = document_->setCopies(c.logical, c.after, ranges); !s) return s.error();
    push({std::move(description), std::move(changes)});
    return ranges;
}

void EditHistory::push(Step step) {
    undo_.push_back(std::move(step));
    redo_.clear();
    if (undo_.size() > maxSteps_)
        undo_.erase(undo_.begin(), undo_.begin() + static_cast<long>(undo_.size() - maxSteps_));
}

void EditHistory::setMaxSteps(std::size_t steps) {
    maxSteps_ = std::max<std::size_t>(steps, 1);
    if (undo_.size() > maxSteps_)
        undo_.erase(undo_.begin(), undo_.begin() + static_cast<long>(undo_.size() - maxSteps_));
}

Status EditHistory::beginDrag(std::span<const int> logicals) {
    if (Status s = checkIdle(); !s) return s;
    if (Status s = checkPoints(logicals); !s) return s;
    Drag drag;
    drag.targets.assign(logicals.begin(), logicals.end());
    for (const Moved& m : moves(logicals)) {
        drag.points.push_back(m.logical);
        drag.mirrored.push_back(m.role);
        drag.weights.push_back(m.weight);
        drag.start.push_back(document_->copyValues(m.logical));
        drag.startValue.push_back(document_->homogeneousPoint(m.logical));
    }
    drag.description = "drag " + points(drag.points.size());
    drag.active = true;
    drag_ = std::move(drag);
    return {};
}

Result<ChangedRanges> EditHistory::applyDrag() {
    // From the start values every time, so that many updates do not accumulate rounding.
    std::vector<glm::dvec4> values;
    for (size_t k = 0; k < drag_.points.size(); ++k) {
        const glm::dvec4& start = drag_.startValue[k];
        const glm::dvec3 delta =
            drag_.weights[k] * mirrorDelta(drag_.displacement, static_cast<Role>(drag_.mirrored[k]));
        const double weight = drag_.weight > 0.0 && drag_.weights[k] == 1.0 ? drag_.weight : start.w;
        values.push_back(homogeneous(cartesian(start) + delta, weight));
    }
    for (const glm::dvec4& v : values)
        if (!finite(glm::dvec3(v))) return Error{"drag refused: the displacement makes a coordinate non-finite"};
    ChangedRanges ranges;
    for (size_t k = 0; k < drag_.points.size(); ++k)
        if (Status s = document_->setLogical(drag_.points[k], values[k], ranges); !s) return s.error();
    return ranges;
}

Result<ChangedRanges> EditHistory::updateDrag(const glm::dvec3& totalDisplacement) {
    if (!drag_.active || drag_.positions) return Error{"no drag in progress"};
    if (!finite(totalDisplacement)) return Error{"drag refused: the displacement must be finite"};
    const glm::dvec3 previous = drag_.displacement;
    drag_.displacement = totalDisplacement;
    Result<ChangedRanges> applied = applyDrag();
    if (!applied) drag_.displacement = previous;
    return applied;
}

Result<ChangedRanges> EditHistory::setDragRadius(double radius) {
    SoftSelection soft = soft_;
    soft.radius = radius;
    if (Status s = setSoftSelection(soft); !s) return s.error();
    if (!drag_.active || drag_.positions || !soft_.enabled) return ChangedRanges{};
    // Back to the start, the neighbourhood of the new radius, then the drag so far again.
    ChangedRanges ranges;
    for (size_t k = 0; k < drag_.points.size(); ++k)
        if (Status s = document_->setCopies(drag_.points[k], drag_.start[k], ranges); !s) return s.error();
    Drag drag;
    drag.active = true;
    drag.targets = drag_.targets;
    drag.displacement = drag_.displacement;
    drag.weight = drag_.weight;
    for (const Moved& m : moves(drag.targets)) {
        drag.points.push_back(m.logical);
        drag.mirrored.push_back(m.role);
        drag.weights.push_back(m.weight);
        drag.start.push_back(document_->copyValues(m.logical));
        drag.startValue.push_back(document_->homogeneousPoint(m.logical));
    }
    drag.description = "drag " + points(drag.points.size());
    drag_ = std::move(drag);
    auto applied = applyDrag();
    if (!applied) return applied;
    ranges.merge(*applied);
    return ranges;
}

Status EditHistory::beginPositionDrag(std::span<const int> logicals) {
    if (Status s = checkIdle(); !s) return s;
    if (Status s = checkPoints(logicals); !s) return s;
    Drag drag;
    drag.positions = true;
    for (int l : logicals) {
        drag.points.push_back(l);
        drag.mirrored.push_back(static_cast<int>(Role::Target));
        drag.weights.push_back(1.0);
        drag.start.push_back(document_->copyValues(l));
        drag.startValue.push_back(document_->homogeneousPoint(l));
    }
    drag.description = "shape " + points(drag.points.size());
    drag.active = true;
    drag_ = std::move(drag);
    return {};
}

Result<ChangedRanges> EditHistory::updateDragPositions(std::span<const glm::dvec3> positions) {
    if (!drag_.active || !drag_.positions) return Error{"no position drag in progress"};
    if (positions.size() != drag_.points.size())
        return Error{std::to_string(positions.size()) + " positions for " + points(drag_.points.size())};
    for (const glm::dvec3& p : positions)
        if (!finite(p)) return Error{"position refused: coordinates must be finite"};
    ChangedRanges ranges;
    for (size_t k = 0; k < drag_.points.size(); ++k)
        if (Status s = document_->setLogical(drag_.points[k], homogeneous(positions[k], drag_.startValue[k].w), ranges);
            !s)
            return s.error();
    return ranges;
}

Result<ChangedRanges> EditHistory::updateDragWeight(double weight) {
    if (!drag_.active || drag_.positions) return Error{"no drag in progress"};
    if (!std::isfinite(weight) || !(weight > 0.0))
        return Error{"weight " + formatNumber(weight) + " refused: weights must be finite and > 0"};
    drag_.weight = weight;
    return applyDrag();
}

ChangedRanges EditHistory::endDrag() {
    if (!drag_.active) return {};
    std::vector<PointChange> changes;
    for (size_t k = 0; k < drag_.points.size(); ++k) {
        PointChange c{drag_.points[k], drag_.start[k], document_->copyValues(drag_.points[k])};
        if (!bitIdentical(c.before, c.after)) changes.push_back(std::move(c));
    }
    if (!changes.empty()) push({drag_.description, std::move(changes)});
    drag_ = Drag{};
    return {};
}

ChangedRanges EditHistory::cancelDrag() {
    ChangedRanges ranges;
    if (!drag_.active) return ranges;
    for (size_t k = 0; k < drag_.points.size(); ++k)
        (void)document_->setCopies(drag_.points[k], drag_.start[k], ranges);
    drag_ = Drag{};
    return ranges;
}

Result<ChangedRanges> EditHistory::undo() {
    if (Status s = checkIdle(); !s) return s.error();
    if (undo_.empty()) return Error{"nothing to undo"};
    Step step = std::move(undo_.back());
    undo_.pop_back();
    ChangedRanges ranges;
    for (auto c = step.changes.rbegin(); c != step.changes.rend(); ++c)
        (void)document_->setCopies(c->logical, c->before, ranges);  // values that were valid before
    redo_.push_back(std::move(step));
    return ranges;
}

Result<ChangedRanges> EditHistory::redo() {
    if (Status s = checkIdle(); !s) return s.error();
    if (redo_.empty()) return Error{"nothing to redo"};
    Step step = std::move(redo_.back());
    redo_.pop_back();
    ChangedRanges ranges;
    for (const PointChange& c : step.changes) (void)document_->setCopies(c.logical, c.after, ranges);
    undo_.push_back(std::move(step));
    return ranges;
}

void EditHistory::clear() {
    if (drag_.active) return;
    undo_.clear();
    redo_.clear();
}

}  // namespace mf
