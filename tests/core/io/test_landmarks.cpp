#include "core/io/landmarks.h"

#include <catch2/catch.hpp>

using namespace mf;

namespace {
std::string landmarkJson(int count, const std::string& extra = "") {
    std::string s = "{\"other\": [1, 2],\n \"landmarks_multi_pie68\": [";
    for (int i = 0; i < count; ++i) {
        if (i > 0) s += ", ";
        s += std::to_string(i * 10);
    }
    return s + extra + "],\n \"expressions\": [\"a\"]}";
}
}  // namespace

TEST_CASE("landmarks: the 68 Multi-PIE vertex indices", "[io][landmarks]") {
    auto lm = parseLandmarks(landmarkJson(68), "l.json");
    REQUIRE(lm.ok());
    REQUIRE(lm->size() == 68);
    CHECK((*lm)[0] == 0);
    CHECK((*lm)[67] == 670);
}

TEST_CASE("landmark errors", "[io][landmarks]") {
    CHECK(parseLandmarks("{}", "l.json").error().message == "l.json: no \"landmarks_multi_pie68\" array");
    CHECK(parseLandmarks(landmarkJson(67), "l.json").error().message == "l.json: 67 landmarks, expected 68");
    CHECK(parseLandmarks(landmarkJson(68, ", 5"), "l.json").error().message == "l.json: more than 68 landmarks");
    CHECK(parseLandmarks("{\"landmarks_multi_pie68\": [1, -2]}", "l.json").error().message ==
          "l.json: landmark 1 is not a non-negative integer vertex index");
    CHECK(parseLandmarks("{\"landmarks_multi_pie68\": [1 2]}", "l.json").error().message ==
          "l.json: expected ',' or ']' after landmark 0");
    CHECK(parseLandmarks("{\"landmarks_multi_pie68\": 3}", "l.json").error().message ==
          "l.json: \"landmarks_multi_pie68\" is not an array");
}
