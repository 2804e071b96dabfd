#pragma once
// Face candidates from the skin mask (sections 4.2-4.3): connected regions above a size-adaptive
// area (eq. 4.4), separation of touching regions by integral projections (eq. 4.5), morphological
// filling and the aspect-ratio rule (eq. 4.6).

#include "core/detect/config.h"

#include <opencv2/core.hpp>

#include <vector>

namespace mf::detect {

struct Candidate {
    cv::Rect box;   // in image pixels
    cv::Mat mask;   // CV_8U, box-sized, 255 inside the (filled) region
    int area = 0;   // skin pixels before filling
};

// Eq. 4.4's self-adapting threshold t for an image of this size.
double areaThreshold(cv::Size imageSize, const RegionConfig& config);

// Eq. 4.5 on one region's mask: rows whose skin count is below fraction * width, and columns
// whose count is below fraction * height, are cleared so that touching parts fall apart.
cv::Mat separateByProjection(const cv::Mat& regionMask, double fraction);

// Fills the holes (eyes, mouth, glasses) of a binary region: closing, then every hole not reached
// from the border and at most maxHoleFraction of the box (section 4.3, "morphological operators
// ... to fill the holes"); larger enclosed areas are background ringed by skin-coloured clutter.
cv::Mat fillHoles(const cv::Mat& regionMask, double maxHoleFraction);

// Eq. 4.6: max(H, W) / min(H, W) < maxAspect.
bool passesAspectRule(cv::Size size, double maxAspect);

struct CandidateDebug {
    cv::Mat noiseReduced;  // skin regions that pass eq. 4.4 (Figure 4.9 (c))
    cv::Mat candidates;    // separated, filled regions that pass eq. 4.6 (Figure 4.9 (e))
};

std::vector<Candidate> findCandidates(const cv::Mat& skinMask, const RegionConfig& config,
                                      CandidateDebug* debug = nullptr);

}  // namespace mf::detect
