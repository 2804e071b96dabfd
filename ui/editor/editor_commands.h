#pragma once
// What the panels and the viewport ask of the editor beyond the state they show and change
// (ui/editor/editor_state.h): every edit's changed control points (uploaded to the scene at once),
// undo and redo, files, leaving, the expression actions that touch the document or the GPU, the
// depth pick, and the status line.

#include "core/edit/changed_ranges.h"
#include "core/edit/face_document.h"
#include "core/util/result.h"

#include <glm/vec2.hpp>

#include <string>

namespace mf {

class EditorCommands {
public:
    virtual ~EditorCommands() = default;

    // After every change of the document's control points, with the ranges that changed.
    virtual void changed(const ChangedRanges& changes) = 0;
    virtual void undo() = 0;
    virtual void redo() = 0;
    virtual void open(const std::string& path) = 0;
    // To `path`, or to the model's own path when empty.
    virtual void save(ModelKind kind, const std::string& path) = 0;
    // As the window's close button: asks first when there are unsaved changes.
    virtual void requestExit() = 0;
    virtual void quit() = 0;

    // The face's edits since the generic face as a new expression unit (the face goes back to
    // neutral and shows the unit at weight 1).
    virtual void captureExpression(const std::string& name) = 0;
    virtual void importLiveLink(const std::string& path) = 0;
    virtual void saveExpressions() = 0;

    // Selects the surface under this pixel, from the depth of the frame being drawn (eq. 6.3).
    virtual void pickSurface(const glm::dvec2& pixel) = 0;
    virtual void message(std::string text, bool error = false) = 0;
};

// An edit command's outcome: its changes to the editor, or its error to the status line.
inline void report(EditorCommands& commands, const Result<ChangedRanges>& outcome) {
    if (outcome)
        commands.changed(*outcome);
    else
        commands.message(outcome.error().message, true);
}

}  // namespace mf
