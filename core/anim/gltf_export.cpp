#include "core/anim/gltf_export.h"

#include "core/util/atomic_file.h"
#include "core/mesh/welded_mesh.h"
#include "core/model/expression_pose.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace mf {
namespace {

// Appends typed data to the one binary buffer as buffer views and accessors.
class GltfBuilder {
public:
    explicit GltfBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

    // A vec3 float accessor (with min and max, which POSITION accessors require).
    int addVec3(const std::vector<glm::vec3>& values, bool withBounds) {
        std::vector<double> lo(3, HUGE_VAL), hi(3, -HUGE_VAL);
        for (const glm::vec3& v : values)
            for (int c = 0; c < 3; ++c) {
                lo[static_cast<size_t>(c)] = std::min(lo[static_cast<size_t>(c)], double(v[c]));
                hi[static_cast<size_t>(c)] = std::max(hi[static_cast<size_t>(c)], double(v[c]));
            }
        const int view = addView(values.data(), values.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
        return addAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(), TINYGLTF_TYPE_VEC3,
                           withBounds ? lo : std::vector<double>{}, withBounds ? hi : std::vector<double>{});
    }
    int addIndices(const std::vector<uint32_t>& indices) {
        const int view =
            addView(indices.data(), indices.size() * sizeof(uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        return addAccessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, indices.size(), TINYGLTF_TYPE_SCALAR, {}, {});
    }
    int addScalars(const std::vector<float>& values, bool withBounds) {
        std::vector<double> lo, hi;
        if (withBounds && !values.empty()) {
            const auto [a, b] = std::minmax_element(values.begin(), values.end());
            lo = {double(*a)};
            hi = {double(*b)};
        }
        const int view = addView(values.data(), values.size() * sizeof(float), 0);
        return addAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(), TINYGLTF_TYPE_SCALAR, lo, hi);
    }
    size_t bytes() const { return model_.buffers[0].data.size(); }

private:
    int addView(const void* data, size_t size, int target) {
        std::vector<unsigned char>& buffer = model_.buffers[0].data;
        buffer.resize((buffer.size() + 3) / 4 * 4, 0);  // every component is 4 bytes: keep views aligned
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = buffer.size();
        view.byteLength = size;
        view.target = target;
        buffer.resize(buffer.size() + size);
        std::memcpy(buffer.data() + view.byteOffset, data, size);
        model_.bufferViews.push_back(view);
        return static_cast<int>(model_.bufferViews.size() - 1);
    }
    int addAccessor(int view, int componentType, size_t count, int type, std::vector<double> lo,
                    std::vector<double> hi) {
        tinygltf::Accessor a;
        a.bufferView = view;
        a.byteOffset = 0;
        a.componentType = componentType;
        a.count = count;
        a.type = type;
        a.minValues = std::move(lo);
        a.maxValues = std::move(hi);
        model_.accessors.push_back(a);
        return static_cast<int>(model_.accessors.size() - 1);
    }

    tinygltf::Model& model_;
};

std::vector<glm::vec3> scaled(const std::vector<glm::dvec3>& values, double scale) {
    std::vector<glm::vec3> out;
    out.reserve(values.size());
    for (const glm::dvec3& v : values) out.emplace_back(v * scale);
    return out;
}

}  // namespace

Result<std::vector<int>> selectExpressionUnits(const ExpressionSet& set, const std::string& list) {
    std::vector<int> units;
    if (list == "all") {
        for (size_t u = 0; u < set.units.size(); ++u) units.push_back(static_cast<int>(u));
        return units;
    }
    std::vector<bool> chosen(set.units.size(), false);
    std::string unknown;
    size_t start = 0;
    while (start <= list.size()) {
        const size_t comma = std::min(list.find(',', start), list.size());
        const std::string name = list.substr(start, comma - start);
        start = comma + 1;
        if (name.empty()) continue;
        const std::vector<int> found = resolveExpression(set, name);
        if (found.empty()) unknown += (unknown.empty() ? "" : ", ") + name;
        for (int u : found) chosen[static_cast<size_t>(u)] = true;
    }
    if (!unknown.empty()) return Error{"no expression unit " + unknown};
    for (size_t u = 0; u < set.units.size(); ++u)
        if (chosen[u]) units.push_back(static_cast<int>(u));
    if (units.empty()) return Error{"the list of expression units is empty"};
    return units;
}

Result<std::string> formatGltfBinary(const SurfaceModel& model, const GltfExportOptions& options,
                                     GltfSummary* summary) {
    if (!(std::isfinite(options.scale) && options.scale > 0)) return Error{"the scale must be finite and > 0"};
    if (!options.units.empty() && !options.expressions) return Error{"expression units chosen without a set"};
    if (options.animation && options.units.empty()) return Error{"an animation needs morph targets (expression units)"};
    if (options.animation && options.sampleTimes.empty()) return Error{"an animation needs sample times"};
    for (size_t k = 1; options.animation && k < options.sampleTimes.size(); ++k)
        if (!(float(options.sampleTimes[k]) > float(options.sampleTimes[k - 1])))
            return Error{"animation sample " + std::to_string(k) + " is not after the one before (as float seconds)"};
    if (options.expressions)
        for (int u : options.units)
            if (u < 0 || static_cast<size_t>(u) >= options.expressions->units.size())
                return Error{"no expression unit " + std::to_string(u)};

    if (Status s = validateSurfaceModel(model); !s) return s.error();
    auto mesh = buildWeldedMesh(surfacesOf(model), options.pointsPerSide);
    if (!mesh) return mesh.error();
    GltfSummary sum;
    sum.vertices = mesh->vertexCount();
    sum.triangles = mesh->triangleCount();
    sum.weldedVertices = mesh->weldedVertices;
    sum.junctionVertices = mesh->junctionVertices;

    tinygltf::Model gltf;
    gltf.asset.version = "2.0";
    gltf.asset.generator = "MimicFace";
    GltfBuilder builder(gltf);
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] = builder.addVec3(scaled(mesh->positions, options.scale), true);
    primitive.attributes["NORMAL"] = builder.addVec3(scaled(mesh->normals, 1.0), false);
    primitive.indices = builder.addIndices(mesh->indices);

    tinygltf::Material material;
    material.name = "skin";
    material.pbrMetallicRoughness.baseColorFactor = {0.80, 0.56, 0.45, 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.6;
    gltf.materials.push_back(material);
    primitive.material = 0;

    // Morph targets: the mesh evaluated on the face posed with each unit at weight 1.
    tinygltf::Value::Array names;
    std::vector<glm::dvec3> positions, normals;
    for (int u : options.units) {
        const ExpressionUnit& unit = options.expressions->units[static_cast<size_t>(u)];
        const std::vector<ExpressionWeight> one = {{unit.name, 1.0}};
        auto posed = poseFace(model, *options.expressions, one);
        if (!posed) return Error{"expression '" + unit.name + "': " + posed.error().message};
        if (Status s = evaluateWeldedMesh(*mesh, surfacesOf(*posed), positions, normals); !s) return s.error();
        for (size_t k = 0; k < positions.size(); ++k) {
            positions[k] -= mesh->positions[k];
            normals[k] -= mesh->normals[k];
        }
        std::map<std::string, int> target;
        target["POSITION"] = builder.addVec3(scaled(positions, options.scale), true);
        target["NORMAL"] = builder.addVec3(scaled(normals, 1.0), false);
        primitive.targets.push_back(std::move(target));
        names.emplace_back(unit.name);
    }
    sum.targets = options.units.size();

    tinygltf::Mesh gltfMesh;
    gltfMesh.name = options.meshName;
    gltfMesh.primitives.push_back(primitive);
    if (!options.units.empty()) {
        gltfMesh.weights.assign(options.units.size(), 0.0);
        tinygltf::Value::Object extras;
        extras["targetNames"] = tinygltf::Value(names);
        gltfMesh.extras = tinygltf::Value(extras);
    }
    gltf.meshes.push_back(gltfMesh);
    tinygltf::Node node;
    node.name = options.meshName;
    node.mesh = 0;
    gltf.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    gltf.scenes.push_back(scene);
    gltf.defaultScene = 0;

    if (options.animation) {
        const TimelineBinding binding = TimelineBinding::bind(*options.animation, *options.expressions);
        std::vector<double> all(options.expressions->units.size());
        std::vector<float> times, weights;
        times.reserve(options.sampleTimes.size());
        weights.reserve(options.sampleTimes.size() * options.units.size());
        for (double t : options.sampleTimes) {
            if (Status s = binding.evaluate(*options.animation, t, EndMode::Clamp, all); !s) return s.error();
            times.push_back(static_cast<float>(t));
            for (int u : options.units) weights.push_back(static_cast<float>(all[static_cast<size_t>(u)]));
        }
        sum.unboundTracks = binding.unboundTracks();
        tinygltf::AnimationSampler sampler;
        sampler.input = builder.addScalars(times, true);
        sampler.output = builder.addScalars(weights, false);
        sampler.interpolation = "LINEAR";
        tinygltf::Animation animation;
        animation.name = options.animationName;
        animation.samplers.push_back(sampler);
        tinygltf::AnimationChannel channel;
        channel.sampler = 0;
        channel.target_node = 0;
        channel.target_path = "weights";
        animation.channels.push_back(channel);
        gltf.animations.push_back(animation);
        sum.keyframes = times.size();
    }

    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&gltf, out, false, true)) return Error{"tinygltf could not write the glTF"};
    std::string bytes = out.str();
    sum.bytes = bytes.size();
    if (summary) *summary = sum;
    return bytes;
}

Status writeGltfBinary(const std::string& path, const SurfaceModel& model, const GltfExportOptions& options,
                       GltfSummary* summary) {
    auto bytes = formatGltfBinary(model, options, summary);
    if (!bytes) return bytes.error();
    return writeFileAtomically(path, *bytes);
}

}  // namespace mf
