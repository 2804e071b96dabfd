#include "core/model/feature_ids.h"

#include <catch2/catch.hpp>

#include <string>

using namespace mf;

TEST_CASE("the feature tables hold the document's 34 curves and 21 surfaces", "[model][feature]") {
    CHECK(kCurveFeatureCount == 34);
    CHECK(kSurfaceFeatureCount == 21);
    CHECK(kCurveFeatures.size() == 35);  // with cfNull
    CHECK(kSurfaceFeatures.size() == 22);
    CHECK(cfNull == -1);
    CHECK(sfNull == -1);
    CHECK(cfNoseBottomLine == kCurveFeatureCount - 1);
    CHECK(sfNostril == kSurfaceFeatureCount - 1);
}

TEST_CASE("names, numbers and descriptions match tables 5.3 and 5.4", "[model][feature]") {
    // Table 5.3, a row from each part of the table and both ends.
    CHECK(cfForehead == 0);
    CHECK(featureName(cfForehead) == "cfForehead");
    CHECK(featureDescription(cfForehead) == "Forehead");
    CHECK(cfNoseCentre == 6);
    CHECK(featureDescription(cfNoseCentre) == "Nose Centre Line");
    CHECK(cfNoseBottom == 9);
    CHECK(featureDescription(cfNoseBottom) == "Nose Bottom Edge (not the real bottom)");
    CHECK(cfForeheadLine == 16);
    CHECK(featureDescription(cfForeheadLine) == "Forehead Centre Line");
    CHECK(cfLeftMouthNoseCorner == 18);
    CHECK(featureDescription(cfLeftMouthNoseCorner) == "Left Nose Edge to Left Mouth Corner");
    CHECK(cfRightEyebrowInner == 23);
    CHECK(featureDescription(cfRightEyebrowInner) == "Right Eyebrow Inner Corner to Nose Right Edge");
    CHECK(cfLeftEyeInner == 28);
    CHECK(cfRightCheek == 31);
    CHECK(cfLeftCheek == 32);
    CHECK(featureName(cfNoseBottomLine) == "cfNoseBottomLine");
    CHECK(featureDescription(cfNoseBottomLine) == "Nose Bottom Line (adjacent to Philtrum)");
    CHECK(featureDescription(cfNull) == "NULL, invalid for any curve feature ID");

    // Table 5.4.
    CHECK(sfLeftUpperEyebrow == 0);
    CHECK(featureDescription(sfLeftUpperEyebrow) == "Area above Left Eyebrow");
    CHECK(sfRightLowerEyebrow == 7);
    CHECK(featureDescription(sfRightLowerEyebrow) == "Area between Right Eyebrow and Right Eye");
    CHECK(sfLeftCheek == 10);
    CHECK(sfLeftUpperJaw == 12);
    CHECK(featureDescription(sfLeftUpperJaw) == "Area between Nose and Mouth on the Left");
    CHECK(sfNose == 16);
    CHECK(sfLowerLip == 19);
    CHECK(featureName(sfNostril) == "sfNostril");
    CHECK(featureDescription(sfNostril) == "Nostril");
    CHECK(featureName(sfNull) == "sfNull");
}

TEST_CASE("values outside the tables read as the null feature", "[model][feature]") {
    CHECK(featureName(CurveFeatureID{34}) == "cfNull");
    CHECK(featureName(CurveFeatureID{-7}) == "cfNull");
    CHECK(featureName(SurfaceFeatureID{21}) == "sfNull");
    CHECK(!isValid(cfNull));
    CHECK(isValid(cfNoseBottomLine));
    CHECK(!isValid(CurveFeatureID{34}));
    CHECK(isValid(sfNostril));
    CHECK(!isValid(SurfaceFeatureID{21}));
}

TEST_CASE("every feature round-trips through its name and its number", "[model][feature]") {
    for (int i = 0; i < kCurveFeatureCount; ++i) {
        const auto id = static_cast<CurveFeatureID>(i);
        CHECK(parseCurveFeatureID(featureName(id)) == id);
        CHECK(parseCurveFeatureID(std::to_string(i)) == id);
    }
    for (int i = 0; i < kSurfaceFeatureCount; ++i) {
        const auto id = static_cast<SurfaceFeatureID>(i);
        CHECK(parseSurfaceFeatureID(featureName(id)) == id);
        CHECK(parseSurfaceFeatureID(std::to_string(i)) == id);
    }
    CHECK(parseCurveFeatureID("cfNoseCentre") == cfNoseCentre);
    CHECK(parseSurfaceFeatureID("sfLeftCheek") == sfLeftCheek);
}

TEST_CASE("parsing refuses the null value, other names and bad numbers", "[model][feature]") {
    for (const char* text : {"cfNull", "-1", "34", "", "6x", " 6", "cfnosecentre", "sfNose", "1e1"})
        CHECK(!parseCurveFeatureID(text));
    for (const char* text : {"sfNull", "-1", "21", "cfNose", "+3"}) CHECK(!parseSurfaceFeatureID(text));
}
