#pragma once
// The editor's state, which the panels (ui/editor/panels.h) and the viewport show and change:
// the document and its undo history, the selection and the feature selected, the view options,
// the expressions, the viewport, what the panels remember between frames, the status line and
// the figures it shows. Changes beyond it go through EditorCommands.

#include "core/anim/expression_session.h"
#include "core/edit/edit_history.h"
#include "core/edit/face_document.h"
#include "core/edit/selection.h"
#include "ui/editor/shape_panel.h"
#include "ui/editor/view_settings.h"
#include "ui/editor/viewport.h"

#include <cstdint>
#include <string>

namespace mf {

// What the panels remember between frames: dialogs, text fields, choices.
struct PanelState {
    bool showFileDialog = false, showQuitDialog = false, showAbout = false;
    enum class FileAction { Open, SaveSurfaces, SaveCurves } fileAction = FileAction::Open;
    std::string filePath;
    bool discardChanges = false;  // the open dialog's confirmation
    std::string liveLinkPath, captureName = "myExpression";
    int presetIndex = 0;
    float rightColumnBottom = 0;  // where the view options end: the shape panel goes below
};

// The status bar's figures, from the frames drawn.
struct FrameFigures {
    std::string device;
    double frameMs = 0.0;    // the last frame drawn
    uint64_t triangles = 0;  // by the surfaces' draws of the last frame whose statistics came back
    int computeGrid = 0;
};

struct EditorState {
    explicit EditorState(FaceDocument opened) : document(std::move(opened)), history(document) {}
    EditorState(const EditorState&) = delete;  // the history and the script keep pointers in
    EditorState& operator=(const EditorState&) = delete;

    FaceDocument document;
    EditHistory history;
    Selection selection;
    int selectedSurface = -1, selectedCurve = -1;  // the feature selected (-1: none)
    ViewSettings settings;
    ExpressionSession expressions;
    ShapeState shape;
    ViewportController viewport;
    PanelState panels;
    std::string message;
    bool messageIsError = false;
    FrameFigures figures;
};

}  // namespace mf
