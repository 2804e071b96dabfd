#include "core/model/face_model.h"

#include <catch2/catch.hpp>

using namespace mf;

namespace {
Curve<double> cubicLine() {
    Curve<double> c;
    c.degree = 3;
    c.knots = {0, 0, 0, 0, 1, 1, 1, 1};
    for (int i = 0; i < 4; ++i) c.controlPoints.push_back(homogeneous(Vec3<double>(i, 0, 0), 1.0));
    return c;
}
Surface<double> bilinearPatch() {
    Surface<double> s;
    s.degreeU = s.degreeV = 1;
    s.rows = s.cols = 2;
    s.knotsU = s.knotsV = {0, 0, 1, 1};
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) s.controlPoints.push_back(homogeneous(Vec3<double>(i, j, 0), 1.0));
    return s;
}
}  // namespace

TEST_CASE("a curve model needs ids in order, one-line text and valid curves", "[model][face-model]") {
    CurveModel model{{"a comment"}, {{cfForehead, "forehead", cubicLine()}, {cfLeftEyebrow, "left eyebrow", cubicLine()}}};
    CHECK(validateCurveModel(model).ok());

    CurveModel swapped = model;
    swapped.features[1].id = cfRightEyebrow;
    CHECK(validateCurveModel(swapped).message() == "curve 1 has id 2: feature i must have id i");

    CurveModel padded = model;
    padded.features[0].description = "forehead ";
    CHECK(validateCurveModel(padded).message() == "curve 0 description \"forehead \" starts or ends with a blank");

    CurveModel twoLines = model;
    twoLines.comments = {"one\ntwo"};
    CHECK(validateCurveModel(twoLines).message() == "comment 0 spans more than one line");

    CurveModel broken = model;
    broken.features[1].curve.knots.pop_back();
    CHECK(validateCurveModel(broken).message().starts_with("curve 1: 7 knots given"));
}

TEST_CASE("a surface model needs ids in order and valid surfaces", "[model][face-model]") {
    SurfaceModel model;
    model.features = {{sfLeftUpperEyebrow, "Left Upper Eyebrow", bilinearPatch()}};
    CHECK(validateSurfaceModel(model).ok());
    model.features[0].surface.at(1, 1).w = 0;
    CHECK(validateSurfaceModel(model).message() ==
          "surface 0: control point (1,1) has weight 0: weights must be finite and > 0");
    model.features[0].surface = bilinearPatch();
    model.countDescription = "two\rlines";
    CHECK(validateSurfaceModel(model).message() == "the feature count description spans more than one line");
}
