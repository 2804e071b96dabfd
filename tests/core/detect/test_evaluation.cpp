#include "core/detect/evaluation.h"

#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <string>

using namespace mf::detect;
namespace fs = std::filesystem;

namespace {

fs::path writeSet(const std::string& csv) {
    static const mf::test::ScratchDir scratch("mimicface-detect-eval-tests");  // removed when the test process ends
    const fs::path& dir = scratch.path();
    cv::imwrite((dir / "a.png").string(), cv::Mat(50, 50, CV_8UC3, cv::Scalar(1, 2, 3)));
    cv::imwrite((dir / "b.png").string(), cv::Mat(50, 50, CV_8UC3, cv::Scalar(1, 2, 3)));
    std::ofstream(dir / "set.csv") << csv;
    return dir / "set.csv";
}

}  // namespace

TEST_CASE("readAnnotations groups rows by file and keeps images without faces", "[detect][evaluation]") {
    const fs::path csv = writeSet("file,x,y,w,h,ignore\na.png,1,2,10,10,0\na.png,30,30,5,5,1\nb.png,,,,,\n");
    const auto set = readAnnotations(csv.string());
    REQUIRE(set.ok());
    REQUIRE(set->size() == 2);
    CHECK((*set)[0].truth.size() == 2);
    CHECK((*set)[0].truth[1].ignore);
    CHECK((*set)[0].truth[0].box == cv::Rect2d(1, 2, 10, 10));
    CHECK((*set)[1].truth.empty());
}

TEST_CASE("readAnnotations names the file and line of a bad row", "[detect][evaluation]") {
    using Catch::Contains;
    auto bad = readAnnotations(writeSet("file,x,y,w,h,ignore\na.png,1,2,ten,10,0\n").string());
    REQUIRE_FALSE(bad.ok());
    CHECK_THAT(bad.error().message, Contains("set.csv:2") && Contains("integers"));
    bad = readAnnotations(writeSet("name,x\n").string());
    REQUIRE_FALSE(bad.ok());
    CHECK_THAT(bad.error().message, Contains("header"));
    CHECK_FALSE(readAnnotations("/nonexistent/annotations.csv").ok());
}

TEST_CASE("evaluateDetectors totals hits, false positives and times", "[detect][evaluation]") {
    const fs::path csv = writeSet("file,x,y,w,h,ignore\na.png,0,0,10,10,0\nb.png,,,,,\n");
    const auto set = readAnnotations(csv.string());
    REQUIRE(set.ok());
    const BoxDetector fixedBox = [](const cv::Mat&) -> mf::Result<std::vector<cv::Rect2d>> {
        return std::vector<cv::Rect2d>{{0, 0, 10, 10}};
    };
    const BoxDetector failing = [](const cv::Mat&) -> mf::Result<std::vector<cv::Rect2d>> { return mf::Error{"no"}; };
    const auto results = evaluateDetectors(csv.string(), *set, {fixedBox, failing}, 3);
    REQUIRE(results.ok());
    const EvalSummary& s = (*results)[0];
    CHECK(s.images == 2);
    CHECK(s.faces == 1);
    CHECK(s.hits == 1);
    CHECK(s.falsePositives == 1);  // the box on the image without faces
    CHECK(s.detectionRate() == 1.0);
    CHECK(s.msMax >= s.msMean);
    CHECK((*results)[1].hits == 0);
    CHECK((*results)[1].perImage[0].error == "no");
}

TEST_CASE("evaluateDetectors stops on an image it cannot load", "[detect][evaluation]") {
    const fs::path csv = writeSet("file,x,y,w,h,ignore\nmissing.png,0,0,10,10,0\n");
    const auto set = readAnnotations(csv.string());
    REQUIRE(set.ok());
    const auto results = evaluateDetectors(csv.string(), *set, {}, 1);
    REQUIRE_FALSE(results.ok());
    CHECK_THAT(results.error().message, Catch::Contains("missing.png"));
}
