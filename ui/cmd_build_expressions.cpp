// mimicface build-expressions: the generic face's expression units from the ICT-FaceKit's shapes,
// deterministically: the committed assets/expressions.zex is this command's output.

#include "core/io/expression_file.h"
#include "core/io/landmarks.h"
#include "core/mesh/obj_mesh.h"
#include "core/mesh/scan_displacements.h"
#include "core/util/text_reader.h"
#include "core/io/zsm.h"
#include "core/model/generic_expressions.h"
#include "core/model/generic_face.h"
#include "core/model/generic_surfaces.h"
#include "core/model/segmentation.h"
#include "core/model/surface_topology.h"
#include "ui/cli/args.h"
#include "ui/commands.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace mf::cli {
namespace {

// The expression shapes of DIR/*.obj (named by their file names, sorted), as displacements of
// the neutral scan over the face region.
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
            return Error{path.string() + ": the file name must be an expression name (1 to 64 of A-Z a-z 0-9 _ . -)"};
        meshes.push_back(std::move(*mesh));
    }
    std::vector<ExpressedScan> expressed;
    for (size_t k = 0; k < paths.size(); ++k) expressed.push_back({paths[k].stem().string(), meshes[k].vertices});
    auto shapes = scanDisplacementsFrom(neutral.vertices, expressed, genericDisplacementCoverage(model, neutral));
    if (!shapes) return shapes.error();
    shapes->comments = {
        "ICT-FaceKit expression shapes (ICT Face Model Light, MIT License, Copyright (c) 2020 USC Institute for",
        "Creative Technologies; see LICENSE beside this file) as displacements of neutral_face.obj's vertices,",
        "written by mimicface build-expressions --write-displacements from the 53 expression OBJ files.",
        "v VERTEX DX DY DZ: in steps of 1e-4 cm, covered vertices only (the face region, r ranges).",
    };
    return shapes;
}

}  // namespace

int runBuildExpressions(CommandArgs args) {
    std::string scanDir, displacementsPath,
        modelPath = "assets/generic_face.zsm", out, scanPath = "assets/third_party/ict-face/neutral_face.obj",
        landmarksPath = "assets/third_party/ict-face/landmarks.json", curvesPath = "assets/generic_face_curves.txt",
        surfacesPath = "assets/generic_face_surfaces.txt", writeDisplacements;
    ArgParser parser("build-expressions",
                     "Fits the generic face's expression units to expression shapes of its scan: per shape, one\n"
                     "delta per control point of every surface (least squares on the scan's displacements mapped\n"
                     "through the neutral fit's parameters, a small smoothness term, shared boundaries kept\n"
                     "watertight), written to OUT (an expression file, README). The shapes come from the OBJ files\n"
                     "of --scan-dir (the ICT-FaceKit's, same vertex order as the scan) or from a displacement file\n"
                     "(--displacements, e.g. assets/third_party/ict-face/expressions_displacements.txt); both give\n"
                     "identical bytes. Prints each unit's fit error (cm).");
    parser.option("scan-dir", "DIR", "folder of expression shapes NAME.obj", &scanDir);
    parser.option("displacements", "FILE", "the shapes as a displacement file instead", &displacementsPath);
    parser.option("write-displacements", "FILE", "with --scan-dir: also write the shapes as a displacement file",
                  &writeDisplacements);
    parser.option("model", "ZSM", "the surface model (default assets/generic_face.zsm)", &modelPath);
    parser.option("out", "FILE", "the expression file to write, e.g. assets/expressions.zex (required)", &out);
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

    auto model = readZsm(modelPath);
    if (!model) throw Failure(model.error().message);
    auto scan = readObj(scanPath);
    if (!scan) throw Failure(scan.error().message);
    auto landmarks = readLandmarks(landmarksPath);
    if (!landmarks) throw Failure(landmarks.error().message);
    auto segmentation = readCurveSegmentation(curvesPath, *landmarks, static_cast<int>(scan->vertices.size()));
    if (!segmentation) throw Failure(segmentation.error().message);
    auto curves = buildGenericCurves(*scan, *segmentation);
    if (!curves) throw Failure(curves.error().message);
    auto topology = readFaceTopology(surfacesPath, *landmarks, *segmentation);
    if (!topology) throw Failure(topology.error().message);
    auto built = buildGenericSurfaces(*curves, *topology);
    if (!built) throw Failure(built.error().message);

    auto shapes = scanDir.empty() ? readScanDisplacements(displacementsPath) : shapesFromObjs(scanDir, *model, *scan);
    if (!shapes) throw Failure(shapes.error().message);
    if (!writeDisplacements.empty()) {
        if (Status s = writeScanDisplacements(writeDisplacements, *shapes); !s) throw Failure(s.message());
        std::printf("wrote %s: %zu shapes over %zu vertex ranges\n", writeDisplacements.c_str(), shapes->shapes.size(),
                    shapes->covered.size());
    }
    auto fitted = fitGenericExpressions(*model, *built, *scan, *shapes);
    if (!fitted) throw Failure(fitted.error().message);
    if (Status s = writeExpressions(out, fitted->set, *model); !s) throw Failure(s.message());

    std::printf("%zu scan vertices on the face; their distance to the neutral face: RMS %.4f cm, max %.4f cm\n",
                fitted->vertices, fitted->neutralRms, fitted->neutralMax);
    std::printf("%-18s %9s %9s %7s %13s %13s %7s\n", "unit", "RMS (cm)", "max (cm)", "vertex", "expressed RMS",
                "expressed max", "points");
    std::vector<double> rms, max;
    for (size_t k = 0; k < fitted->stats.size(); ++k) {
        const ExpressionFitStats& s = fitted->stats[k];
        std::printf("%-18s %9.4f %9.4f %7d %13.4f %13.4f %7d\n", fitted->set.units[k].name.c_str(), s.rms, s.max,
                    s.worstVertex, s.expressedRms, s.expressedMax, s.movedPoints);
        rms.push_back(s.rms), max.push_back(s.max);
    }
    std::sort(rms.begin(), rms.end()), std::sort(max.begin(), max.end());
    auto gap = largestExpressedGap(*built, *model, fitted->set);
    if (!gap) throw Failure(gap.error().message);
    std::printf(
        "wrote %s: %zu units; fit error RMS median %.4f cm, worst %.4f cm; max median %.4f cm, worst %.4f cm; "
        "largest G0 gap at weight 1 %.2g cm\n",
        out.c_str(), fitted->set.units.size(), rms[rms.size() / 2], rms.back(), max[max.size() / 2], max.back(),
        gap->gap);
    return 0;
}

}  // namespace mf::cli
