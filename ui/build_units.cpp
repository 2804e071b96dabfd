#include "ui/build_units.h"

#include "core/io/landmarks.h"
#include "core/io/zsm.h"
#include "core/mesh/obj_mesh.h"
#include "core/mesh/scan_displacements.h"
#include "core/model/generic_expressions.h"
#include "core/model/generic_face.h"
#include "core/model/generic_surfaces.h"
#include "core/model/segmentation.h"
#include "core/model/surface_topology.h"
#include "core/util/text_reader.h"
#include "ui/cli/args.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace mf::cli {
namespace {

// The shapes of DIR/*.obj (named by their file names, sorted), as displacements of the neutral
// scan over the face region.
Result<ScanDisplacements> shapesFromObjs(const std::string& dir, const SurfaceModel& model, const ObjMesh& neutral) {
    std::vector<std::filesystem::path> paths;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
        if (entry.path().extension() == ".obj") paths.push_back(entry.path());
    if (ec) return Error{dir + ": cannot list the folder: " + ec.message()};
    if (paths.empty()) return Error{dir + ": no .obj files"};
    std::sort(paths.begin(), paths.end());
    std::vector<ObjMesh> meshes;
    for (const auto& path : paths) {
        auto mesh = readObj(path.string());
        if (!mesh) return mesh.error();
        if (!text::isName(path.stem().string()))
            return Error{path.string() + ": the file name must be a unit name (" + text::kNameRule + ")"};
        meshes.push_back(std::move(*mesh));
    }
    std::vector<ExpressedScan> expressed;
    for (size_t k = 0; k < paths.size(); ++k) expressed.push_back({paths[k].stem().string(), meshes[k].vertices});
    return scanDisplacementsFrom(neutral.vertices, expressed, genericDisplacementCoverage(model, neutral));
}

}  // namespace

int runBuildUnits(CommandArgs args, const UnitsCommand& command) {
    std::string scanDir, displacementsPath, modelPath = "assets/generic_face.zsm", out,
                                            scanPath = "assets/third_party/ict-face/neutral_face.obj",
                                            landmarksPath = "assets/third_party/ict-face/landmarks.json",
                                            curvesPath = "assets/generic_face_curves.txt",
                                            surfacesPath = "assets/generic_face_surfaces.txt", writeDisplacements;
    ArgParser parser(command.name, command.summary);
    parser.option("scan-dir", "DIR", "folder of " + command.shapes + " NAME.obj", &scanDir);
    parser.option("displacements", "FILE", "the shapes as a displacement file instead", &displacementsPath);
    parser.option("write-displacements", "FILE", "with --scan-dir: also write the shapes as a displacement file",
                  &writeDisplacements);
    parser.option("model", "ZSM", "the surface model (default assets/generic_face.zsm)", &modelPath);
    parser.option("out", "FILE", "the units file to write (required)", &out);
    parser.option("scan", "OBJ", "the neutral scan (default assets/third_party/ict-face/neutral_face.obj)", &scanPath);
    parser.option("landmarks", "FILE", "its landmarks (default assets/third_party/ict-face/landmarks.json)",
                  &landmarksPath);
    parser.option("curves", "FILE", "the segmentation (default assets/generic_face_curves.txt)", &curvesPath);
    parser.option("surfaces", "FILE", "the surface topology (default assets/generic_face_surfaces.txt)", &surfacesPath);
    if (auto exit = parser.parse(args)) return *exit;
    if (scanDir.empty() == displacementsPath.empty())
        throw UsageError("give one of --scan-dir DIR and --displacements FILE");
    if (!writeDisplacements.empty() && scanDir.empty()) throw UsageError("--write-displacements needs --scan-dir");
    if (out.empty()) throw UsageError("--out FILE is required");

    const SurfaceModel model = take(readZsm(modelPath));
    const ObjMesh scan = take(readObj(scanPath));
    const auto landmarks = take(readLandmarks(landmarksPath));
    const auto segmentation =
        take(readCurveSegmentation(curvesPath, landmarks, static_cast<int>(scan.vertices.size())));
    const auto curves = take(buildGenericCurves(scan, segmentation));
    const auto topology = take(readFaceTopology(surfacesPath, landmarks, segmentation));
    const GenericSurfaces built = take(buildGenericSurfaces(curves, topology));

    ScanDisplacements shapes =
        take(scanDir.empty() ? readScanDisplacements(displacementsPath) : shapesFromObjs(scanDir, model, scan));
    if (!writeDisplacements.empty()) {
        shapes.comments = command.shapeComments;
        check(writeScanDisplacements(writeDisplacements, shapes));
        std::printf("wrote %s: %zu shapes over %zu vertex ranges\n", writeDisplacements.c_str(), shapes.shapes.size(),
                    shapes.covered.size());
    }
    const GenericExpressions fitted = take(command.fit(model, built, scan, shapes));
    check(command.write(out, fitted.set, model));

    std::printf("%zu scan vertices on the face; their distance to the neutral face: RMS %.4f cm, max %.4f cm\n",
                fitted.vertices, fitted.neutralRms, fitted.neutralMax);
    std::printf("%-18s %9s %9s %7s %13s %13s %7s\n", "unit", "RMS (cm)", "max (cm)", "vertex", "expressed RMS",
                "expressed max", "points");
    std::vector<double> rms, max;
    for (size_t k = 0; k < fitted.stats.size(); ++k) {
        const ExpressionFitStats& s = fitted.stats[k];
        std::printf("%-18s %9.4f %9.4f %7d %13.4f %13.4f %7d\n", fitted.set.units[k].name.c_str(), s.rms, s.max,
                    s.worstVertex, s.expressedRms, s.expressedMax, s.movedPoints);
        rms.push_back(s.rms), max.push_back(s.max);
    }
    std::sort(rms.begin(), rms.end()), std::sort(max.begin(), max.end());
    const ExpressedGap gap = take(largestExpressedGap(built, model, fitted.set));
    std::printf(
        "wrote %s: %zu units; fit error RMS median %.4f cm, worst %.4f cm; max median %.4f cm, worst %.4f cm; "
        "largest G0 gap at weight 1 %.2g cm\n",
        out.c_str(), fitted.set.units.size(), rms[rms.size() / 2], rms.back(), max[max.size() / 2], max.back(),
        gap.gap);
    return 0;
}

}  // namespace mf::cli
