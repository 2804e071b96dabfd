#pragma once
// The editor's Dear ImGui panels (Appendix D's menus, extended), as free functions over the
// editor's state: they show it, change what is theirs to change (view options, the selection,
// the camera, the expressions being posed, their own dialogs) and ask `commands` for the rest.
// Called every frame between ImGui's new frame and its render.

#include "ui/editor/editor_commands.h"
#include "ui/editor/editor_state.h"

#include <string>

namespace mf {

// The menu bar, features tree, inspector, view options, 2D view, status bar, expressions
// (expression_panel.cpp), the file dialog, the quit confirmation and the about box.
void drawPanels(EditorState& state, EditorCommands& commands);
void drawExpressionsPanel(EditorState& state, EditorCommands& commands);

// A text field of `width` pixels editing `text` (up to 1,023 characters); true when it changed.
bool inputText(const char* label, std::string& text, float width);

}  // namespace mf
