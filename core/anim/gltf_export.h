#pragma once
// Binary glTF 2.0 (.glb) export of the face for game engines, written with tinygltf (Debian's
// libtinygltf-dev):
//   - one mesh, one primitive: the neutral face tessellated on the CPU (core/mesh/welded_mesh.h: an
//     N x N grid per surface, shared boundaries welded and T-junctions closed, so it is watertight):
//     POSITION, NORMAL, uint32 indices, a skin-tone PBR material;
//   - one morph target per exported expression unit (POSITION and NORMAL displacements: the mesh
//     evaluated on the face posed with that unit at weight 1, minus the neutral), names in the
//     mesh's extras.targetNames (the convention Blender, three.js and Babylon read);
//   - with an animation: one weights channel on the face's node, LINEAR, one keyframe per sample time.
// Units: the model's centimetres become glTF's metres (scale 0.01); axes already agree (+y up, the
// face looks along +z).

#include "core/anim/timeline.h"
#include "core/model/expression_set.h"
#include "core/model/face_model.h"
#include "core/util/result.h"

#include <string>
#include <vector>

namespace mf {

struct GltfExportOptions {
    int pointsPerSide = 32;                      // per surface, 2..1024
    const ExpressionSet* expressions = nullptr;  // the units' source (null: no morph targets)
    std::vector<int> units;                      // the units exported as targets, in this order
    const Timeline* animation = nullptr;         // its tracks drive the exported targets by name
    std::vector<double> sampleTimes;             // increasing seconds: the animation's keyframes
    std::string animationName = "animation";
    std::string meshName = "face";
    double scale = 0.01;  // model units to metres
};

struct GltfSummary {
    size_t vertices = 0, triangles = 0;
    size_t weldedVertices = 0, junctionVertices = 0;
    size_t targets = 0, keyframes = 0;
    size_t bytes = 0;
    std::vector<std::string> unboundTracks;  // animation tracks that drive none of the targets
};

// The units of `set` named by a comma-separated list (unit names or ARKit names), or all of them
// for "all", in the set's order; errors name the unknown ones.
Result<std::vector<int>> selectExpressionUnits(const ExpressionSet& set, const std::string& list);

Result<std::string> formatGltfBinary(const SurfaceModel& model, const GltfExportOptions& options,
                                     GltfSummary* summary = nullptr);
Status writeGltfBinary(const std::string& path, const SurfaceModel& model, const GltfExportOptions& options,
                       GltfSummary* summary = nullptr);  // atomic

}  // namespace mf
