#include "core/detect/eyes.h"

#include "core/detect/area_resize.h"
#include "core/detect/face_box.h"
#include "core/detect/run_components.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace mf::detect {

cv::Mat disk(int radius) {
    return cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * radius + 1, 2 * radius + 1});
}

void closeWithDisk(const cv::Mat& image, int radius, cv::Mat& closed, cv::Mat& scratch) {
    if (radius <= 0) {
        image.copyTo(closed);
        return;
    }
    // BORDER_ISOLATED: a view's neighbours in its parent buffer are not image pixels.
    const int border = cv::BORDER_CONSTANT | cv::BORDER_ISOLATED;
    const cv::Mat kernel = disk(radius);
    cv::dilate(image, scratch, kernel, {-1, -1}, 1, border, cv::morphologyDefaultBorderValue());
    cv::erode(scratch, closed, kernel, {-1, -1}, 1, border, cv::morphologyDefaultBorderValue());
}

cv::Mat closeWithDisk(const cv::Mat& image, int radius) {
    cv::Mat closed(image.size(), image.type()), scratch(image.size(), image.type());
    closeWithDisk(image, radius, closed, scratch);
    return closed;
}

cv::Mat valleyImage(const cv::Mat& grey, int radius, cv::Mat& closed) {
    closed = closeWithDisk(grey, radius);
    return closed - grey;  // saturating: closing never darkens
}

cv::Mat valleyImage(const cv::Mat& grey, int radius) {
    cv::Mat closed;
    return valleyImage(grey, radius, closed);
}

double eccentricity(const cv::Moments& m) {
    const double common = std::sqrt(4.0 * m.mu11 * m.mu11 + (m.mu20 - m.mu02) * (m.mu20 - m.mu02));
    const double major = 0.5 * (m.mu20 + m.mu02 + common), minor = 0.5 * (m.mu20 + m.mu02 - common);
    return major > 0.0 ? std::sqrt(std::max(0.0, 1.0 - minor / major)) : 0.0;
}

double patchCorrelation(const cv::Mat& grey, cv::Point2f a, cv::Point2f b, int radius, bool mirror) {
    const cv::Size size(2 * radius + 1, 2 * radius + 1);
    cv::Mat pa, pb;
    cv::getRectSubPix(grey, size, a, pa, CV_32F);
    cv::getRectSubPix(grey, size, b, pb, CV_32F);
    if (mirror) cv::flip(pb, pb, 1);
    const cv::Mat inside = disk(radius);
    const cv::Scalar meanA = cv::mean(pa, inside), meanB = cv::mean(pb, inside);
    double ab = 0.0, aa = 0.0, bb = 0.0;
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            if (!inside.at<uchar>(y, x)) continue;
            const double da = pa.at<float>(y, x) - meanA[0], db = pb.at<float>(y, x) - meanB[0];
            ab += da * db;
            aa += da * da;
            bb += db * db;
        }
    // eq. 4.9 as printed squares the sums, not the terms; we use the Pearson coefficient it names.
    return aa > 0.0 && bb > 0.0 ? ab / std::sqrt(aa * bb) : 0.0;
}

namespace {

struct Block {
    cv::Point2f centre;
    double area;
};

// A candidate's grey crop resampled to `size` (by `scale`): INTER_AREA when reduced (resizeAreaTo: its
// bytes, faster), INTER_LINEAR when enlarged.
cv::Mat resampled(const cv::Mat& grey, cv::Size size, double scale) {
    cv::Mat face(size, CV_8U);
    thread_local AreaResizeBuffers buffers;
    if (scale < 1.0)
        resizeAreaTo(grey, face, buffers);
    else
        cv::resize(grey, face, size, 0, 0, cv::INTER_LINEAR);
    return face;
}

// Rule 1: the row where the horizontal projection of the valley image peaks (Figure 4.3).
// The top rows (hairline, forehead rim) are skipped.
int projectionPeakRow(const cv::Mat& valley, int firstRow, int endRow) {
    cv::Mat rows;
    cv::reduce(valley(cv::Range(firstRow, endRow), cv::Range::all()), rows, 1, cv::REDUCE_SUM, CV_32F);
    cv::GaussianBlur(rows, rows, {1, 5}, 0);
    cv::Point peak;
    cv::minMaxLoc(rows, nullptr, nullptr, nullptr, &peak);
    return firstRow + peak.y;
}

// Binarisation threshold (section 4.4.1 step 1): the valley value exceeded by the darkest
// `fraction` of the skin region's upper part, and at least minValley.
double valleyThreshold(const cv::Mat& valley, const cv::Mat& inside, double fraction, int minValley) {
    size_t histogram[256] = {}, count = 0;
    for (int y = 0; y < valley.rows; ++y) {
        const uchar *v = valley.ptr<uchar>(y), *in = inside.ptr<uchar>(y);
        for (int x = 0; x < valley.cols; ++x)
            if (in[x]) ++histogram[v[x]], ++count;
    }
    if (count == 0) return 255.0;
    // The k-th smallest value (0-based), read off the histogram.
    const size_t k = std::min(count - 1, static_cast<size_t>((1.0 - fraction) * count));
    int value = 0;
    for (size_t below = histogram[0]; below <= k; below += histogram[++value]) {}
    return std::max<double>(minValley, value);
}

// Rules 1-3 on the labelled valley blocks.
std::vector<Block> eyeBlocks(const cv::Mat& binary, double candidateArea, int peakRow, const EyeConfig& config) {
    thread_local RunComponents found;
    found.find(binary, 8);
    std::vector<Block> blocks;
    for (const int i : found.labelOrder()) {  // cv::connectedComponents' order
        const RunComponent& component = found.components()[static_cast<size_t>(i)];
        const double area = static_cast<double>(component.area);
        const double ratio = area / candidateArea;
        if (ratio < config.minAreaRatio || ratio > config.maxAreaRatio) continue;  // rule 2
        const cv::Rect box = component.box;
        const cv::Moments m = component.moments();
        const cv::Point2f centre(box.x + static_cast<float>(m.m10 / m.m00), box.y + static_cast<float>(m.m01 / m.m00));
        if (centre.y > config.upperFraction * binary.rows) continue;                        // rule 2
        if (std::abs(centre.y - peakRow) > config.peakTolerance * binary.rows) continue;     // rule 1
        if (eccentricity(m) > config.maxEccentricity) continue;                              // rule 3
        blocks.push_back({centre, area});
    }
    return blocks;
}

}  // namespace

std::optional<EyePair> findEyePair(const cv::Mat& grey, const cv::Mat& mask, const EyeConfig& config, EyeDebug* debug) {
    if (grey.empty() || grey.cols < 4 || grey.rows < 4) return std::nullopt;
    // Resample to the canonical width so the document's pixel radii fit every face size.
    const double scale = static_cast<double>(config.canonicalWidth) / grey.cols;
    const cv::Size size(config.canonicalWidth, std::max(4, static_cast<int>(std::lround(grey.rows * scale))));
    cv::Mat face = resampled(grey, size, scale), region;
    cv::resize(mask, region, size, 0, 0, cv::INTER_NEAREST);
    if (config.equalise) cv::equalizeHist(face, face);

    cv::Mat valley = valleyImage(face, config.valleyCloseRadius);
    // Only inside the skin region, away from its rim (hair and background edges are valleys too).
    cv::Mat inner;
    cv::erode(region, inner, disk(2), {-1, -1}, 1, cv::BORDER_CONSTANT, 0);
    valley.setTo(0, inner == 0);

    const int upperRows = std::max(2, static_cast<int>(config.upperFraction * size.height));
    const int peakRow = projectionPeakRow(valley, static_cast<int>(config.skipTopFraction * size.height), upperRows);
    const cv::Rect upper(0, 0, size.width, upperRows);
    const double threshold = valleyThreshold(valley(upper), inner(upper), config.valleyFraction, config.minValley);
    cv::Mat binary = valley > threshold;
    binary = closeWithDisk(binary, config.blockCloseRadius);
    if (debug) debug->blocks = binary.clone();

    const double candidateArea = std::max(1, cv::countNonZero(region));
    const std::vector<Block> blocks = eyeBlocks(binary, candidateArea, peakRow, config);
    if (debug) debug->blocksKept = static_cast<int>(blocks.size());
    const double width = size.width;
    const int patchRadius = std::max(2, static_cast<int>(std::lround(config.patchRadiusFraction * width)));
    const double maxTilt = std::tan(config.maxTiltDegrees * std::numbers::pi / 180.0);

    std::optional<EyePair> best;
    for (size_t i = 0; i < blocks.size(); ++i)
        for (size_t j = i + 1; j < blocks.size(); ++j) {
            const Block& a = blocks[i].centre.x <= blocks[j].centre.x ? blocks[i] : blocks[j];
            const Block& b = &a == &blocks[i] ? blocks[j] : blocks[i];
            if (std::min(a.area, b.area) < config.minAreaSimilarity * std::max(a.area, b.area)) continue;  // rule 3
            const cv::Point2f d = b.centre - a.centre;
            const double distance = std::hypot(d.x, d.y);
            if (distance < config.minDistance * width || distance > config.maxDistance * width) continue;  // rule 4
            if (std::abs(d.y) > maxTilt * d.x) continue;
            const double r = patchCorrelation(face, a.centre, b.centre, patchRadius, config.mirrorSecondEye);
            if (debug) debug->pairsTested++, debug->bestCorrelation = std::max(debug->bestCorrelation, r);
            if (r <= config.minCorrelation || (best && r <= best->similarity)) continue;  // rule 5
            best = EyePair{a.centre, b.centre, r};
        }
    if (best) {
        const float back = static_cast<float>(1.0 / scale);
        best->left *= back;
        best->right *= back;
    }
    return best;
}

std::vector<EyePair> findEyePairs(const cv::Mat& grey, const cv::Mat& mask, const EyeConfig& config,
                                  const FaceBoxConfig& boxConfig, EyeDebug* debug) {
    std::vector<EyePair> found;
    if (grey.empty() || grey.cols < 4 || grey.rows < 4 || mask.empty()) return found;
    const double canonical = config.canonicalWidth;
    const int patchRadius = std::max(2, static_cast<int>(std::lround(config.patchRadiusFraction * canonical)));
    const double maxTilt = std::tan(config.maxTiltDegrees * std::numbers::pi / 180.0);
    const double minFace = std::max(4.0, static_cast<double>(config.minFaceWidth));
    const double step = std::max(1.05, config.scaleStep);
    for (double faceWidth = grey.cols; faceWidth >= minFace; faceWidth /= step) {
        // Resample so that the hypothesised face width becomes the canonical width.
        const double scale = canonical / faceWidth;
        const cv::Size size(std::max(4, static_cast<int>(std::lround(grey.cols * scale))),
                            std::max(4, static_cast<int>(std::lround(grey.rows * scale))));
        if (size.area() > config.maxCanonicalPixels) break;
        cv::Mat face = resampled(grey, size, scale), region;
        cv::resize(mask, region, size, 0, 0, cv::INTER_NEAREST);
        if (config.equalise) cv::equalizeHist(face, face);

        cv::Mat valley = valleyImage(face, config.valleyCloseRadius);  // eq. 4.7
        cv::Mat inner;
        cv::erode(region, inner, disk(2), {-1, -1}, 1, cv::BORDER_CONSTANT, 0);
        valley.setTo(0, inner == 0);
        const double threshold = valleyThreshold(valley, inner, config.valleyFraction, config.minValley);
        cv::Mat binary = valley > threshold;
        binary = closeWithDisk(binary, config.blockCloseRadius);
        if (debug && faceWidth == grey.cols) debug->blocks = binary.clone();

        // Rules 2 (area) and 3 (eccentricity) per block; the face's area is about canonical^2.
        cv::Mat labels, stats, centroids;
        const int count = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
        std::vector<Block> blocks;
        const double faceArea = canonical * canonical;
        for (int i = 1; i < count; ++i) {
            const double area = stats.at<int>(i, cv::CC_STAT_AREA);
            if (area < config.minAreaRatio * faceArea || area > config.maxAreaRatio * faceArea) continue;
            const cv::Rect b(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                             stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
            const cv::Moments m = cv::moments(labels(b) == i, true);
            if (eccentricity(m) > config.maxEccentricity) continue;
            blocks.push_back({cv::Point2f(b.x + static_cast<float>(m.m10 / m.m00), b.y + static_cast<float>(m.m01 / m.m00)), area});
        }
        if (debug) debug->blocksKept += static_cast<int>(blocks.size());

        cv::Mat rowSums;  // rule 1 is evaluated inside each implied face box
        const cv::Rect all(0, 0, size.width, size.height);
        for (size_t i = 0; i < blocks.size(); ++i)
            for (size_t j = i + 1; j < blocks.size(); ++j) {
                const Block& a = blocks[i].centre.x <= blocks[j].centre.x ? blocks[i] : blocks[j];
                const Block& b = &a == &blocks[i] ? blocks[j] : blocks[i];
                if (std::min(a.area, b.area) < config.minAreaSimilarity * std::max(a.area, b.area)) continue;  // rule 3
                const cv::Point2f d = b.centre - a.centre;
                const double distance = std::hypot(d.x, d.y);
                if (distance < config.minDistance * canonical || distance > config.maxDistance * canonical) continue;  // rule 4
                if (std::abs(d.y) > maxTilt * d.x) continue;
                // The face this pair implies (eq. 4.12) must be skin and lie mostly in the crop.
                const cv::Rect2d implied = faceFromEyes(a.centre, b.centre, boxConfig, 0.0).boundingBox();
                const cv::Rect boxPx = cv::Rect(cvFloor(implied.x), cvFloor(implied.y), cvCeil(implied.width), cvCeil(implied.height));
                const cv::Rect inside = boxPx & all;
                if (inside.area() < 0.5 * boxPx.area() || inside.height < 4) continue;
                if (cv::countNonZero(region(inside)) < config.minFaceSkin * boxPx.area()) continue;
                // Rule 1: the eye row is near the peak of the valley projection in the box's upper part.
                const int upperRows = std::max(2, static_cast<int>(config.upperFraction * inside.height));
                const int first = static_cast<int>(config.skipTopFraction * inside.height);
                if (first + 1 >= upperRows) continue;
                const cv::Rect upper(inside.x, inside.y, inside.width, upperRows);
                const int peakRow = upper.y + projectionPeakRow(valley(upper), first, upperRows);
                const double eyeRow = 0.5 * (a.centre.y + b.centre.y);
                if (std::abs(eyeRow - peakRow) > config.peakTolerance * boxPx.height) continue;
                const double r = patchCorrelation(face, a.centre, b.centre, patchRadius, config.mirrorSecondEye);  // rule 5
                if (debug) debug->pairsTested++, debug->bestCorrelation = std::max(debug->bestCorrelation, r);
                if (r <= config.minCorrelation) continue;
                const float back = static_cast<float>(1.0 / scale);
                found.push_back(EyePair{a.centre * back, b.centre * back, r});
            }
    }
    return found;
}

}  // namespace mf::detect
