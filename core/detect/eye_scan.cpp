#include "core/detect/eye_scan.h"

#include "core/detect/eyes.h"
#include "core/detect/face_check.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mf::detect {
namespace {

struct Block {
    cv::Point2f centre;
    double area;
};

// The document's radius r (for a face EyeConfig::canonicalWidth wide) at a face width of `width`.
int scaledRadius(int r, double width, const EyeConfig& eyes) {
    return std::max(1, static_cast<int>(std::lround(r * width / eyes.canonicalWidth)));
}

// Valley blocks at one pyramid level (faces scan.canonicalFaceWidth wide): eq. 4.7, binarisation,
// closing, rule 2's area and rule 3's eccentricity, near skin only.
std::vector<Block> levelBlocks(const cv::Mat& grey, const cv::Mat& skin, const DetectorConfig& config, cv::Mat* debug) {
    const ScanConfig& scan = config.scan;
    const double width = scan.canonicalFaceWidth;
    cv::Mat closed;
    const cv::Mat valley = valleyImage(grey, scaledRadius(config.eyes.valleyCloseRadius, width, config.eyes), closed);
    cv::Mat relative;
    closed.convertTo(relative, CV_8U, scan.relativeValley);
    cv::Mat binary = (valley >= relative) & (valley >= scan.minValley);
    cv::Mat nearSkin;
    const int near = std::max(1, static_cast<int>(std::lround(scan.nearSkinFraction * width)));
    cv::dilate(skin, nearSkin, cv::getStructuringElement(cv::MORPH_RECT, {2 * near + 1, 2 * near + 1}));
    binary &= nearSkin;
    binary = closeWithDisk(binary, scaledRadius(config.eyes.blockCloseRadius, width, config.eyes));
    if (debug) *debug = binary;

    std::vector<Block> blocks;
    if (scan.peaks) {
        // Local maxima of the smoothed valley image inside the binarised blocks: one per eye even
        // where the binarisation joins an eye with its brow or a spectacle frame.
        cv::Mat smooth, widest;
        cv::GaussianBlur(valley, smooth, {0, 0}, scan.peakSigma * width);
        const int r = std::max(1, static_cast<int>(std::lround(scan.peakSpacing * width)));
        cv::dilate(smooth, widest, cv::getStructuringElement(cv::MORPH_RECT, {2 * r + 1, 2 * r + 1}));
        const cv::Mat peaks = (smooth >= widest) & binary & (smooth > 0);
        std::vector<cv::Point> points;
        cv::findNonZero(peaks, points);
        for (cv::Point p : points) blocks.push_back({cv::Point2f(p), 1.0});
        std::sort(blocks.begin(), blocks.end(), [](const Block& a, const Block& b) { return a.centre.x < b.centre.x; });
        return blocks;
    }
    cv::Mat labels, stats, centroids;
    const int count = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
    const double faceArea = width * width;
    for (int i = 1; i < count; ++i) {
        const double area = stats.at<int>(i, cv::CC_STAT_AREA);
        if (area < scan.minBlockArea * faceArea || area > scan.maxBlockArea * faceArea) continue;  // rule 2
        const cv::Rect b(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                         stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
        const cv::Moments m = cv::moments(labels(b) == i, true);
        if (eccentricity(m) > config.eyes.maxEccentricity) continue;  // rule 3
        blocks.push_back({{b.x + static_cast<float>(m.m10 / m.m00), b.y + static_cast<float>(m.m01 / m.m00)}, area});
    }
    std::sort(blocks.begin(), blocks.end(), [](const Block& a, const Block& b) { return a.centre.x < b.centre.x; });
    return blocks;
}

}  // namespace

std::vector<Face> scanFaces(const cv::Mat& grey, const cv::Mat& skin, const DetectorConfig& config, ScanDebug* debug) {
    const ScanConfig& scan = config.scan;
    const EyeConfig& eyes = config.eyes;
    std::vector<Face> faces;
    if (debug) debug->blocks = cv::Mat::zeros(grey.size(), CV_8U);
    const double width = scan.canonicalFaceWidth;
    const double maxTilt = std::tan(eyes.maxTiltDegrees * std::numbers::pi / 180.0);
    const double step = std::max(1.05, scan.scaleStep);
    const double largest = std::min(grey.cols, grey.rows);
    for (double faceWidth = std::max(4.0, scan.minFaceWidth); faceWidth <= largest; faceWidth *= step) {
        const double scale = width / faceWidth;
        cv::Mat g, s;
        cv::resize(grey, g, {}, scale, scale, scale < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
        cv::resize(skin, s, g.size(), 0, 0, cv::INTER_NEAREST);
        cv::Mat levelDebug;
        const std::vector<Block> blocks = levelBlocks(g, s, config, debug ? &levelDebug : nullptr);
        if (debug) {
            cv::resize(levelDebug, levelDebug, grey.size(), 0, 0, cv::INTER_NEAREST);
            debug->blocks |= levelDebug;
        }
        const double minDistance = eyes.minDistance * width, maxDistance = eyes.maxDistance * width;
        for (size_t i = 0; i < blocks.size(); ++i)
            for (size_t j = i + 1; j < blocks.size() && blocks[j].centre.x - blocks[i].centre.x <= maxDistance; ++j) {
                const Block& a = blocks[i];
                const Block& b = blocks[j];
                if (std::min(a.area, b.area) < eyes.minAreaSimilarity * std::max(a.area, b.area)) continue;  // rule 3
                const cv::Point2f d = b.centre - a.centre;
                const double distance = std::hypot(d.x, d.y);
                if (distance < minDistance || distance > maxDistance) continue;  // rule 4
                if (std::abs(d.y) > maxTilt * d.x) continue;
                const FaceEvidence evidence = measureFace(g, s, a.centre, b.centre, scan, eyes, config.box);
                const float back = static_cast<float>(1.0 / scale);
                const Face face = faceFromEyes(a.centre * back, b.centre * back, config.box, faceScore(evidence));
                if (debug) debug->tested.push_back(face), debug->evidence.push_back(evidence);
                if (acceptFace(evidence, scan)) faces.push_back(face);
            }
    }
    return faces;
}

}  // namespace mf::detect
