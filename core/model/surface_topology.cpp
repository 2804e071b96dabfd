#include "core/model/surface_topology.h"

#include "core/util/atomic_file.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <sstream>

namespace mf {
namespace {

constexpr std::array<std::string_view, 4> kSideNames = {"bottom", "right", "top", "left"};

bool parseInt(std::string_view text, int& out) {
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && ptr == text.data() + text.size();
}

struct Parser {
    std::string fileName;
    std::span<const int> landmarks;
    std::span<const CurveDataPoints> segmentation;
    std::map<std::string, int> points;
    int lineNumber = 0;

    Error error(const std::string& message) const { return Error{fileName + ":" + std::to_string(lineNumber) + ": " + message}; }

    Result<int> vertex(const std::string& token) const {
        if (auto it = points.find(token); it != points.end()) return it->second;
        int v = -1;
        if (token.size() > 2 && token.compare(0, 2, "lm") == 0) {
            int n = -1;
            if (parseInt(std::string_view(token).substr(2), n) && n >= 0 && static_cast<size_t>(n) < landmarks.size())
                return landmarks[static_cast<size_t>(n)];
            return error("'" + token + "' is not a landmark (lm0 to lm" + std::to_string(static_cast<int>(landmarks.size()) - 1) + ")");
        }
        if (parseInt(token, v) && v >= 0) return v;
        return error("'" + token + "' is neither a vertex index, lmN, nor a point name");
    }

    // The data point index of token on curve: start, end, or the one occurrence of its vertex.
    Result<int> dataPoint(const CurveDataPoints& curve, const std::string& token) const {
        const int last = static_cast<int>(curve.vertices.size()) - 1;
        if (token == "start") return 0;
        if (token == "end") return last;
        auto v = vertex(token);
        if (!v) return v.error();
        const auto count = std::count(curve.vertices.begin(), curve.vertices.end(), *v);
        const std::string what = "curve " + std::to_string(curve.id) + " (" + curve.name + ")";
        if (count == 0) return error("vertex " + std::to_string(*v) + " (" + token + ") is not a data point of " + what);
        if (count > 1) return error("vertex " + std::to_string(*v) + " (" + token + ") occurs twice on " + what + "; write start or end");
        return static_cast<int>(std::find(curve.vertices.begin(), curve.vertices.end(), *v) - curve.vertices.begin());
    }

    Result<CurvePiece> piece(const std::string& token) const {
        const size_t a = token.find('/'), b = token.find('/', a == std::string::npos ? a : a + 1);
        if (a == std::string::npos || b == std::string::npos || token.find('/', b + 1) != std::string::npos)
            return error("'" + token + "' is not a piece CURVE/FROM/TO or @VERTEX");
        int id = -1;
        if (!parseInt(std::string_view(token).substr(0, a), id) || id < 0 || id >= static_cast<int>(segmentation.size()))
        {
            std::string message = "'";
            message += token.substr(0, a);
            message += "' is not a curve feature ID (0 to " + std::to_string(segmentation.size() - 1) + ")";
            return error(message);
        }
        const CurveDataPoints& curve = segmentation[static_cast<size_t>(id)];
        auto from = dataPoint(curve, token.substr(a + 1, b - a - 1));
        if (!from) return from.error();
        auto to = dataPoint(curve, token.substr(b + 1));
        if (!to) return to.error();
        if (*from == *to) return error("piece '" + token + "' is empty (it starts where it ends)");
        return CurvePiece{CurveFeatureID{id}, *from, *to};
    }
};

}  // namespace

Result<FaceTopology> parseFaceTopology(std::string_view text, const std::string& fileName, std::span<const int> landmarks,
                                       std::span<const CurveDataPoints> segmentation) {
    Parser parser{fileName, landmarks, segmentation, {}, 0};
    FaceTopology topology;
    std::map<std::string, int> patchIndex;
    std::vector<std::array<int, 4>> sideLine;  // the line that defined each side, 0 if none
    std::vector<int> surfaceLine(kSurfaceFeatureCount, 0);
    topology.surfaces.resize(kSurfaceFeatureCount);
    std::istringstream in{std::string(text)};
    std::string line;
    while (std::getline(in, line)) {
        ++parser.lineNumber;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream fields(line);
        std::string keyword;
        if (!(fields >> keyword) || keyword[0] == '#') continue;
        if (keyword == "point") {
            std::string name, token, extra;
            if (!(fields >> name >> token) || (fields >> extra)) return parser.error("expected: point NAME VERTEX");
            if (parser.points.count(name)) return parser.error("point " + name + " is already defined");
            auto v = parser.vertex(token);
            if (!v) return v.error();
            parser.points[name] = *v;
        } else if (keyword == "patch") {
            std::string name, sideName, token;
            if (!(fields >> name >> sideName)) return parser.error("expected: patch NAME SIDE PIECE...");
            const auto sideIt = std::find(kSideNames.begin(), kSideNames.end(), sideName);
            if (sideIt == kSideNames.end()) return parser.error("'" + sideName + "' is not a side (bottom, right, top or left)");
            const size_t side = static_cast<size_t>(sideIt - kSideNames.begin());
            auto [it, added] = patchIndex.try_emplace(name, static_cast<int>(topology.patches.size()));
            if (added) {
                topology.patches.push_back({name, {}});
                sideLine.push_back({0, 0, 0, 0});
            }
            const size_t p = static_cast<size_t>(it->second);
            if (sideLine[p][side] != 0)
                return parser.error("patch " + name + " " + sideName + " is already defined on line " + std::to_string(sideLine[p][side]));
            sideLine[p][side] = parser.lineNumber;
            PatchSide& s = topology.patches[p].sides[side];
            while (fields >> token) {
                if (token[0] == '@') {
                    if (!s.pieces.empty() || s.collapsedVertex >= 0) return parser.error("a collapsed side @VERTEX stands alone");
                    auto v = parser.vertex(token.substr(1));
                    if (!v) return v.error();
                    s.collapsedVertex = *v;
                    continue;
                }
                if (s.collapsedVertex >= 0) return parser.error("a collapsed side @VERTEX stands alone");
                auto piece = parser.piece(token);
                if (!piece) return piece.error();
                if (!s.pieces.empty()) {
                    const CurvePiece& prev = s.pieces.back();
                    const int prevEnd = segmentation[static_cast<size_t>(prev.curve)].vertices[static_cast<size_t>(prev.to)];
                    const int start = segmentation[static_cast<size_t>(piece->curve)].vertices[static_cast<size_t>(piece->from)];
                    if (prevEnd != start)
                        return parser.error("piece '" + token + "' starts at vertex " + std::to_string(start) +
                                            ", not where the piece before it ends (vertex " + std::to_string(prevEnd) + ")");
                }
                s.pieces.push_back(*piece);
            }
            if (s.pieces.empty() && s.collapsedVertex < 0) return parser.error("patch " + name + " " + sideName + " has no pieces");
        } else if (keyword == "surface") {
            std::string idText, patchName, partName, extra;
            if (!(fields >> idText >> patchName >> partName) || (fields >> extra))
                return parser.error("expected: surface ID PATCH whole|lower|upper");
            int id = -1;
            if (!parseInt(idText, id) || id < 0 || id >= kSurfaceFeatureCount)
                return parser.error("'" + idText + "' is not a surface feature ID (0 to " + std::to_string(kSurfaceFeatureCount - 1) + ")");
            if (surfaceLine[static_cast<size_t>(id)] != 0)
                return parser.error("surface " + idText + " is already defined on line " + std::to_string(surfaceLine[static_cast<size_t>(id)]));
            const auto it = patchIndex.find(patchName);
            if (it == patchIndex.end()) return parser.error("patch " + patchName + " is not defined (before this line)");
            PatchPart part;
            if (partName == "whole") part = PatchPart::Whole;
            else if (partName == "lower") part = PatchPart::Lower;
            else if (partName == "upper") part = PatchPart::Upper;
            else return parser.error("'" + partName + "' is not a part (whole, lower or upper)");
            for (int other = 0; other < kSurfaceFeatureCount; ++other) {
                const SurfaceTopology& o = topology.surfaces[static_cast<size_t>(other)];
                if (surfaceLine[static_cast<size_t>(other)] != 0 && o.patch == it->second &&
                    (o.part == part || o.part == PatchPart::Whole || part == PatchPart::Whole))
                    return parser.error("patch " + patchName + " is already used by surface " + std::to_string(other));
            }
            surfaceLine[static_cast<size_t>(id)] = parser.lineNumber;
            topology.surfaces[static_cast<size_t>(id)] = {SurfaceFeatureID{id}, it->second, part};
        } else {
            return parser.error("unknown keyword '" + keyword + "' (point, patch or surface)");
        }
    }
    // Corners: the vertex at each end of each side.
    for (size_t p = 0; p < topology.patches.size(); ++p) {
        const PatchTopology& patch = topology.patches[p];
        std::array<std::array<int, 2>, 4> ends{};
        for (size_t side = 0; side < 4; ++side) {
            const PatchSide& s = patch.sides[side];
            if (sideLine[p][side] == 0)
                return Error{fileName + ": patch " + patch.name + " has no " + std::string(kSideNames[side]) + " side"};
            if (s.collapsedVertex >= 0) {
                ends[side] = {s.collapsedVertex, s.collapsedVertex};
                continue;
            }
            auto vertexOf = [&](const CurvePiece& c, int index) {
                return segmentation[static_cast<size_t>(c.curve)].vertices[static_cast<size_t>(index)];
            };
            ends[side] = {vertexOf(s.pieces.front(), s.pieces.front().from), vertexOf(s.pieces.back(), s.pieces.back().to)};
        }
        const struct {
            int sideA, endA, sideB, endB;
            const char* corner;
        } corners[] = {{kBottom, 0, kLeft, 0, "bottom-left"},
                       {kBottom, 1, kRight, 0, "bottom-right"},
                       {kTop, 1, kRight, 1, "top-right"},
                       {kTop, 0, kLeft, 1, "top-left"}};
        for (const auto& c : corners) {
            const int a = ends[static_cast<size_t>(c.sideA)][static_cast<size_t>(c.endA)];
            const int b = ends[static_cast<size_t>(c.sideB)][static_cast<size_t>(c.endB)];
            if (a != b)
                return Error{fileName + ":" + std::to_string(sideLine[p][static_cast<size_t>(c.sideB)]) + ": patch " + patch.name + " " +
                             c.corner + " corner: " + std::string(kSideNames[static_cast<size_t>(c.sideA)]) + " has vertex " +
                             std::to_string(a) + ", " + std::string(kSideNames[static_cast<size_t>(c.sideB)]) + " has vertex " +
                             std::to_string(b)};
        }
    }
    for (int id = 0; id < kSurfaceFeatureCount; ++id)
        if (surfaceLine[static_cast<size_t>(id)] == 0)
            return Error{fileName + ": surface " + std::to_string(id) + " (" + std::string(featureName(SurfaceFeatureID{id})) + ") is not defined"};
    return topology;
}

Result<FaceTopology> readFaceTopology(const std::string& path, std::span<const int> landmarks,
                                      std::span<const CurveDataPoints> segmentation) {
    auto text = readTextFile(path);
    if (!text) return text.error();
    return parseFaceTopology(*text, path, landmarks, segmentation);
}

}  // namespace mf
