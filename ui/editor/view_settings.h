#pragma once
// The editor's view options (the View menu and panel), persisted between runs in a small
// key = value text file: $XDG_CONFIG_HOME/mimicface/editor.ini, else ~/.config/mimicface/editor.ini.
// Unknown keys and malformed lines are skipped with a message, so an old or hand-edited file
// never stops the editor.

#include "core/util/result.h"
#include "engine/compute_grid.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace mf {

struct ViewSettings {
    bool lighting = true;
    float ambient = 0.18f, diffuse = 0.85f, specular = 0.25f;
    bool showSurfaces = true, showCurves = true, showControlNet = false, showControlPoints = true, showAxes = true;
    bool wireframe = false;
    bool computePath = true;  // the compute evaluator's grids (the faster path on lavapipe), else tessellation
    // Compute path: samples about computeEdgePixels apart on screen (the grid re-planned as the
    // zoom changes: engine/compute_grid.h's adaptiveComputeGrid), else computeGrid squared
    // vertices per surface.
    bool adaptiveComputeGrid = true;
    float computeEdgePixels = float(kDefaultComputeEdgePixels);
    int computeGrid = 25;
    bool adaptiveTessellation = true;
    int fixedLevel = 8;
    float targetEdgePixels = 16.0f;
    float pointSize = 4.0f, lineWidth = 1.5f;
    glm::vec3 surfaceColour{0.80f, 0.56f, 0.45f};  // linear RGB
    glm::vec3 curveColour{0.10f, 0.25f, 0.85f};
    glm::vec3 netColour{0.35f, 0.35f, 0.35f};
    glm::vec3 pointColour{0.90f, 0.10f, 0.10f};
    int insetPlane = 0;  // the 2D view: 0 XOY, 1 YOZ, 2 ZOX
    bool showInset = true;
    bool vsync = true;
};

std::string defaultSettingsPath();  // empty when neither variable is set
std::string formatViewSettings(const ViewSettings& settings);
// Lines it could not use are described in `skipped` ("editor.ini:4: unknown key 'foo'").
ViewSettings parseViewSettings(const std::string& text, const std::string& fileName, std::vector<std::string>& skipped);
// A missing file gives the defaults without a message.
ViewSettings loadViewSettings(const std::string& path, std::vector<std::string>& skipped);
Status saveViewSettings(const std::string& path, const ViewSettings& settings);

}  // namespace mf
