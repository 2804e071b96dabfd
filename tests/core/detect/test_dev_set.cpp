// The photo-set evaluations: the chapter-4 detector and the Haar baseline on the same photos, faces-dev
// (../shared) and faces-extra (scripts/fetch-faces-extra), scored by IoU against the annotated boxes.
// Floors sit slightly below the measured figures (README, "Measured") so that a regression fails.

#include "core/detect/detector.h"
#include "core/detect/evaluation.h"
#include "core/detect/haar_baseline.h"

#include <catch2/catch.hpp>
#include <opencv2/core/utility.hpp>

#include <cstdlib>
#include <filesystem>

using namespace mf::detect;

namespace {

struct SetFigures {
    EvalSummary ours, haar;
};

// Ours and the Haar baseline on the set in `dir` (annotations.csv), one thread; exits with ctest's skip
// code when the set is absent.
SetFigures evaluateSet(const std::filesystem::path& dir, const char* how) {
    const std::filesystem::path csv = dir / "annotations.csv";
    if (!std::filesystem::exists(csv)) {
        WARN("SKIPPED: " << csv.string() << " not found (" << how << ")");
        std::exit(77);  // ctest's SKIP_RETURN_CODE for this binary: reported as skipped, not passed
    }
    const auto set = readAnnotations(csv.string());
    REQUIRE(set.ok());
    auto haar = HaarDetector::load();
    REQUIRE(haar.ok());
    const BoxDetector ours = [](const cv::Mat& bgr) -> mf::Result<std::vector<cv::Rect2d>> {
        auto faces = detectFaces(bgr);
        if (!faces) return faces.error();
        std::vector<cv::Rect2d> boxes;
        for (const Face& f : *faces) boxes.push_back(f.boundingBox());
        return boxes;
    };
    const BoxDetector baseline = [&](const cv::Mat& bgr) -> mf::Result<std::vector<cv::Rect2d>> { return haar->detect(bgr); };
    cv::setNumThreads(1);
    const auto results = evaluateDetectors(csv.string(), *set, {ours, baseline}, 1);
    REQUIRE(results.ok());
    return {(*results)[0], (*results)[1]};
}

}  // namespace

TEST_CASE("faces-dev: detection figures against the Haar baseline", "[detect][devset]") {
    const auto [mine, viola] = evaluateSet(MIMICFACE_FACES_DEV_DIR, "set MIMICFACE_FACES_DEV_DIR");
    INFO("ours " << mine.hits << "/" << mine.faces << " FP " << mine.falsePositives << "; Haar " << viola.hits << "/"
                 << viola.faces << " FP " << viola.falsePositives);
    CHECK(mine.images == 12);
    CHECK(mine.faces == 28);
    // Measured at the default pyramid: 26/28 hits, 0 false positives (23.62/1.19 on the mean over 16
    // pyramid phases). The detection-rate target (>= 86.15 % and >= Haar's 24, i.e. 25) and the
    // false-positive target (<= Haar's 3) are met at this pyramid.
    CHECK(mine.hits >= 25);
    CHECK(mine.falsePositives <= 1);
    // The scoring reproduces faces-dev/BASELINE.md for the Haar cascade (24/28, 3 false positives).
    CHECK(viola.hits == 24);
    CHECK(viola.falsePositives == 3);
}

TEST_CASE("faces-extra: detection figures on the second set against the Haar baseline", "[detect][devset]") {
    const auto [mine, viola] = evaluateSet(MIMICFACE_FACES_EXTRA_DIR, "run scripts/fetch-faces-extra");
    INFO("ours " << mine.hits << "/" << mine.faces << " FP " << mine.falsePositives << "; Haar " << viola.hits << "/"
                 << viola.faces << " FP " << viola.falsePositives);
    CHECK(mine.images == 7);
    CHECK(mine.faces == 24);
    // Measured at the default pyramid: 18/24 hits, 3 false positives (18.00/2.88 on the 16-phase mean);
    // Haar 18/24 with 20. The 86.15 % detection-rate target is not met here.
    CHECK(mine.hits >= 17);
    CHECK(mine.falsePositives <= 4);
    CHECK(viola.hits == 18);
    CHECK(viola.falsePositives == 20);
}
