#pragma once
// Evaluating a detector on an annotated photo set: annotations.csv (file,x,y,w,h,ignore; paths
// relative to the CSV; a row with an empty box = an image without faces), per-image matching
// (matching.h) and timing that excludes decoding.

#include "core/detect/matching.h"
#include "core/util/result.h"

#include <opencv2/core.hpp>

#include <functional>
#include <string>
#include <vector>

namespace mf::detect {

struct AnnotatedImage {
    std::string file;  // as written in the CSV
    std::vector<GroundTruthBox> truth;
};

Result<std::vector<AnnotatedImage>> readAnnotations(const std::string& csvPath);

// A detector under evaluation: boxes for one decoded BGR image, or an error (counted as no boxes).
using BoxDetector = std::function<Result<std::vector<cv::Rect2d>>(const cv::Mat&)>;

struct ImageResult {
    std::string file;
    cv::Size size;
    int detections = 0;
    MatchCounts counts;
    double ms = 0.0;
    std::string error;  // the detector's error on this image, if any
};

struct EvalSummary {
    int images = 0, faces = 0, hits = 0, falsePositives = 0;
    double msMean = 0.0, msMax = 0.0;
    std::vector<ImageResult> perImage;
    double detectionRate() const { return faces > 0 ? static_cast<double>(hits) / faces : 0.0; }
};

// Runs every detector on every image (decoded once, outside the timing). Each image's time is
// the median of `repeats` timed runs after one untimed warm-up (repeats <= 1: one timed run).
Result<std::vector<EvalSummary>> evaluateDetectors(const std::string& csvPath, const std::vector<AnnotatedImage>& set,
                                                   const std::vector<BoxDetector>& detectors, int repeats);

}  // namespace mf::detect
