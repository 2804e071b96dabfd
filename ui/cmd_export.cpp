// mimicface export: a surface model for other tools, as a triangulated mesh (--obj) or as the
// exact NURBS for CAD (--step, --iges, --obj-nurbs).

#include "core/io/cad_export.h"
#include "core/io/feature_selection.h"
#include "core/io/iges_writer.h"
#include "core/io/obj_nurbs_writer.h"
#include "core/io/obj_writer.h"
#include "core/io/step_writer.h"
#include "core/io/zcm.h"
#include "core/io/zsm.h"
#include "core/util/atomic_file.h"
#include "ui/cli/args.h"
#include "ui/commands.h"
#include "ui/expression_args.h"

#include <cstdio>
#include <optional>

namespace mf::cli {
namespace {

// The ZCM beside a ZSM: the same path with the extension replaced (face.zsm -> face.zcm).
std::string besideModel(const std::string& modelPath) {
    const size_t slash = modelPath.find_last_of('/');
    const size_t dot = modelPath.find_last_of('.');
    const bool hasExtension = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
    return (hasExtension ? modelPath.substr(0, dot) : modelPath) + ".zcm";
}

std::string baseName(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The selected surfaces as a model of their own (ids renumbered 0, 1, ...) for the mesh writer.
SurfaceModel selectedModel(const SurfaceModel& model, const std::vector<int>& ids) {
    SurfaceModel out;
    out.comments = model.comments;
    out.countDescription = model.countDescription;
    for (int id : ids) {
        out.features.push_back(model.features[static_cast<size_t>(id)]);
        out.features.back().id = static_cast<SurfaceFeatureID>(out.features.size() - 1);
    }
    return out;
}

struct Output {
    std::string path;
    std::string text;
    std::string summary;
};

}  // namespace

int runExport(CommandArgs args) {
    std::string modelPath, objPath, tess = "32", stepPath, igesPath, objNurbsPath, surfaceList, curvesPath, expression,
                                    expressionsPath = MIMICFACE_EXPRESSIONS;
    bool withCurves = false;
    if (exportWantsGltf(args)) return exportGltf(args);  // --gltf: ui/cmd_export_gltf.cpp
    ArgParser parser("export",
                     "Writes a ZSM surface model for other tools: as a triangulated Wavefront OBJ mesh evaluated by\n"
                     "the CPU reference (--obj: positions, normals, one object per surface named by its description),\n"
                     "or as the exact NURBS for CAD: STEP AP214 (--step), IGES 5.3 (--iges) or OBJ free-form\n"
                     "(--obj-nurbs), surfaces in SurfaceFeatureID order named by their descriptions, centimetres.\n"
                     "Several outputs may be given at once; each is written atomically, and none if any fails.");
    parser.positional("MODEL", "a .zsm surface model", &modelPath);
    parser.option("obj", "OUT.obj", "a triangle mesh to write", &objPath);
    parser.option("tess", "N", "with --obj: points per side of each surface's grid, 2..1024 (default 32)", &tess);
    parser.option("step", "OUT.stp", "a STEP file to write (ISO 10303-21, AP214, B-spline faces in a shell)",
                  &stepPath);
    parser.option("iges", "OUT.igs", "an IGES file to write (entities 128 and 126, names in 406 form 15)", &igesPath);
    parser.option("obj-nurbs", "OUT.obj", "an OBJ free-form file to write (cstype rat bspline, surf, curv)",
                  &objNurbsPath);
    parser.option("surfaces", "LIST",
                  "export only these surfaces: ids, enumerator names or descriptions, e.g. 8,9,Nose", &surfaceList);
    parser.flag("with-curves", "add the curve model's curves as wireframe (the ZCM beside MODEL: face.zsm -> face.zcm)",
                &withCurves);
    parser.option("curves", "FILE.zcm", "the curve model for --with-curves (implies it)", &curvesPath);
    parser.option("expression", "NAME=W,...", "export a posed face: expression units (or ARKit names) with weights",
                  &expression);
    parser.option("expressions", "FILE",
                  "the model's expression units (default " + std::string(MIMICFACE_EXPRESSIONS) + ")",
                  &expressionsPath);
    if (auto exit = parser.parse(args)) return *exit;
    int points = 0;
    std::vector<ExpressionWeight> weights;
    if (objPath.empty() && stepPath.empty() && igesPath.empty() && objNurbsPath.empty())
        throw UsageError("--obj OUT.obj is required unless --step, --iges or --obj-nurbs is given");
    points = static_cast<int>(parseInteger(tess, "--tess", 2, 1024));
    if (parser.given("tess") && objPath.empty()) throw UsageError("--tess applies to the --obj mesh only");
    if (parser.given("surfaces") && surfaceList.empty()) throw UsageError("--surfaces: the list is empty");
    if (parser.given("expression")) weights = parseExpressionWeights(expression);
    if (parser.given("expressions") && !parser.given("expression"))
        throw UsageError("--expressions needs --expression");
    withCurves = withCurves || parser.given("curves");

    auto model = take(readZsm(modelPath));
    if (!weights.empty()) {
        auto posed = poseWithExpressions(model, expressionsPath, weights);
        if (!posed) throw Failure(posed.error().message + " (nothing written)");
        model = std::move(*posed);
    }
    std::vector<int> ids;
    if (parser.given("surfaces")) {
        auto selection = parseSurfaceSelection(model, surfaceList);
        if (!selection) throw UsageError("--surfaces: " + selection.error().message);
        ids = *selection;
    } else {
        for (const SurfaceFeature& f : model.features) ids.push_back(f.id);
    }
    std::optional<CurveModel> curves;
    if (withCurves) {
        const std::string path = curvesPath.empty() ? besideModel(modelPath) : curvesPath;
        auto read = readZcm(path);
        if (!read)
            throw Failure(
                read.error().message +
                (curvesPath.empty() ? " (--with-curves reads the ZCM beside the model; give --curves FILE.zcm)" : ""));
        curves = std::move(*read);
    }
    auto prepared = prepareCadExport(model, ids, curves ? &*curves : nullptr);
    if (!prepared) throw Failure(modelPath + ": " + prepared.error().message + " (nothing written)");

    // Format everything first, so that an error leaves no file behind.
    std::vector<Output> outputs;
    const std::string counts =
        std::to_string(prepared->surfaces.size()) + " surfaces, " + std::to_string(prepared->curves.size()) + " curves";
    const auto add = [&](const std::string& path, auto format, const std::string& what) {
        if (path.empty()) return;
        CadExport cad = *prepared;
        cad.fileName = baseName(path);
        cad.timestamp = currentUtcTimestamp();
        auto text = format(cad);
        if (!text) throw Failure(path + ": " + text.error().message + " (nothing written)");
        outputs.push_back({path, std::move(*text), what + ", " + counts});
    };
    add(stepPath, formatStep, "STEP AP214");
    add(igesPath, formatIges, "IGES 5.3");
    add(objNurbsPath, formatObjNurbs, "OBJ free-form");
    if (!objPath.empty()) {
        auto mesh = formatObjMesh(selectedModel(model, ids), points);
        if (!mesh) throw Failure(objPath + ": " + mesh.error().message + " (nothing written)");
        outputs.push_back({objPath, std::move(*mesh),
                           std::to_string(ids.size()) + " surfaces, " + std::to_string(points) + " x " +
                               std::to_string(points) + " points each"});
    }
    for (const Output& out : outputs) {
        check(writeFileAtomically(out.path, out.text));
        std::printf("wrote %s: %s\n", out.path.c_str(), out.summary.c_str());
    }
    return 0;
}

}  // namespace mf::cli
