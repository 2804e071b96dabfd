#pragma once
// Soft selection (proportional editing, as Blender's and Maya's): a move of the selected control
// points also moves their neighbourhood, each point by falloff(distance / radius) of the move.
//
// Distance is measured over the face, never through the air: shortest paths over the control
// nets' graph (each net's row and column neighbours, the curves' consecutive points), joined across
// seams by the logical points that seams share. Along a crease (declared surface pairs: the mouth
// line, the eye openings) the two sides are not joined: a crease point has one node per surface
// that holds it, linked only to that surface's net, so the falloff reaches the crease from one side
// and stops there (raising the upper lip does not drag the lower lip); it can still go round the
// crease's end over skin. `crossesCreases` joins the sides like any seam.

#include "core/edit/face_document.h"

#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace mf {

// Blender's proportional editing curves, of t = 1 - distance / radius in [0, 1].
enum class Falloff { Smooth, Sphere, Root, Linear, Sharp, Constant };

inline constexpr Falloff kFalloffs[] = {Falloff::Smooth, Falloff::Sphere, Falloff::Root,
                                        Falloff::Linear, Falloff::Sharp,  Falloff::Constant};
const char* falloffName(Falloff f);                         // "smooth", ...
std::optional<Falloff> falloffFromName(std::string_view name);
double falloffWeight(Falloff f, double distance, double radius);  // 1 at 0, 0 at radius and beyond

struct SoftSelection {
    bool enabled = false;
    double radius = 2.0;  // cm
    Falloff falloff = Falloff::Smooth;
    bool crossesCreases = false;
};

// Status of a radius: finite and > 0 (cm).
Status checkSoftRadius(double radius);

// The control-net graph of a document, built once per document (its topology does not change).
class SurfaceGraph {
public:
    // creases: pairs of surface feature indices whose shared points form a crease.
    static SurfaceGraph build(const FaceDocument& document, std::span<const std::pair<int, int>> creases);

    // Every logical point within `radius` of the sources over the graph (edge lengths from `positions`,
    // one per logical point), with its distance: the sources at 0, then by distance.
    std::vector<std::pair<int, double>> within(std::span<const int> sources, std::span<const glm::dvec3> positions,
                                               double radius, bool crossesCreases) const;

private:
    struct Node {
        int logical = 0;
        int surface = -1;  // -1: the point's one node; else its node on that surface of a crease
    };
    std::vector<Node> nodes_;
    std::vector<std::vector<int>> creaseNodes_;     // per logical point: its per-surface nodes (empty: none)
    std::vector<int> plainNode_;                    // per logical point: its one node
    std::vector<std::vector<int>> neighbours_;      // per node
    std::vector<std::vector<int>> crossNeighbours_; // per node, with creases crossed (one node per point)
};

// The points a soft move of `targets` acts on and how much: targets 1, the others by the falloff
// of their distance to the nearest target; ascending by point.
std::vector<std::pair<int, double>> softWeights(const SurfaceGraph& graph, const FaceDocument& document,
                                                std::span<const int> targets, const SoftSelection& soft);

}  // namespace mf
