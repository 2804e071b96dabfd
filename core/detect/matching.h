#pragma once
// Scoring detections against ground truth: a hit is IoU >= 0.4, matched greedily one to one by IoU;
// unmatched detections that touch an ignore box are not false positives.

#include <opencv2/core.hpp>

#include <vector>

namespace mf::detect {

struct GroundTruthBox {
    cv::Rect2d box;
    bool ignore = false;  // tiny, profile, occluded or cut-off face: neither hit nor false positive
};

double iou(const cv::Rect2d& a, const cv::Rect2d& b);
// Whether the boxes share any area (intersection > 0).
bool overlaps(const cv::Rect2d& a, const cv::Rect2d& b);

struct MatchCounts {
    int faces = 0;           // non-ignored ground-truth boxes
    int hits = 0;            // matched detections
    int falsePositives = 0;  // unmatched detections overlapping no ignore box
};

MatchCounts matchDetections(const std::vector<cv::Rect2d>& detections, const std::vector<GroundTruthBox>& truth,
                            double minIoU = 0.4);

}  // namespace mf::detect
