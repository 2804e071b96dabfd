// The generic face's 53 expression units (assets/expressions.zex) against the ICT-FaceKit shapes
// they were fitted to (assets/third_party/ict-face/expressions_displacements.txt).

#include "core/util/atomic_file.h"
#include "core/io/expression_file.h"
#include "core/mesh/scan_displacements.h"
#include "core/io/zsm.h"
#include "core/model/arkit_names.h"
#include "core/model/expression_pose.h"
#include "core/model/generic_expressions.h"
#include "core/model/shared_points.h"
#include "core/nurbs/knot_ops.h"
#include "tests/core/model/generic_face_inputs.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <filesystem>

using namespace mf;

namespace {

const std::string& kAssets = test::kAssetsDir;

struct Fixture {
    SurfaceModel model;
    GenericSurfaces built;
    ScanDisplacements shapes;
    GenericExpressions fitted;
};

// Fitted once per test process (a few seconds): the committed model and shapes, the surfaces'
// seams from the committed curves and topology.
const Fixture& fixture() {
    static const Fixture f = [] {
        const test::GenericFaceInputs& in = test::genericFaceInputs();
        auto model = readZsm(kAssets + "/generic_face.zsm");
        if (!model) FAIL(model.error().message);
        auto curves = buildGenericCurves(in.scan, in.segmentation);
        if (!curves) FAIL(curves.error().message);
        auto topology = readFaceTopology(kAssets + "/generic_face_surfaces.txt", in.landmarks, in.segmentation);
        if (!topology) FAIL(topology.error().message);
        auto built = buildGenericSurfaces(*curves, *topology);
        if (!built) FAIL(built.error().message);
        auto shapes = readScanDisplacements(kAssets + "/third_party/ict-face/expressions_displacements.txt");
        if (!shapes) FAIL(shapes.error().message);
        auto fitted = fitGenericExpressions(*model, *built, in.scan, *shapes);
        if (!fitted) FAIL(fitted.error().message);
        return Fixture{std::move(*model), std::move(*built), std::move(*shapes), std::move(*fitted)};
    }();
    return f;
}

const ExpressionUnit& unit(const std::string& name) {
    const int k = fixture().fitted.set.findUnit(name);
    REQUIRE(k >= 0);
    return fixture().fitted.set.units[static_cast<size_t>(k)];
}

}  // namespace

TEST_CASE("generic expressions: the committed file is build-expressions' output", "[model][expressions][assets]") {
    auto text = formatExpressions(fixture().fitted.set, fixture().model);
    REQUIRE(text.ok());
    auto committed = readTextFile(kAssets + "/expressions.zex");
    REQUIRE(committed.ok());
    // Else: mimicface build-expressions --displacements assets/third_party/ict-face/expressions_displacements.txt
    //       --out assets/expressions.zex (README, "Expressions").
    CHECK(*committed == *text);
}

TEST_CASE("generic expressions: the committed shapes are the ICT OBJ files' displacements",
          "[model][expressions][assets]") {
#ifdef MIMICFACE_ICT_EXPRESSIONS_DIR
    const std::string dir = MIMICFACE_ICT_EXPRESSIONS_DIR;
    const ScanDisplacements& committed = fixture().shapes;
    std::vector<ObjMesh> meshes;
    std::vector<ExpressedScan> expressed;
    for (const ScanShape& s : committed.shapes) {
        auto mesh = readObj(dir + "/" + s.name + ".obj");
        REQUIRE(mesh.ok());
        meshes.push_back(std::move(*mesh));
    }
    for (size_t k = 0; k < meshes.size(); ++k) expressed.push_back({committed.shapes[k].name, meshes[k].vertices});
    auto fromObjs = scanDisplacementsFrom(test::genericFaceInputs().scan.vertices, expressed,
                                          genericDisplacementCoverage(fixture().model, test::genericFaceInputs().scan));
    REQUIRE(fromObjs.ok());
    CHECK(fromObjs->covered == committed.covered);
    for (size_t k = 0; k < committed.shapes.size(); ++k) {
        INFO(committed.shapes[k].name);
        CHECK(fromObjs->shapes[k].steps == committed.shapes[k].steps);
    }
#else
    WARN("the ICT-FaceKit OBJ files are not here (../shared); the committed shapes are not compared with them");
#endif
}

TEST_CASE("generic expressions: 53 ARKit-named units, every one reproducing its scan shape",
          "[model][expressions][assets]") {
    const GenericExpressions& fitted = fixture().fitted;
    REQUIRE(fitted.set.units.size() == 53);
    CHECK(fitted.vertices > 4500);  // of the scan's 9,409: the face region
    std::vector<double> rms;
    for (size_t k = 0; k < fitted.set.units.size(); ++k) {
        const ExpressionFitStats& s = fitted.stats[k];
        INFO(fitted.set.units[k].name << ": RMS " << s.rms << " cm, max " << s.max << " cm at vertex "
                                      << s.worstVertex);
        CHECK(std::string(arkitUnits()[k].unit) == fitted.set.units[k].name);
        // The stated bounds (README): RMS <= 0.012 cm and max <= 0.16 cm for every unit; the worst
        // are the blinks (the eyes' surfaces hold few scan vertices).
        CHECK(s.rms <= 0.012);
        CHECK(s.max <= 0.16);
        // The expressed vertices are nearly as near the expressed face as the neutral ones are to the neutral face.
        CHECK(s.expressedRms <= fitted.neutralRms + 0.005);
        rms.push_back(s.rms);
    }
    std::sort(rms.begin(), rms.end());
    CHECK(rms[rms.size() / 2] <= 0.002);  // median
}

TEST_CASE("generic expressions: expressed faces stay watertight", "[model][expressions][assets]") {
    const Fixture& f = fixture();
    // Copies of a shared control point carry one delta in every unit.
    const SharedPoints shared = SharedPoints::find(&f.model, nullptr);
    for (const ExpressionUnit& u : f.fitted.set.units)
        for (int l = 0; l < shared.logicalCount(); ++l) {
            const auto copies = shared.copies(l);
            for (const ControlPointRef& c : copies) {
                const int cols = f.model.features[static_cast<size_t>(c.feature)].surface.cols;
                const int first = f.model.features[static_cast<size_t>(copies[0].feature)].surface.cols;
                if (u.surfaceDeltas[static_cast<size_t>(c.feature)][static_cast<size_t>(c.row * cols + c.col)] !=
                    u.surfaceDeltas[static_cast<size_t>(copies[0].feature)]
                                   [static_cast<size_t>(copies[0].row * first + copies[0].col)])
                    FAIL(u.name << ": copies of logical point " << l << " move differently");
            }
        }
    // G0 along all 49 shared edges, every unit at weight 1 (the neutral face: 6e-15 cm; bound 1e-9 cm).
    auto gap = largestExpressedGap(f.built, f.model, f.fitted.set);
    REQUIRE(gap.ok());
    INFO("largest gap " << gap->gap << " cm in "
                        << f.fitted.set.units[static_cast<size_t>(std::max(gap->unit, 0))].name);
    CHECK(gap->gap <= 1e-9);
    // And a blend of many units at once.
    std::vector<ExpressionWeight> weights;
    for (const ExpressionUnit& u : f.fitted.set.units) weights.push_back({u.name, 0.6});
    auto face = poseFace(f.model, f.fitted.set, weights);
    REQUIRE(face.ok());
    GenericSurfaces posed = f.built;
    posed.model = *face;
    double worst = 0;
    for (const SharedEdge& e : sharedEdges(posed)) worst = std::max(worst, e.gap);
    CHECK(worst <= 1e-9);
}

TEST_CASE("generic expressions: jawOpen moves the chin and lower lip down by the scan's displacement",
          "[model][expressions][assets]") {
    const Fixture& f = fixture();
    const int k = f.fitted.set.findUnit("jawOpen");
    const std::vector<glm::dvec3> scan = f.shapes.displacements(static_cast<size_t>(k));
    const auto feet = mapScanToSurfaces(f.model, test::genericFaceInputs().scan.vertices,
                                        vertexNormals(test::genericFaceInputs().scan));
    for (SurfaceFeatureID s : {sfLeftLowerJaw, sfRightLowerJaw, sfLowerLip}) {
        INFO(featureName(s));
        double scanDown = 0, n = 0, controlDown = 0;
        for (const ScanFoot& foot : feet)
            if (foot.surface == s) scanDown += scan[static_cast<size_t>(foot.vertex)].y, n += 1;
        const DeltaNet& net = unit("jawOpen").surfaceDeltas[static_cast<size_t>(s)];
        for (const glm::dvec4& d : net) controlDown += d.y;
        scanDown /= n, controlDown /= static_cast<double>(net.size());
        // The scan's chin and lower lip drop ~1.8 cm on average; the control points follow (0.6 to 1.5 times as far).
        CHECK(scanDown < -1.5);
        CHECK(controlDown < 0.6 * scanDown);
        CHECK(controlDown > 1.5 * scanDown);
    }
    // The chin point (Multi-PIE landmark 8, on the chin profile) moves as the scan's does, to 0.1 cm.
    const int chin = test::genericFaceInputs().landmarks[8];
    for (const ScanFoot& foot : feet)
        if (foot.vertex == chin) {
            const Surface<double>& s = f.model.features[static_cast<size_t>(foot.surface)].surface;
            Surface<double> moved = s;
            const DeltaNet& net = unit("jawOpen").surfaceDeltas[static_cast<size_t>(foot.surface)];
            for (size_t c = 0; c < net.size(); ++c) moved.controlPoints[c] += Vec4<double>(glm::dvec3(net[c]), 0.0);
            const glm::dvec3 d = surfacePoint(moved, foot.u, foot.v) - surfacePoint(s, foot.u, foot.v);
            INFO("chin moves " << d.x << " " << d.y << " " << d.z << ", the scan "
                               << scan[static_cast<size_t>(chin)].y);
            CHECK(glm::distance(d, scan[static_cast<size_t>(chin)]) < 0.1);
            CHECK(d.y < -2.5);
        }
    // Units act where they should: eyeBlink_L (the subject's left, +x) closes the generic face's right eye.
    double left = 0, right = 0;
    for (const glm::dvec4& d : unit("eyeBlink_L").surfaceDeltas[sfRightEye]) right = std::min(right, d.y);
    for (const glm::dvec4& d : unit("eyeBlink_L").surfaceDeltas[sfLeftEye]) left = std::min(left, d.y);
    CHECK(right < -0.3);
    CHECK(left == 0);
}

TEST_CASE("generic expressions: lip vertices are mapped to the lip on their side of the mouth",
          "[model][expressions][assets]") {
    const Fixture& f = fixture();
    const ObjMesh& scan = test::genericFaceInputs().scan;
    const std::vector<glm::dvec3> jaw = f.shapes.displacements(static_cast<size_t>(f.fitted.set.findUnit("jawOpen")));
    auto largestDrop = [&](const std::vector<ScanFoot>& feet, SurfaceFeatureID s) {
        double drop = 0;
        for (const ScanFoot& foot : feet)
            if (foot.surface == s) drop = std::min(drop, jaw[static_cast<size_t>(foot.vertex)].y);
        return drop;
    };
    // The nearest surface alone gives the upper lip vertices of the scan's lower lip, which drop
    // over a centimetre in jawOpen (measured 1.2 cm; 3.5 cm on the face before its lips were
    // fitted as one patch).
    std::vector<ScanFoot> feet = mapScanToSurfaces(f.model, scan.vertices, vertexNormals(scan));
    CHECK(largestDrop(feet, sfUpperLip) < -1.0);
    const std::vector<SurfaceSeam> seams = surfaceSeams(f.built.boundaries);
    OpenLine line{sfUpperLip, sfLowerLip, {}, {}};
    for (const SurfaceSeam& s : seams) {
        if ((s.a == sfUpperLip && s.b == sfLowerLip) || (s.a == sfLowerLip && s.b == sfUpperLip)) continue;
        if (s.a == sfUpperLip) line.besideA.push_back(s.b);
        if (s.b == sfUpperLip) line.besideA.push_back(s.a);
        if (s.a == sfLowerLip) line.besideB.push_back(s.b);
        if (s.b == sfLowerLip) line.besideB.push_back(s.a);
    }
    separateAlongOpenLine(feet, f.model, scan, vertexNormals(scan), line);
    CHECK(largestDrop(feet, sfUpperLip) > -1.5);
    CHECK(largestDrop(feet, sfLowerLip) < -3.0);
}

TEST_CASE("generic expressions: an opening mouth line parts the lips and keeps every other seam closed",
          "[model][expressions][assets]") {
    const Fixture& f = fixture();
    ExpressionFitOptions options = genericExpressionFitOptions();
    options.partingLines = {{sfUpperLip, sfLowerLip, true}};
    const std::vector<SurfaceSeam> seams = surfaceSeams(f.built.boundaries);
    auto fitter = ExpressionFitter::create(f.model, seams, test::genericFaceInputs().scan, options);
    REQUIRE(fitter.ok());
    const int k = f.fitted.set.findUnit("jawOpen");
    auto open = fitter->fit("jawOpen", f.shapes.displacements(static_cast<size_t>(k)));
    REQUIRE(open.ok());
    CHECK(open->stats.rms < f.fitted.stats[static_cast<size_t>(k)].rms);  // 0.019 vs 0.027 cm
    ExpressionSet set{{}, {open->unit}};
    const ExpressionWeight w{"jawOpen", 1.0};
    GenericSurfaces posed = f.built;
    posed.model = *poseFace(f.model, set, std::span(&w, 1));
    for (const SharedEdge& e : sharedEdges(posed)) {
        const bool mouth = (e.a == sfUpperLip && e.b == sfLowerLip) || (e.a == sfLowerLip && e.b == sfUpperLip);
        INFO(featureName(e.a) << " / " << featureName(e.b) << ": " << e.gap);
        if (mouth)
            CHECK(e.gap > 0.5);  // the lips part
        else
            CHECK(e.gap <= 1e-9);
    }
}

TEST_CASE("generic expressions: a knot across each lip beside the mouth line lets the closed line follow the lips",
          "[model][expressions][assets]") {
    // With one cubic span across each lip, a closed mouth line could not follow the scan's lips
    // where they part: in jawOpen the upper lip's rim (0.068 in v above the line) drops 0.25 cm,
    // the lower lip's (0.046 below) 3.5 cm, and the cubic rang across the whole lip (0.064 cm
    // RMS). The generic face has one knot in each lip 0.06 from the line, inserted after the
    // neutral fit; the surfaces built before the fit have not, and the fit accepts the refinement.
    const Fixture& f = fixture();
    for (const auto& [id, knot] : {std::pair{sfUpperLip, 0.56}, std::pair{sfLowerLip, 0.44}}) {
        CHECK(knotMultiplicity<double>(f.model.features[static_cast<size_t>(id)].surface.knotsV, knot) == 1);
        CHECK(knotMultiplicity<double>(f.built.model.features[static_cast<size_t>(id)].surface.knotsV, knot) == 0);
    }
    for (const char* name : {"jawOpen", "mouthClose"}) {
        const ExpressionFitStats& s = f.fitted.stats[static_cast<size_t>(f.fitted.set.findUnit(name))];
        INFO(name << ": RMS " << s.rms << " cm, max " << s.max << " cm");
        CHECK(s.rms <= 0.006);  // measured 0.0050 for both
        CHECK(s.max <= 0.08);
    }
    // A model whose boundary is not the built one's is still refused.
    SurfaceModel moved = f.model;
    Surface<double>& lip = moved.features[sfUpperLip].surface;
    lip.at(17, lip.cols - 1).y += 0.01;
    ScanDisplacements one = f.shapes;
    std::erase_if(one.shapes, [](const ScanShape& s) { return s.name != "jawOpen"; });
    CHECK_FALSE(fitGenericExpressions(moved, f.built, test::genericFaceInputs().scan, one).ok());
}
