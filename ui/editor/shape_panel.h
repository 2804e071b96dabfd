#pragma once
// The editor's Shape panel: the face moved through the ICT identity space (core/edit/shape_editor.h)
// with identity sliders, proportion sliders in cm (changed at the least prior cost, the other
// measurements held or following), a random face and a reset, and the live readouts: every
// measurement, the aesthetic ratios beside their canons, and how plausible the face is (the
// Mahalanobis distance of its identity weights, what lies outside the space). A slider drag is one
// undo step.

#include "core/edit/shape_editor.h"
#include "ui/editor/editor_commands.h"

#include <optional>
#include <string>

namespace mf {

struct EditorState;

struct ShapeState {
    std::optional<ShapeSpace> space;    // from the assets, once
    std::optional<ShapeEditor> editor;  // for the open document
    std::string unavailable;            // why the panel cannot shape this face
    double dragStart = 0;               // the value of the slider being dragged when it started
    bool holdOthers = true, allModes = false;
    int seed = 1;
    float sigma = 1.0f;
};

// Loads the identity space (once) and readies it for the document just opened.
void openShape(EditorState& state, const std::string& assetsDir);
void drawShapePanel(EditorState& state, EditorCommands& commands);

}  // namespace mf
