// mimicface build-generic: the generic face's curve model (and, with a topology file, its surface
// model) from a real scan, deterministically: the committed assets are this command's output.

#include "core/util/atomic_file.h"
#include "core/io/landmarks.h"
#include "core/mesh/obj_mesh.h"
#include "core/io/png_writer.h"
#include "core/io/zcm.h"
#include "core/io/zsm.h"
#include "core/model/curve_plot.h"
#include "core/model/generic_face.h"
#include "core/model/generic_surfaces.h"
#include "core/model/segmentation.h"
#include "core/model/surface_topology.h"
#include "ui/cli/args.h"
#include "ui/commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace mf::cli {

int runBuildGeneric(CommandArgs args) {
    std::string scanPath, landmarksPath, outDir, curvesPath = "assets/generic_face_curves.txt",
                                                 surfacesPath = "assets/generic_face_surfaces.txt", plotPath;
    ArgParser parser("build-generic",
                     "Builds the generic face from a scan: each of the 34 curve features is reverse-computed\n"
                     "(clamped cubic, chord length, Bessel ends) through its data points, the scan vertices\n"
                     "listed in the segmentation file, and written to DIR/generic_face.zcm. The 21 surface\n"
                     "features are Coons patches of pieces of those curves (the topology file) whose interior\n"
                     "control points are then fitted to the scan by least squares (boundaries fixed), written to\n"
                     "DIR/generic_face.zsm, and the edges along which they meet to DIR/generic_face_edges.txt.\n"
                     "The output depends only on the inputs' contents: rebuilding gives identical bytes.");
    parser.option("scan", "OBJ", "the scan mesh, e.g. assets/third_party/ict-face/neutral_face.obj (required)",
                  &scanPath);
    parser.option("landmarks", "FILE", "its 68 Multi-PIE landmark vertices (landmarks.json, required)", &landmarksPath);
    parser.option("out", "DIR", "output folder, created if missing (required)", &outDir);
    parser.option("curves", "FILE", "the segmentation (default assets/generic_face_curves.txt)", &curvesPath);
    parser.option("surfaces", "FILE", "the surface topology (default assets/generic_face_surfaces.txt)", &surfacesPath);
    parser.option("plot", "PNG", "also write the curves and surfaces projected on the XY plane over the scan",
                  &plotPath);
    if (auto exit = parser.parse(args)) return *exit;
    if (scanPath.empty()) throw UsageError("--scan OBJ is required");
    if (landmarksPath.empty()) throw UsageError("--landmarks FILE is required");
    if (outDir.empty()) throw UsageError("--out DIR is required");

    auto scan = readObj(scanPath);
    if (!scan) throw Failure(scan.error().message);
    auto landmarks = readLandmarks(landmarksPath);
    if (!landmarks) throw Failure(landmarks.error().message);
    for (size_t i = 0; i < landmarks->size(); ++i)
        if (static_cast<size_t>((*landmarks)[i]) >= scan->vertices.size())
            throw Failure(landmarksPath + ": landmark " + std::to_string(i) + " is vertex " +
                        std::to_string((*landmarks)[i]) + ", outside the scan's " +
                        std::to_string(scan->vertices.size()) + " vertices");
    auto segmentation = readCurveSegmentation(curvesPath, *landmarks, static_cast<int>(scan->vertices.size()));
    if (!segmentation) throw Failure(segmentation.error().message);
    auto curves = buildGenericCurves(*scan, *segmentation);
    if (!curves) throw Failure(curves.error().message);

    auto topology = readFaceTopology(surfacesPath, *landmarks, *segmentation);
    if (!topology) throw Failure(topology.error().message);
    auto surfaces = buildGenericSurfaces(*curves, *topology);
    if (!surfaces) throw Failure(surfaces.error().message);
    auto fits = fitGenericSurfaces(*surfaces, *scan);
    if (!fits) throw Failure(fits.error().message);
    const std::vector<SharedEdge> edges = sharedEdges(*surfaces);

    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec) throw Failure(outDir + ": cannot create the folder: " + ec.message());
    const std::string zcmPath = (std::filesystem::path(outDir) / "generic_face.zcm").string();
    if (Status s = writeZcm(zcmPath, surfaces->curves); !s) throw Failure(s.message());
    double worst = 0;
    size_t points = 0;
    for (const GenericCurve& c : curves->curves) worst = std::max(worst, c.maxResidual), points += c.dataPoints.size();
    std::printf("wrote %s: %zu curves through %zu data points, max residual %.3g cm (refined to the surfaces' knots)\n",
                zcmPath.c_str(), curves->model.features.size(), points, worst);

    const std::string zsmPath = (std::filesystem::path(outDir) / "generic_face.zsm").string();
    if (Status s = writeZsm(zsmPath, surfaces->model); !s) throw Failure(s.message());
    const std::string edgesPath = (std::filesystem::path(outDir) / "generic_face_edges.txt").string();
    if (Status s = writeFileAtomically(edgesPath, formatSharedEdges(edges)); !s) throw Failure(s.message());
    double worstGap = 0;
    for (const SharedEdge& e : edges) worstGap = std::max(worstGap, e.gap);
    std::printf("wrote %s: %zu surfaces; %s: %zu shared edges, largest G0 gap %.3g cm\n", zsmPath.c_str(),
                surfaces->model.features.size(), edgesPath.c_str(), edges.size(), worstGap);

    double sum2 = 0;
    size_t used = 0;
    for (const SurfaceRegionFit& f : *fits)
        sum2 += f.rmsAfter * f.rmsAfter * static_cast<double>(f.pointsUsed), used += f.pointsUsed;
    std::printf("fitted the surfaces' interiors to %zu scan vertices: RMS %.3f cm (per patch, before -> after:", used,
                used ? std::sqrt(sum2 / static_cast<double>(used)) : 0.0);
    for (size_t i = 0; i < fits->size(); ++i)
        std::printf(" %zu: %.3f -> %.3f%s", i, (*fits)[i].rmsBefore, (*fits)[i].rmsAfter,
                    (*fits)[i].fitted ? "" : " (not fitted: too few points)");
    std::printf(")\n");

    if (!plotPath.empty()) {
        std::vector<std::vector<glm::dvec3>> data;
        for (const GenericCurve& c : curves->curves) data.push_back(c.dataPoints);
        const CurvePlot plot = plotCurvesXY(curves->model, scan->vertices, data, 900, &surfaces->model);
        if (Status s = writePng(plotPath, plot.width, plot.height, plot.rgba); !s) throw Failure(s.message());
        std::printf("wrote %s (%d x %d)\n", plotPath.c_str(), plot.width, plot.height);
    }
    return 0;
}

}  // namespace mf::cli
