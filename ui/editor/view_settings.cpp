#include "ui/editor/view_settings.h"

#include "core/util/atomic_file.h"
#include "core/util/format.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <variant>

namespace mf {
namespace {

using Field = std::variant<bool*, int*, float*, glm::vec3*>;

// One table drives both writing and reading, so the two cannot disagree.
std::vector<std::pair<const char*, Field>> fields(ViewSettings& s) {
    return {{"lighting", &s.lighting},
            {"ambient", &s.ambient},
            {"diffuse", &s.diffuse},
            {"specular", &s.specular},
            {"show_surfaces", &s.showSurfaces},
            {"show_curves", &s.showCurves},
            {"show_control_net", &s.showControlNet},
            {"show_control_points", &s.showControlPoints},
            {"show_axes", &s.showAxes},
            {"wireframe", &s.wireframe},
            {"compute_path", &s.computePath},
            {"adaptive_compute_grid", &s.adaptiveComputeGrid},
            {"compute_edge_pixels", &s.computeEdgePixels},
            {"compute_grid", &s.computeGrid},
            {"adaptive_tessellation", &s.adaptiveTessellation},
            {"fixed_level", &s.fixedLevel},
            {"target_edge_pixels", &s.targetEdgePixels},
            {"point_size", &s.pointSize},
            {"line_width", &s.lineWidth},
            {"surface_colour", &s.surfaceColour},
            {"curve_colour", &s.curveColour},
            {"net_colour", &s.netColour},
            {"point_colour", &s.pointColour},
            {"inset_plane", &s.insetPlane},
            {"show_inset", &s.showInset},
            {"vsync", &s.vsync}};
}

bool parseFloat(std::string_view text, float& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size() && std::isfinite(out);
}

bool parseValue(const std::string& text, Field field) {
    std::istringstream in(text);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    if (auto* b = std::get_if<bool*>(&field)) {
        if (words.size() != 1 || (words[0] != "true" && words[0] != "false")) return false;
        **b = words[0] == "true";
        return true;
    }
    if (auto* i = std::get_if<int*>(&field)) {
        if (words.size() != 1) return false;
        const auto [end, ec] = std::from_chars(words[0].data(), words[0].data() + words[0].size(), **i);
        return ec == std::errc() && end == words[0].data() + words[0].size();
    }
    if (auto* f = std::get_if<float*>(&field)) return words.size() == 1 && parseFloat(words[0], **f);
    glm::vec3& v = *std::get<glm::vec3*>(field);
    glm::vec3 read;
    if (words.size() != 3) return false;
    for (int k = 0; k < 3; ++k)
        if (!parseFloat(words[static_cast<size_t>(k)], read[k])) return false;
    v = read;
    return true;
}

}  // namespace

std::string defaultSettingsPath() {
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
        return std::string(xdg) + "/mimicface/editor.ini";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::string(home) + "/.config/mimicface/editor.ini";
    return {};
}

std::string formatViewSettings(const ViewSettings& settings) {
    ViewSettings copy = settings;
    std::string out = "# MimicFace editor view options (written by the editor)\n";
    for (const auto& [key, field] : fields(copy)) {
        out += std::string(key) + " = ";
        if (auto* b = std::get_if<bool*>(&field)) out += **b ? "true" : "false";
        if (auto* i = std::get_if<int*>(&field)) out += std::to_string(**i);
        if (auto* f = std::get_if<float*>(&field)) out += formatNumber(**f);
        if (auto* v = std::get_if<glm::vec3*>(&field))
            out += formatNumber((**v).x) + " " + formatNumber((**v).y) + " " + formatNumber((**v).z);
        out += "\n";
    }
    return out;
}

ViewSettings parseViewSettings(const std::string& text, const std::string& fileName,
                               std::vector<std::string>& skipped) {
    ViewSettings s;
    auto table = fields(s);
    std::istringstream in(text);
    int lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        const size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        const std::string where = fileName + ":" + std::to_string(lineNumber) + ": ";
        const size_t equals = line.find('=');
        if (equals == std::string::npos) {
            skipped.push_back(where + "expected KEY = VALUE");
            continue;
        }
        std::string key = line.substr(first, equals - first);
        key.erase(key.find_last_not_of(" \t") + 1);
        bool known = false;
        for (auto& [name, field] : table)
            if (key == name) {
                known = true;
                if (!parseValue(line.substr(equals + 1), field))
                    skipped.push_back(where + "bad value for '" + key + "'");
            }
        if (!known) skipped.push_back(where + "unknown key '" + key + "'");
    }
    return s;
}

ViewSettings loadViewSettings(const std::string& path, std::vector<std::string>& skipped) {
    if (path.empty() || !std::filesystem::exists(path)) return {};
    auto text = readTextFile(path);
    if (!text) {
        skipped.push_back(text.error().message);
        return {};
    }
    return parseViewSettings(*text, path, skipped);
}

Status saveViewSettings(const std::string& path, const ViewSettings& settings) {
    std::error_code ignored;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ignored);
    return writeFileAtomically(path, formatViewSettings(settings));
}

}  // namespace mf
