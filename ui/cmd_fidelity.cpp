// mimicface fidelity: how closely a surface model follows a scan (closest-point distances over the
// modelled region) and how well its surfaces join (G0 gaps, G1 normal jumps along shared
// boundaries); the measures are core/model/fidelity.h's.

#include "core/util/atomic_file.h"
#include "core/mesh/obj_mesh.h"
#include "core/io/zsm.h"
#include "core/model/fidelity.h"
#include "core/model/scan_cavities.h"
#include "ui/cli/args.h"
#include "ui/cli/json.h"
#include "ui/commands.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace mf::cli {
namespace {

// The ICT scan the generic face is built from, beside the generic face in assets/.
std::string defaultScan() {
    return (std::filesystem::path(MIMICFACE_GENERIC_FACE_ZSM).parent_path() / "third_party/ict-face/neutral_face.obj")
        .string();
}


std::string surfaceName(const SurfaceModel& model, int id) {
    return id >= 0 && static_cast<size_t>(id) < model.features.size()
               ? model.features[static_cast<size_t>(id)].description
               : "-";
}

void writeJson(const SurfaceModel& model, const ScanFidelity& scan, const BoundaryContinuity& edges, double seconds) {
    JsonWriter json;
    json.beginObject();
    json.key("rms_cm").value(scan.rms).key("max_cm").value(scan.max).key("p95_cm").value(scan.p95);
    json.key("max_vertex").value(scan.maxVertex).key("max_surface").value(scan.maxSurface);
    json.key("g0_max_cm")
        .value(edges.g0Max)
        .key("g1_max_deg")
        .value(edges.g1MaxDeg)
        .key("g1_median_deg")
        .value(edges.g1MedianDeg);
    json.key("vertices_total").value(scan.verticesTotal).key("vertices_used").value(scan.verticesUsed);
    json.key("excluded").beginObject();
    json.key("beyond_boundary").value(scan.excludedBeyondBoundary).key("normal_disagrees").value(scan.excludedNormal);
    json.key("too_far").value(scan.excludedFar).key("no_normal").value(scan.excludedNoNormal);
    json.key("cavity").value(scan.excludedCavity);
    json.endObject();
    json.key("surfaces").beginArray();
    for (size_t i = 0; i < scan.surfaces.size(); ++i) {
        const SurfaceScanFidelity& s = scan.surfaces[i];
        json.beginObject().key("id").value(static_cast<int>(i)).key("name").value(model.features[i].description);
        json.key("vertices").value(s.vertices).key("rms_cm").value(s.rms).key("max_cm").value(s.max).endObject();
    }
    json.endArray();
    json.key("boundary_samples").value(edges.samples).key("shared_samples").value(edges.sharedSamples);
    json.key("shared_boundaries").beginArray();
    for (const SharedBoundaryPair& p : edges.pairs) {
        json.beginObject().key("a").value(p.a).key("b").value(p.b).key("samples").value(p.samples);
        json.key("g0_max_cm")
            .value(p.maxGap)
            .key("g1_max_deg")
            .value(p.maxAngleDeg)
            .key("g1_median_deg")
            .value(p.medianAngleDeg);
        json.key("opposite_orientation").value(p.oppositeOrientation).endObject();
    }
    json.endArray();
    json.key("seconds").value(seconds);
    std::puts(json.endObject().str().c_str());
}

void writeText(const SurfaceModel& model, const ScanFidelity& scan, const BoundaryContinuity& edges,
               const ScanFidelityOptions& scanOptions, const BoundaryContinuityOptions& edgeOptions, double seconds) {
    std::printf("scan distance to the surfaces (closest point), %d of %d vertices in the modelled region:\n",
                scan.verticesUsed, scan.verticesTotal);
    if (scan.verticesUsed == 0)
        std::printf("  no vertex lies in the modelled region\n");
    else
        std::printf(
            "  RMS %.4f cm (target <= 0.05), max %.4f cm (target <= 0.3) at vertex %d on surface %d \"%s\", 95th "
            "percentile "
            "%.4f cm\n",
            scan.rms, scan.max, scan.maxVertex, scan.maxSurface, surfaceName(model, scan.maxSurface).c_str(), scan.p95);
    std::printf(
        "  left out: %d beyond every surface's boundary, %d whose normal disagrees, %d farther than %g cm, %d without "
        "a normal, %d in cavities\n",
        scan.excludedBeyondBoundary, scan.excludedNormal, scan.excludedFar, scanOptions.mapping.maxDistance,
        scan.excludedNoNormal, scan.excludedCavity);
    std::printf("  per surface:  id  vertices   RMS cm   max cm  name\n");
    for (size_t i = 0; i < scan.surfaces.size(); ++i) {
        const SurfaceScanFidelity& s = scan.surfaces[i];
        std::printf("               %3zu  %8d  %7.4f  %7.4f  %s\n", i, s.vertices, s.rms, s.max,
                    model.features[i].description.c_str());
    }
    std::printf(
        "shared boundaries (%d of %d boundary samples within %g cm of another surface's boundary, %zu surface "
        "pairs):\n",
        edges.sharedSamples, edges.samples, edgeOptions.touchingDistance, edges.pairs.size());
    std::printf("  G0 largest gap %.3g cm (target <= 1e-9)\n", edges.g0Max);
    std::printf("  G1 normal-angle jump: max %.2f deg, median %.2f deg\n", edges.g1MaxDeg, edges.g1MedianDeg);
    std::vector<SharedBoundaryPair> worst = edges.pairs;
    std::sort(worst.begin(), worst.end(), [](const auto& x, const auto& y) { return x.maxAngleDeg > y.maxAngleDeg; });
    if (worst.size() > 5) worst.resize(5);
    for (const SharedBoundaryPair& p : worst)
        std::printf("    %2d \"%s\" | %2d \"%s\": max %.2f deg, median %.2f deg over %d samples%s\n", p.a,
                    surfaceName(model, p.a).c_str(), p.b, surfaceName(model, p.b).c_str(), p.maxAngleDeg,
                    p.medianAngleDeg, p.samples, p.oppositeOrientation ? " (oriented oppositely)" : "");
    std::printf("measured in %.2f s\n", seconds);
}

}  // namespace

int runFidelity(CommandArgs args) {
    std::string modelPath, scanPath = defaultScan(), maxDistance = "2", touching = "0.01", samples = "64",
                           threads = "0", distancesPath, cavityDepth = "2";
    bool json = false;
    ArgParser parser(
        "fidelity",
        "Measures a ZSM surface model against a scan and itself. Scan: the distance from each scan vertex\n"
        "in the modelled region to its closest point on the surfaces (grid search, then Gauss-Newton;\n"
        "not the nearest sample): RMS and max, overall and per surface. The modelled region: vertices\n"
        "whose closest point on some surface lies inside its domain (on its boundary only within\n"
        "0.01 cm), within --max-distance, where the vertex normal is within 60 degrees of the surface\n"
        "normal, and not in a cavity (nostrils, the lips' slit: --cavity-depth); the others are counted\n"
        "by reason. Boundaries: each surface's four boundary curves are sampled (--samples per side); a\n"
        "sample within --touching of another surface's boundary\n"
        "(closest point) lies on a shared boundary. G0: the largest gap there; G1: the largest and\n"
        "median angle between the two surfaces' unit normals, the neighbour's normal reversed where its\n"
        "boundary loop shows it is oriented oppositely (0..180 degrees).\n"
        "MODEL defaults to the generic face, " +
            std::string(MIMICFACE_GENERIC_FACE_ZSM) + ".");
    parser.positional("MODEL", "a .zsm surface model (default: the generic face)", &modelPath, false);
    parser.option("scan", "OBJ", "the scan mesh (default " + defaultScan() + ")", &scanPath);
    parser.option("max-distance", "CM", "farthest a vertex may be from its surface and count (default 2)",
                  &maxDistance);
    parser.option("touching", "CM", "boundary samples this close count as shared (default 0.01)", &touching);
    parser.option("samples", "N", "boundary samples per surface side, 1..4096 (default 64)", &samples);
    parser.option("threads", "N", "threads for the scan mapping, 0 = all cores (default 0)", &threads);
    parser.option("cavity-depth", "CM",
                  "leave out vertices in cavities (nostrils, the lips' slit): the ray along the normal meets the\n"
                  "scan within CM; 0 keeps them (default 2)",
                  &cavityDepth);
    parser.option("distances", "CSV", "also write each used vertex's distance: vertex,surface,distance_cm",
                  &distancesPath);
    parser.flag("json", "print the figures as JSON", &json);
    if (auto exit = parser.parse(args)) return *exit;
    ScanFidelityOptions scanOptions;
    BoundaryContinuityOptions edgeOptions;
    double depth = 2;
    scanOptions.mapping.maxDistance = parseDouble(maxDistance, "--max-distance");
    if (!(scanOptions.mapping.maxDistance > 0)) throw UsageError("--max-distance: expected a positive distance");
    edgeOptions.touchingDistance = parseDouble(touching, "--touching");
    if (!(edgeOptions.touchingDistance > 0)) throw UsageError("--touching: expected a positive distance");
    edgeOptions.samplesPerSide = static_cast<int>(parseInteger(samples, "--samples", 1, 4096));
    scanOptions.threads = static_cast<int>(parseInteger(threads, "--threads", 0, 256));
    depth = parseDouble(cavityDepth, "--cavity-depth");
    if (!(depth >= 0)) throw UsageError("--cavity-depth: expected a distance >= 0");
    if (modelPath.empty()) modelPath = MIMICFACE_GENERIC_FACE_ZSM;

    const auto start = std::chrono::steady_clock::now();
    auto model = readZsm(modelPath);
    if (!model) throw Failure(model.error().message);
    auto scan = readObj(scanPath);
    if (!scan) throw Failure(scan.error().message);
    const std::vector<glm::dvec3> normals = vertexNormals(*scan);
    const std::vector<char> cavities = cavityVertices(*scan, normals, depth);
    const ScanFidelity scanFidelity = measureScanFidelity(*model, scan->vertices, normals, scanOptions, cavities);
    const BoundaryContinuity edges = measureBoundaryContinuity(*model, edgeOptions);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!distancesPath.empty()) {
        std::string csv = "vertex,surface,distance_cm\n";
        char line[96];
        for (const auto& d : scanFidelity.distances) {
            std::snprintf(line, sizeof line, "%d,%d,%.9g\n", d.vertex, d.surface, d.distance);
            csv += line;
        }
        if (Status s = writeFileAtomically(distancesPath, csv); !s) throw Failure(s.message());
    }
    if (json)
        writeJson(*model, scanFidelity, edges, seconds);
    else
        writeText(*model, scanFidelity, edges, scanOptions, edgeOptions, seconds);
    return 0;
}

}  // namespace mf::cli
