#include "core/anim/gltf_export.h"

#include "core/anim/livelink_csv.h"
#include "core/io/zsm.h"
#include "tests/core/anim/synthetic_expressions.h"

#include <tiny_gltf.h>

#include <catch2/catch.hpp>

#include <cstring>

using namespace mf;

namespace {

const std::string kAssets = MIMICFACE_ASSETS_DIR;

tinygltf::Model readBack(const std::string& bytes) {
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    const bool ok =
        loader.LoadBinaryFromMemory(&model, &error, &warning, reinterpret_cast<const unsigned char*>(bytes.data()),
                                    static_cast<unsigned>(bytes.size()));
    INFO("tinygltf: " << error << warning);
    REQUIRE(ok);
    return model;
}

// Accessor `index` as floats.
std::vector<float> floats(const tinygltf::Model& m, int index) {
    const tinygltf::Accessor& a = m.accessors[static_cast<size_t>(index)];
    const tinygltf::BufferView& v = m.bufferViews[static_cast<size_t>(a.bufferView)];
    const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    std::vector<float> out(a.count * static_cast<size_t>(components));
    std::memcpy(out.data(), m.buffers[static_cast<size_t>(v.buffer)].data.data() + v.byteOffset + a.byteOffset,
                out.size() * sizeof(float));
    return out;
}

}  // namespace

TEST_CASE("the glTF holds the face, one morph target per unit and the capture's keyframes", "[anim][gltf]") {
    auto face = readZsm(kAssets + "/generic_face.zsm");
    REQUIRE(face.ok());
    const ExpressionSet set = test::syntheticExpressions(*face);
    auto capture = readLiveLinkCsv(kAssets + "/samples/livelink_all_blendshapes_sweep.csv");
    REQUIRE(capture.ok());
    GltfExportOptions options;
    options.pointsPerSide = 9;
    options.expressions = &set;
    options.units = *selectExpressionUnits(set, "all");
    options.animation = &capture->timeline;
    options.sampleTimes = capture->frameTimes;
    GltfSummary summary;
    auto bytes = formatGltfBinary(*face, options, &summary);
    REQUIRE(bytes.ok());
    CHECK(bytes->substr(0, 4) == "glTF");
    CHECK(summary.targets == 3);
    CHECK(summary.keyframes == 3660);
    CHECK(summary.bytes == bytes->size());
    // 50 of the capture's 53 unit tracks drive none of the 3 synthetic units.
    CHECK(summary.unboundTracks.size() == 50);

    const tinygltf::Model m = readBack(*bytes);
    REQUIRE(m.meshes.size() == 1);
    const tinygltf::Primitive& p = m.meshes[0].primitives.at(0);
    CHECK(p.mode == TINYGLTF_MODE_TRIANGLES);
    CHECK(m.accessors[static_cast<size_t>(p.attributes.at("POSITION"))].count == summary.vertices);
    CHECK(m.accessors[static_cast<size_t>(p.indices)].count == summary.triangles * 3);
    REQUIRE(p.targets.size() == 3);
    const tinygltf::Value& names = m.meshes[0].extras.Get("targetNames");
    REQUIRE(names.ArrayLen() == 3);
    CHECK(names.Get(0).Get<std::string>() == "jawOpen");
    CHECK(names.Get(2).Get<std::string>() == "browInnerUp_L");
    // jawOpen moves vertices down (metres: up to 12 % of the face's height).
    const std::vector<float> jaw = floats(m, p.targets[0].at("POSITION"));
    float lowest = 0;
    for (size_t k = 1; k < jaw.size(); k += 3) lowest = std::min(lowest, jaw[k]);
    CHECK(lowest < -0.005f);

    REQUIRE(m.animations.size() == 1);
    const tinygltf::Animation& a = m.animations[0];
    REQUIRE(a.channels.size() == 1);
    CHECK(a.channels[0].target_path == "weights");
    CHECK(a.channels[0].target_node == 0);
    const std::vector<float> times = floats(m, a.samplers[0].input);
    const std::vector<float> weights = floats(m, a.samplers[0].output);
    CHECK(times.size() == 3660);
    CHECK(weights.size() == 3660 * 3);
    CHECK(times.back() == Approx(3719.0 / 60));
    // JawOpen peaks at row 1080 (frame 1096 of the capture), and nothing is outside [0, 1].
    const auto peak = std::max_element(weights.begin(), weights.end()) - weights.begin();
    CHECK(weights[1079 * 3] == 1.0f);
    CHECK(*std::min_element(weights.begin(), weights.end()) == 0.0f);
    CHECK(peak % 3 == 0);
}

TEST_CASE("the glTF export refuses what it cannot write", "[anim][gltf]") {
    auto face = readZsm(kAssets + "/generic_face.zsm");
    REQUIRE(face.ok());
    const ExpressionSet set = test::syntheticExpressions(*face);
    CHECK(selectExpressionUnits(set, "jawOpen,nope,also").error().message == "no expression unit nope, also");
    CHECK(*selectExpressionUnits(set, "browInnerUp,jawOpen") == std::vector<int>{0, 2});  // the set's order
    CHECK(selectExpressionUnits(set, ",").error().message == "the list of expression units is empty");
    Timeline timeline;
    GltfExportOptions options;
    options.animation = &timeline;
    CHECK(formatGltfBinary(*face, options).error().message == "an animation needs morph targets (expression units)");
    options.expressions = &set;
    options.units = {0};
    CHECK(formatGltfBinary(*face, options).error().message == "an animation needs sample times");
    options.sampleTimes = {0, 1, 1};
    CHECK(formatGltfBinary(*face, options).error().message ==
          "animation sample 2 is not after the one before (as float seconds)");
    options.animation = nullptr;
    options.units = {7};
    CHECK(formatGltfBinary(*face, options).error().message == "no expression unit 7");
    options.units = {};
    options.pointsPerSide = 1;
    CHECK(formatGltfBinary(*face, options).error().message == "points per side 1 is outside 2..1024");
}
