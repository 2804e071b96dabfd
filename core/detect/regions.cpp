#include "core/detect/regions.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace mf::detect {

double areaThreshold(cv::Size imageSize, const RegionConfig& config) {
    return std::max<double>(config.minAreaPixels, config.minAreaFraction * imageSize.area());
}

cv::Mat separateByProjection(const cv::Mat& regionMask, double fraction) {
    cv::Mat rows, cols;  // eq. 3.32: V(y) and H(x), counted in skin pixels
    cv::reduce(regionMask / 255, rows, 1, cv::REDUCE_SUM, CV_32S);
    cv::reduce(regionMask / 255, cols, 0, cv::REDUCE_SUM, CV_32S);
    cv::Mat out = regionMask.clone();
    const double rowThreshold = fraction * regionMask.cols, colThreshold = fraction * regionMask.rows;
    for (int y = 0; y < out.rows; ++y)
        if (rows.at<int>(y) < rowThreshold) out.row(y).setTo(0);
    for (int x = 0; x < out.cols; ++x)
        if (cols.at<int>(x) < colThreshold) out.col(x).setTo(0);
    return out;
}

cv::Mat fillHoles(const cv::Mat& regionMask, double maxHoleFraction) {
    cv::Mat padded;
    cv::copyMakeBorder(regionMask, padded, 2, 2, 2, 2, cv::BORDER_CONSTANT, 0);
    cv::morphologyEx(padded, padded, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    cv::Mat holes = padded == 0;
    cv::floodFill(holes, cv::Point(0, 0), 0);  // what remains was not reached from the border
    cv::Mat labels, stats, centroids;
    const int count = cv::connectedComponentsWithStats(holes, labels, stats, centroids, 4, CV_32S);
    const double maxHole = maxHoleFraction * regionMask.total();
    for (int i = 1; i < count; ++i) {
        if (stats.at<int>(i, cv::CC_STAT_AREA) > maxHole) continue;
        const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                           stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
        padded(box).setTo(255, labels(box) == i);  // within the hole's box: not a full-image mask per hole
    }
    return padded(cv::Rect(2, 2, regionMask.cols, regionMask.rows)).clone();
}

bool passesAspectRule(cv::Size size, double maxAspect) {
    const int lo = std::min(size.width, size.height), hi = std::max(size.width, size.height);
    return lo > 0 && static_cast<double>(hi) / lo < maxAspect;
}

namespace {

// Labels the mask and calls visit(box, regionMask, area) for every region of at least minArea.
template <class Visit>
void forEachRegion(const cv::Mat& mask, double minArea, Visit visit) {
    cv::Mat labels, stats, centroids;
    // Grana's block-based algorithm: the same labels, about 3x faster than OpenCV 4.6's default here.
    const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S, cv::CCL_GRANA);
    for (int i = 1; i < count; ++i) {
        const int area = stats.at<int>(i, cv::CC_STAT_AREA);
        if (area < minArea) continue;
        const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                           stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
        visit(box, cv::Mat(labels(box) == i), area);
    }
}

}  // namespace

std::vector<Candidate> findCandidates(const cv::Mat& skinMask, const RegionConfig& config, CandidateDebug* debug) {
    const double minArea = areaThreshold(skinMask.size(), config);
    if (debug) {
        debug->noiseReduced = cv::Mat::zeros(skinMask.size(), CV_8U);
        debug->candidates = cv::Mat::zeros(skinMask.size(), CV_8U);
    }
    std::vector<Candidate> candidates;
    auto accept = [&](const cv::Rect& box, const cv::Mat& region, int area) {
        cv::Mat filled = config.fillHoles ? fillHoles(region, config.maxHoleFraction) : region;
        if (!passesAspectRule(box.size(), config.maxAspect)) return;
        if (debug) debug->candidates(box).setTo(255, filled);
        candidates.push_back({box, filled, area});
    };
    forEachRegion(skinMask, minArea, [&](const cv::Rect& box, const cv::Mat& region, int area) {
        if (debug) debug->noiseReduced(box).setTo(255, region);
        if (!config.separate) return accept(box, region, area);
        forEachRegion(separateByProjection(region, config.separationFraction), minArea,
                      [&](const cv::Rect& part, const cv::Mat& partMask, int partArea) {
                          accept(part + box.tl(), partMask, partArea);
                      });
    });
    return candidates;
}

}  // namespace mf::detect
