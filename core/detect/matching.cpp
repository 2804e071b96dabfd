#include "core/detect/matching.h"

#include <algorithm>
#include <tuple>

namespace mf::detect {

double iou(const cv::Rect2d& a, const cv::Rect2d& b) {
    const double inter = (a & b).area();
    const double joint = a.area() + b.area() - inter;
    return inter > 0.0 && joint > 0.0 ? inter / joint : 0.0;
}

bool overlaps(const cv::Rect2d& a, const cv::Rect2d& b) { return (a & b).area() > 0.0; }

MatchCounts matchDetections(const std::vector<cv::Rect2d>& detections, const std::vector<GroundTruthBox>& truth,
                            double minIoU) {
    MatchCounts counts;
    std::vector<std::tuple<double, size_t, size_t>> pairs;  // (IoU, detection, truth)
    for (size_t j = 0; j < truth.size(); ++j) {
        if (truth[j].ignore) continue;
        ++counts.faces;
        for (size_t i = 0; i < detections.size(); ++i)
            if (const double v = iou(detections[i], truth[j].box); v >= minIoU) pairs.emplace_back(v, i, j);
    }
    std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return a > b; });
    std::vector<bool> detectionUsed(detections.size()), truthUsed(truth.size());
    for (const auto& [value, i, j] : pairs) {
        if (detectionUsed[i] || truthUsed[j]) continue;
        detectionUsed[i] = truthUsed[j] = true;
        ++counts.hits;
    }
    for (size_t i = 0; i < detections.size(); ++i) {
        if (detectionUsed[i]) continue;
        const bool nearIgnored = std::any_of(truth.begin(), truth.end(), [&](const GroundTruthBox& t) {
            return t.ignore && overlaps(detections[i], t.box);
        });
        if (!nearIgnored) ++counts.falsePositives;
    }
    return counts;
}

}  // namespace mf::detect
