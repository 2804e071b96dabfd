#include "core/detect/matching.h"

#include <catch2/catch.hpp>

using namespace mf::detect;

TEST_CASE("iou and overlaps", "[detect][matching]") {
    CHECK(iou({0, 0, 10, 10}, {0, 0, 10, 10}) == Approx(1.0));
    CHECK(iou({0, 0, 10, 10}, {5, 0, 10, 10}) == Approx(50.0 / 150.0));
    CHECK(iou({0, 0, 10, 10}, {10, 0, 10, 10}) == 0.0);
    CHECK_FALSE(overlaps({0, 0, 10, 10}, {10, 0, 10, 10}));
    CHECK(overlaps({0, 0, 10, 10}, {9, 9, 10, 10}));
}

TEST_CASE("greedy one-to-one matching at IoU 0.4", "[detect][matching]") {
    const std::vector<GroundTruthBox> truth = {{{0, 0, 10, 10}, false}, {{100, 0, 10, 10}, false}, {{200, 0, 20, 20}, true}};
    // Two detections on the first face (the better one matches), one too loose on the second
    // (IoU 0.25), one on the ignore box, one on nothing.
    const std::vector<cv::Rect2d> detections = {{1, 0, 10, 10}, {0, 0, 10, 10}, {100, 0, 20, 20}, {205, 5, 10, 10}, {300, 300, 5, 5}};
    const MatchCounts counts = matchDetections(detections, truth);
    CHECK(counts.faces == 2);
    CHECK(counts.hits == 1);
    CHECK(counts.falsePositives == 3);  // the duplicate, the loose one, the one on nothing
}

TEST_CASE("matching with no detections or no faces", "[detect][matching]") {
    CHECK(matchDetections({}, {{{0, 0, 10, 10}, false}}).faces == 1);
    CHECK(matchDetections({}, {{{0, 0, 10, 10}, false}}).hits == 0);
    CHECK(matchDetections({{0, 0, 5, 5}}, {}).falsePositives == 1);
}
