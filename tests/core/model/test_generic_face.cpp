#include "core/util/atomic_file.h"
#include "core/io/landmarks.h"
#include "core/mesh/obj_mesh.h"
#include "core/io/zcm.h"
#include "core/model/generic_face.h"
#include "core/nurbs/knot_ops.h"
#include "tests/core/model/generic_face_inputs.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <set>

using namespace mf;

namespace {

const std::string& kAssets = test::kAssetsDir;
const test::GenericFaceInputs& inputs() {
    return test::genericFaceInputs();
}

}  // namespace

// The committed ZCM's bytes are checked with the surfaces (test_generic_surfaces.cpp): its curves
// carry the surfaces' boundary knots. Here: they are the reverse computation's curves.
TEST_CASE("generic face: 34 curves of table 5.3, each through its data points to 1e-9 cm",
          "[model][generic-face][assets]") {
    auto built = buildGenericCurves(inputs().scan, inputs().segmentation);
    if (!built) FAIL(built.error().message);
    auto model = readZcm(kAssets + "/generic_face.zcm");  // the committed asset itself
    if (!model) FAIL(model.error().message);
    REQUIRE(model->features.size() == static_cast<size_t>(kCurveFeatureCount));
    for (int id = 0; id < kCurveFeatureCount; ++id) {
        INFO("curve " << id << " " << featureName(CurveFeatureID{id}));
        const CurveFeature& f = model->features[static_cast<size_t>(id)];
        CHECK(f.description == featureDescription(CurveFeatureID{id}));
        CHECK(f.curve.degree == 3);
        const GenericCurve& data = built->curves[static_cast<size_t>(id)];
        const Curve<double>& computed = built->model.features[static_cast<size_t>(id)].curve;
        CHECK(computed.numControlPoints() == static_cast<int>(data.dataPoints.size()) + 2);  // the document's n = m + 2
        // The committed curve is the computed one with knots inserted: every computed knot is
        // there, and the curve has not moved.
        CHECK(mergeKnotVectors<double>(f.curve.knots, computed.knots, 1e-12) == f.curve.knots);
        double moved = 0;
        for (int k = 0; k <= 200; ++k)
            moved = std::max(moved, glm::distance(curvePoint(f.curve, k / 200.0), curvePoint(computed, k / 200.0)));
        CHECK(moved <= 1e-12);
        double worst = 0;
        for (size_t k = 0; k < data.dataPoints.size(); ++k)
            worst = std::max(worst, glm::distance(curvePoint(f.curve, data.parameters[k]), data.dataPoints[k]));
        CHECK(worst <= 1e-9);
        CHECK(data.parameters.front() == 0.0);
        CHECK(data.parameters.back() == 1.0);
        for (const auto& pw : f.curve.controlPoints) CHECK(pw.w == 1.0);
    }
}

TEST_CASE("generic face: every curve ends on a data point of another curve (shared corners)",
          "[model][generic-face][assets]") {
    const auto& seg = inputs().segmentation;
    for (const CurveDataPoints& c : seg) {
        for (int end : {c.vertices.front(), c.vertices.back()}) {
            INFO("curve " << c.id << " " << c.name << " end vertex " << end);
            bool shared = false;
            for (const CurveDataPoints& other : seg)
                if (other.id != c.id &&
                    std::find(other.vertices.begin(), other.vertices.end(), end) != other.vertices.end())
                    shared = true;
            CHECK(shared);
        }
    }
}

TEST_CASE("generic face: the scan's bad vertex references are refused", "[model][generic-face]") {
    std::vector<CurveDataPoints> seg = inputs().segmentation;
    seg[5].vertices.push_back(1'000'000);
    CHECK(buildGenericCurves(inputs().scan, seg).error().message == "curve 5: vertex 1000000 is outside the scan");
    seg.pop_back();
    CHECK(buildGenericCurves(inputs().scan, seg).error().message == "the segmentation has 33 curves, expected 34");
}
