// mimicface export MODEL --gltf OUT.glb: the face for game engines, with its expression units as
// morph targets and a Live Link capture as a weights animation (core/anim/gltf_export.h). Reached
// from `mimicface export` when --gltf is given (ui/cmd_export.cpp), with options of its own.

#include "core/anim/gltf_export.h"
#include "core/anim/livelink_csv.h"
#include "core/io/expression_file.h"
#include "core/io/zsm.h"
#include "ui/cli/args.h"
#include "ui/commands.h"

#include <cstdio>
#include <filesystem>
#include <optional>

namespace mf::cli {
namespace {

// The committed expression units, beside the generic face.
std::string defaultExpressionFile() {
    return (std::filesystem::path(MIMICFACE_GENERIC_FACE_ZSM).parent_path() / "expressions.zex").string();
}

}  // namespace

bool exportWantsGltf(CommandArgs args) {
    for (const std::string& a : args)
        if (a == "--gltf" || a.starts_with("--gltf=")) return true;
    return false;
}

int exportGltf(CommandArgs args) {
    std::string modelPath, out, tess = "32", units, expressionFile, animationPath;
    ArgParser parser("export",
                     "Writes a ZSM surface model as binary glTF 2.0 (--gltf OUT.glb) for game engines: the neutral\n"
                     "face tessellated on the CPU (N x N points per surface, shared boundaries welded and\n"
                     "T-junctions closed: one watertight mesh, metres), one morph target per expression unit\n"
                     "(POSITION and NORMAL displacements, names in the mesh's extras.targetNames) and, with\n"
                     "--animation, a weights animation with one keyframe per captured frame. Written atomically.");
    parser.positional("MODEL", "a .zsm surface model", &modelPath);
    parser.option("gltf", "OUT.glb", "the binary glTF to write (required)", &out);
    parser.option("tess", "N", "points per side of each surface's grid, 2..1024 (default 32)", &tess);
    parser.option("expressions", "all|LIST",
                  "the units to export as morph targets: all, or names (jawOpen,mouthSmile_L;\n"
                  "      ARKit names drive both halves); default: none, or all with --animation",
                  &units);
    parser.option("expression-file", "FILE", "the expression units (default " + defaultExpressionFile() + ")",
                  &expressionFile);
    parser.option("animation", "FILE.csv", "a Live Link Face CSV capture to export as the weights animation",
                  &animationPath);
    if (auto exit = parser.parse(args)) return *exit;
    int points = 0;
    if (out.empty()) throw UsageError("--gltf OUT.glb needs a path");
    points = static_cast<int>(parseInteger(tess, "--tess", 2, 1024));
    if (parser.given("expressions") && units.empty()) throw UsageError("--expressions: the list is empty");
    if (units.empty() && !animationPath.empty()) units = "all";
    if (expressionFile.empty()) expressionFile = defaultExpressionFile();

    auto model = take(readZsm(modelPath));
    GltfExportOptions options;
    options.pointsPerSide = points;
    std::optional<ExpressionSet> set;
    if (!units.empty()) {
        if (!std::filesystem::exists(expressionFile))
            throw Failure(expressionFile +
                          ": no such file (the expression units: mimicface build-expressions writes them)");
        set = take(readExpressions(expressionFile, model));
        auto chosen = selectExpressionUnits(*set, units);
        if (!chosen) throw UsageError("--expressions: " + chosen.error().message);
        options.expressions = &*set;
        options.units = std::move(*chosen);
    }
    std::optional<LiveLinkCapture> capture;
    if (!animationPath.empty()) {
        capture = take(readLiveLinkCsv(animationPath));
        options.animation = &capture->timeline;
        options.sampleTimes = capture->frameTimes;
        options.animationName = std::filesystem::path(animationPath).stem().string();
    }
    GltfSummary summary;
    if (Status s = writeGltfBinary(out, model, options, &summary); !s) throw Failure(out + ": " + s.message());
    std::printf(
        "wrote %s: %zu surfaces, %zu vertices, %zu triangles (%zu welded, %zu at T-junctions), "
        "%zu morph targets, %zu keyframes, %zu bytes\n",
        out.c_str(), model.features.size(), summary.vertices, summary.triangles, summary.weldedVertices,
        summary.junctionVertices, summary.targets, summary.keyframes, summary.bytes);
    if (capture) {
        std::printf("animation %s: %d frames at %g fps, %d values clamped to [0, 1]\n", animationPath.c_str(),
                    capture->frames, capture->frameRate, capture->clampedValues);
        for (const std::string& c : capture->unknownColumns) std::printf("  unknown column skipped: %s\n", c.c_str());
        for (const std::string& c : capture->unmappedBlendshapes)
            std::printf("  no expression unit for %s (skipped)\n", c.c_str());
        for (const std::string& t : summary.unboundTracks)
            std::printf("  track %s drives no exported target\n", t.c_str());
    }
    return 0;
}

}  // namespace mf::cli
