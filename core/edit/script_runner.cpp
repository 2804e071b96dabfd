#include "core/edit/script_runner.h"

#include "core/edit/point_drag.h"
#include "core/util/format.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace mf {
namespace {

// A scripted drag reaches its end in this many cursor events, as a mouse would, so that a script
// exercises the drag's many updates and its single undo step.
constexpr int kDragEvents = 4;

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

std::string pointCount(int count) {
    return std::to_string(count) + (count == 1 ? " control point" : " control points");
}

}  // namespace

std::string ScriptRunner::where(const ScriptCommand& command) const {
    return script_.fileName + ":" + std::to_string(command.line) + ": " + std::string(scriptOpName(command.op));
}

Result<ScriptStep> ScriptRunner::execute(const ScriptCommand& command) {
    ScriptStep outcome;
    if (Status s = run(command, outcome); !s) return Error{where(command) + ": " + s.message()};
    return outcome;
}

Result<ScriptStep> ScriptRunner::step() {
    while (next_ < static_cast<int>(script_.commands.size())) {
        Result<ScriptStep> outcome = execute(script_.commands[static_cast<size_t>(next_)]);
        if (!outcome) return outcome;
        ++next_;
        if (outcome->state != ScriptState::Running) return outcome;
    }
    return ScriptStep{ScriptState::Finished, 0};
}

Result<ScriptState> ScriptRunner::runAll() {
    for (;;) {
        Result<ScriptStep> outcome = step();
        if (!outcome) return outcome.error();
        switch (outcome->state) {
            case ScriptState::Running:
                break;
            case ScriptState::WaitFrames:
                if (Status s = view_->renderFrames(outcome->frames); !s) return s.error();
                break;
            case ScriptState::Quit:
                return ScriptState::Quit;
            case ScriptState::Finished:
                return ScriptState::Finished;
        }
    }
}

Status ScriptRunner::run(const ScriptCommand& c, ScriptStep& outcome) {
    FaceDocument& document = history_->document();
    auto report = [&](const ChangedRanges& changes, const std::string& what) {
        if (!changes.empty()) view_->modelChanged(changes);
        view_->log(where(c) + ": " + what);
    };
    auto edited = [&](Result<ChangedRanges> changes, const std::string& what) -> Status {
        if (!changes) return changes.error();
        report(*changes, what + ": changed " + pointCount(changes->pointCount()) + " (stored copies)");
        return {};
    };
    auto needSelection = [&]() -> Status {
        if (selection_->empty()) return Error{"nothing is selected (select control points first)"};
        return {};
    };
    // The pickable logical points and their positions, for picking and box selection.
    std::vector<int> candidates;
    std::vector<glm::dvec3> positions;
    auto gatherCandidates = [&] {
        for (int l = 0; l < document.logicalCount(); ++l)
            if (view_->pickable(l)) candidates.push_back(l), positions.push_back(document.position(l));
    };

    switch (c.op) {
        case ScriptOp::Select:
        case ScriptOp::SelectAdd: {
            Status s =
                c.op == ScriptOp::Select ? selection_->select(document, c.point) : selection_->add(document, c.point);
            if (!s) return s;
            view_->selectionChanged();
            view_->log(where(c) + ": " + describe(c.point) + ", " + std::to_string(selection_->size()) + " selected");
            return {};
        }
        case ScriptOp::SelectPixel: {
            gatherCandidates();
            const ViewTransform view = view_->viewTransform();
            const std::optional<int> picked = pickNearestPoint(view, c.pixel, positions, view_->pickRadius());
            if (!picked)
                return Error{"no control point within " + formatNumber(view_->pickRadius()) + " pixels of (" +
                             formatNumber(c.pixel.x) + ", " + formatNumber(c.pixel.y) + ")"};
            const int logical = candidates[static_cast<size_t>(*picked)];
            if (Status s = c.addToSelection ? selection_->addLogical(document, logical)
                                            : selection_->selectLogical(document, logical);
                !s)
                return s;
            view_->selectionChanged();
            view_->log(where(c) + ": picked " + describe(selection_->active()->ref));
            return {};
        }
        case ScriptOp::SelectBox: {
            gatherCandidates();
            const std::vector<int> inside = pointsInRectangle(view_->viewTransform(), c.pixel, c.pixel2, positions);
            if (!c.addToSelection) selection_->clear();
            for (int k : inside)
                if (Status s = selection_->addLogical(document, candidates[static_cast<size_t>(k)]); !s) return s;
            view_->selectionChanged();
            view_->log(where(c) + ": " + pointCount(static_cast<int>(inside.size())) + " in the box, " +
                       std::to_string(selection_->size()) + " selected");
            return {};
        }
        case ScriptOp::Drag: {
            if (Status s = needSelection(); !s) return s;
            const ViewTransform view = view_->viewTransform();
            const int anchor = selection_->active()->logical;
            const std::optional<ScreenPoint> grabbed = view.project(document.position(anchor));
            if (!grabbed) return Error{"the active control point is behind the camera"};
            const std::vector<int> points = selection_->logicalPoints();
            Result<PointDrag> drag = PointDrag::begin(*history_, points, anchor, view, grabbed->pixel, c.axis);
            if (!drag) return drag.error();
            const int dragged = static_cast<int>(history_->draggedPoints().size());  // with mirror partners
            ChangedRanges all;
            for (int event = 1; event <= kDragEvents; ++event) {
                Result<ChangedRanges> moved = drag->moveTo(grabbed->pixel + c.pixel * (double(event) / kDragEvents));
                if (!moved) {
                    view_->modelChanged(drag->cancel());
                    return moved.error();
                }
                if (!moved->empty()) view_->modelChanged(*moved);
                all.merge(*moved);
            }
            (void)drag->end();
            view_->log(where(c) + ": moved " + pointCount(dragged) + " by (" + formatNumber(drag->displacement().x) +
                       ", " + formatNumber(drag->displacement().y) + ", " + formatNumber(drag->displacement().z) +
                       "), " + pointCount(all.pointCount()) + " stored copies");
            return {};
        }
        case ScriptOp::Move: {
            if (Status s = needSelection(); !s) return s;
            return edited(history_->moveBy(selection_->logicalPoints(), c.vector), "move");
        }
        case ScriptOp::SetWeight: {
            if (Status s = needSelection(); !s) return s;
            return edited(history_->setWeight(selection_->logicalPoints(), c.number), "set-weight");
        }
        case ScriptOp::SetPosition: {
            if (Status s = needSelection(); !s) return s;
            return edited(history_->setPosition(selection_->active()->logical, c.vector), "set-position");
        }
        case ScriptOp::Mirror:
            history_->setMirrorEnabled(c.flag);
            view_->log(where(c) + (c.flag ? ": on" : ": off"));
            return {};
        case ScriptOp::Identity:
        case ScriptOp::Proportion:
        case ScriptOp::RandomFace: {
            ShapeEditor* shape = view_->shapeEditor();
            if (!shape)
                return Error{where(c) + ": " + std::string(scriptOpName(c.op)) +
                             ": this face cannot be shaped (it needs the generic face's nets and the identity units)"};
            if (c.op == ScriptOp::Identity) return edited(shape->setWeight(*history_, c.count, c.number), "identity");
            if (c.op == ScriptOp::RandomFace)
                return edited(shape->randomFace(*history_, static_cast<unsigned long long>(c.count), c.number),
                              "random-face");
            const int m = shape->space().proportions.findMeasurement(c.path);
            if (m < 0) return Error{where(c) + ": proportion: unknown measurement '" + c.path + "'"};
            return edited(shape->changeProportion(*history_, m, c.number, !c.flag), "proportion");
        }
        case ScriptOp::Soft:
        case ScriptOp::SoftRadius:
        case ScriptOp::SoftFalloff:
        case ScriptOp::SoftCrossesCreases: {
            SoftSelection soft = history_->softSelection();
            if (c.op == ScriptOp::Soft) soft.enabled = c.flag;
            if (c.op == ScriptOp::SoftRadius) soft.radius = c.number;
            if (c.op == ScriptOp::SoftFalloff) soft.falloff = *falloffFromName(c.path);
            if (c.op == ScriptOp::SoftCrossesCreases) soft.crossesCreases = c.flag;
            if (Status s = history_->setSoftSelection(soft); !s) return Error{where(c) + ": " + s.message()};
            view_->softSelectionChanged();
            view_->log(where(c) + ": soft selection " + (soft.enabled ? "on" : "off") + ", radius " +
                       formatNumber(soft.radius) + " cm, " + falloffName(soft.falloff) +
                       (soft.crossesCreases ? ", crossing creases" : ""));
            return {};
        }
        case ScriptOp::Undo:
            return edited(history_->undo(), "undo");
        case ScriptOp::Redo:
            return edited(history_->redo(), "redo");
        case ScriptOp::Save: {
            if (c.path.empty()) {
                if (Status s = document.saveAll(); !s) return s;
                view_->log(where(c) + ": saved " + document.surfacePath() + " " + document.curvePath());
                return {};
            }
            const std::string ext = lowerExtension(c.path);
            if (ext != ".zsm" && ext != ".zcm")
                return Error{c.path + ": save a surface model as .zsm or a curve model as .zcm"};
            if (Status s = document.save(ext == ".zsm" ? ModelKind::Surfaces : ModelKind::Curves, c.path); !s) return s;
            view_->log(where(c) + ": saved " + c.path);
            return {};
        }
        case ScriptOp::Screenshot:
            if (Status s = view_->screenshot(c.path); !s) return s;
            view_->log(where(c) + ": " + c.path);
            return {};
        case ScriptOp::View:
            if (Status s = view_->setView(c.view); !s) return s;
            view_->log(where(c) + ": " + std::string(standardViewName(c.view)));
            return {};
        case ScriptOp::Zoom:
            if (Status s = view_->zoom(c.number); !s) return s;
            view_->log(where(c) + ": zoom " + formatNumber(c.number));
            return {};
        case ScriptOp::Resize:
            if (Status s = view_->resize(c.width, c.height); !s) return s;
            view_->log(where(c) + ": " + std::to_string(c.width) + " x " + std::to_string(c.height));
            return {};
        case ScriptOp::WaitFrames:
            outcome = {ScriptState::WaitFrames, c.count};
            return {};
        case ScriptOp::Expression:
            if (Status s = view_->setExpression(c.path, c.number); !s) return s;
            view_->log(where(c) + ": " + c.path + " = " + formatNumber(c.number));
            return {};
        case ScriptOp::Play:
            if (Status s = view_->play(c.path); !s) return s;
            view_->log(where(c) + ": playing" + (c.path.empty() ? std::string() : " " + c.path));
            return {};
        case ScriptOp::Quit:
            outcome = {ScriptState::Quit, 0};
            return {};
    }
    return {};
}

}  // namespace mf
