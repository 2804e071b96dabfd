#include "core/detect/regions.h"

#include "core/detect/run_components.h"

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
    RunComponents holes;  // 4-connected regions of unset pixels; the one through the corner is outside
    holes.find(padded, 4, false);
    const double maxHole = maxHoleFraction * regionMask.total();
    for (size_t i = 0; i < holes.components().size(); ++i) {
        const RunComponent& hole = holes.components()[i];
        const PixelRun& first = holes.runs()[static_cast<size_t>(hole.firstRun)];
        if ((first.y == 0 && first.x0 == 0) || hole.area > maxHole) continue;
        holes.draw(static_cast<int>(i), padded, 255);
    }
    return padded(cv::Rect(2, 2, regionMask.cols, regionMask.rows)).clone();
}

bool passesAspectRule(cv::Size size, double maxAspect) {
    const int lo = std::min(size.width, size.height), hi = std::max(size.width, size.height);
    return lo > 0 && static_cast<double>(hi) / lo < maxAspect;
}

namespace {

// Labels the mask and calls visit(box, regionMask, area) for every region of at least minArea, in
// raster order of their first pixels.
template <class Visit>
void forEachRegion(const cv::Mat& mask, double minArea, Visit visit) {
    RunComponents found;  // not shared: visit labels parts of the region
    found.find(mask, 8);
    for (size_t i = 0; i < found.components().size(); ++i) {
        const RunComponent& region = found.components()[i];
        if (static_cast<double>(region.area) < minArea) continue;
        visit(region.box, found.mask(static_cast<int>(i)), static_cast<int>(region.area));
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
