#pragma once
// Runs an edit script (core/edit/edit_script.h) against a FaceDocument, its EditHistory and a
// Selection. What needs a window (the camera, screenshots, the window size, rendering frames) goes
// through ScriptView, which the editor implements on its window and tests implement with a fixed
// camera and no window, so a whole script runs headless. Picking (select-pixel, select-box) and
// drags use the same functions as the mouse (pickNearestPoint, pointsInRectangle, PointDrag),
// with the view's camera, so a script drives the mouse's code path.
//
// The editor calls step() from its frame loop: each call runs commands until one asks for frames
// to be rendered (wait-frames), quits, fails or the script ends. runAll() does the same in a loop,
// calling ScriptView::renderFrames for wait-frames. A failing command stops the script with
// "FILE:LINE: command: what went wrong".

#include "core/edit/changed_ranges.h"
#include "core/edit/edit_history.h"
#include "core/edit/shape_editor.h"
#include "core/edit/edit_script.h"
#include "core/edit/face_document.h"
#include "core/edit/selection.h"
#include "core/edit/view_math.h"
#include "core/util/result.h"

#include <string>
#include <utility>

namespace mf {

class ScriptView {
public:
    virtual ~ScriptView() = default;
    // The camera now (projection * view, Vulkan clip space) and the viewport in window pixels.
    virtual ViewTransform viewTransform() const = 0;
    virtual Status setView(StandardView view) = 0;
    // factor > 1 moves the camera closer; views without a camera refuse.
    virtual Status zoom(double /*factor*/) { return Error{"this view cannot zoom"}; }
    virtual Status resize(int width, int height) = 0;
    // Renders the current state and writes it to `path` (PNG).
    virtual Status screenshot(const std::string& path) = 0;
    // Renders `count` frames (wait-frames); the editor's step() loop does it itself instead.
    virtual Status renderFrames(int /*count*/) { return {}; }
    // Expressions: a unit's weight, and playback of the timeline (after importing a Live
    // Link CSV when `path` is not empty). Views without expressions refuse.
    virtual Status setExpression(const std::string& /*name*/, double /*weight*/) {
        return Error{"this view has no expressions"};
    }
    virtual Status play(const std::string& /*path*/) { return Error{"this view has no expressions"}; }
    // Pixel radius for select-pixel (the editor's pick radius).
    virtual double pickRadius() const { return 8.0; }
    // Whether a logical point can be picked (e.g. drawn and not hidden); all by default.
    virtual bool pickable(int /*logical*/) const { return true; }
    // After every change of the models: upload these ranges (the same path as a mouse edit).
    virtual void modelChanged(const ChangedRanges& /*changes*/) {}
    virtual void selectionChanged() {}
    // The soft selection's settings changed (the view may show its radius).
    virtual void softSelectionChanged() {}
    // What shapes the face through the identity space (identity, proportion, random-face); none:
    // those commands fail.
    virtual ShapeEditor* shapeEditor() { return nullptr; }
    // One line per executed command, e.g. "script.txt:3: drag 20 0: moved 3 control points".
    virtual void log(const std::string& /*line*/) {}
};

enum class ScriptState { Running, WaitFrames, Quit, Finished };

struct ScriptStep {
    ScriptState state = ScriptState::Running;
    int frames = 0;  // for WaitFrames
};

class ScriptRunner {
public:
    ScriptRunner(EditScript script, EditHistory& history, Selection& selection, ScriptView& view)
        : script_(std::move(script)), history_(&history), selection_(&selection), view_(&view) {}

    // Runs commands until one of: wait-frames (WaitFrames with its count), quit (Quit), the end
    // (Finished), or an error (returned; the script then stays at the failed command).
    Result<ScriptStep> step();
    // Runs to the end or quit; wait-frames calls view.renderFrames.
    Result<ScriptState> runAll();
    // Runs one command.
    Result<ScriptStep> execute(const ScriptCommand& command);

    int nextCommand() const { return next_; }  // index into script().commands
    const EditScript& script() const { return script_; }

private:
    Status run(const ScriptCommand& command, ScriptStep& outcome);
    std::string where(const ScriptCommand& command) const;

    EditScript script_;
    EditHistory* history_;
    Selection* selection_;
    ScriptView* view_;
    int next_ = 0;
};

}  // namespace mf
