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

cv::Mat valleyImage(const cv::Mat& grey, int radius) {
    return closeWithDisk(grey, radius) - grey;  // saturating: closing never darkens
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

std::vector<EyeBlock> findBlocks(const cv::Mat& binary, double minArea, double maxArea, double maxEccentricity,
                                 cv::Point offset) {
    thread_local RunComponents found;
    found.find(binary, 8);
    std::vector<EyeBlock> blocks;
    for (const RunComponent& component : found.components()) {
        const double area = static_cast<double>(component.area);
        if (area < minArea || area > maxArea) continue;  // rule 2
        const cv::Moments m = component.moments();
        if (eccentricity(m) > maxEccentricity) continue;  // rule 3
        const cv::Point at = component.box.tl() + offset;
        blocks.push_back({{static_cast<float>(at.x + m.m10 / m.m00), static_cast<float>(at.y + m.m01 / m.m00)}, area});
    }
    return blocks;
}

PairRules::PairRules(const EyeConfig& config, double faceWidth)
    : minAreaSimilarity(config.minAreaSimilarity),
      minDistance(config.minDistance * faceWidth),
      maxDistance(config.maxDistance * faceWidth),
      maxTilt(std::tan(config.maxTiltDegrees * std::numbers::pi / 180.0)) {}

bool PairRules::accept(const EyeBlock& left, const EyeBlock& right) const {
    if (std::min(left.area, right.area) < minAreaSimilarity * std::max(left.area, right.area)) return false;  // rule 3
    const cv::Point2f d = right.centre - left.centre;
    const double distance = std::hypot(d.x, d.y);
    if (distance < minDistance || distance > maxDistance) return false;  // rule 4
    return std::abs(d.y) <= maxTilt * d.x;
}

namespace {

// A candidate resampled for the eye search: its grey crop (INTER_AREA when reduced, INTER_LINEAR when
// enlarged by `scale`), its skin region, and eq. 4.7's valley image, cleared outside the region's
// interior (the hair and background edges at its rim are valleys too).
struct ResampledCandidate {
    cv::Mat face, region, inner, valley;
};

ResampledCandidate resampleCandidate(const cv::Mat& grey, const cv::Mat& mask, cv::Size size, double scale,
                                     const EyeConfig& config) {
    ResampledCandidate c;
    c.face.create(size, CV_8U);
    if (scale < 1.0) {
        thread_local AreaResizeBuffers buffers;
        resizeAreaTo(grey, c.face, buffers);
    } else {
        cv::resize(grey, c.face, size, 0, 0, cv::INTER_LINEAR);
    }
    cv::resize(mask, c.region, size, 0, 0, cv::INTER_NEAREST);
    c.valley = valleyImage(c.face, config.valleyCloseRadius);
    cv::erode(c.region, c.inner, disk(2), {-1, -1}, 1, cv::BORDER_CONSTANT, 0);
    c.valley.setTo(0, c.inner == 0);
    return c;
}

// Binarisation threshold (section 4.4.1 step 1): the valley value exceeded by the darkest
// `fraction` of the skin region's pixels (`inside`), and at least minValley.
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

// The valley image binarised above `threshold` and closed with the document's disk (Figure 4.4 (e)).
cv::Mat valleyBlocks(const cv::Mat& valley, double threshold, const EyeConfig& config) {
    return closeWithDisk(valley > threshold, config.blockCloseRadius);
}

// Rule 1: the row where the horizontal projection of the valley image peaks (Figure 4.3), between
// firstRow (the rows above, hairline and forehead rim, are skipped) and endRow.
int projectionPeakRow(const cv::Mat& valley, int firstRow, int endRow) {
    cv::Mat rows;
    cv::reduce(valley(cv::Range(firstRow, endRow), cv::Range::all()), rows, 1, cv::REDUCE_SUM, CV_32F);
    cv::GaussianBlur(rows, rows, {1, 5}, 0);
    cv::Point peak;
    cv::minMaxLoc(rows, nullptr, nullptr, nullptr, &peak);
    return firstRow + peak.y;
}

// Calls visit(left, right) for every pair of blocks that passes rules 3-4 (PairRules).
template <class Visit>
void forEachEyePair(const std::vector<EyeBlock>& blocks, const PairRules& rules, Visit visit) {
    for (size_t i = 0; i < blocks.size(); ++i)
        for (size_t j = i + 1; j < blocks.size(); ++j) {
            const EyeBlock& a = blocks[i].centre.x <= blocks[j].centre.x ? blocks[i] : blocks[j];
            const EyeBlock& b = &a == &blocks[i] ? blocks[j] : blocks[i];
            if (rules.accept(a, b)) visit(a, b);
        }
}

// Rule 5's correlation of a pair (eq. 4.9, the second eye mirrored) with the patch radius scaled to the
// face width.
double pairCorrelation(const cv::Mat& face, const EyeBlock& a, const EyeBlock& b, double faceWidth,
                       const EyeConfig& config, EyeDebug* debug) {
    const int radius = std::max(2, static_cast<int>(std::lround(config.patchRadiusFraction * faceWidth)));
    const double r = patchCorrelation(face, a.centre, b.centre, radius, true);
    if (debug) debug->pairsTested++, debug->bestCorrelation = std::max(debug->bestCorrelation, r);
    return r;
}

}  // namespace

std::optional<EyePair> findEyePair(const cv::Mat& grey, const cv::Mat& mask, const EyeConfig& config, EyeDebug* debug) {
    if (grey.empty() || grey.cols < 4 || grey.rows < 4) return std::nullopt;
    // Resample to the canonical width so the document's pixel radii fit every face size.
    const double scale = static_cast<double>(config.canonicalWidth) / grey.cols;
    const cv::Size size(config.canonicalWidth, std::max(4, static_cast<int>(std::lround(grey.rows * scale))));
    const ResampledCandidate c = resampleCandidate(grey, mask, size, scale, config);

    const int upperRows = std::max(2, static_cast<int>(config.upperFraction * size.height));
    const int peakRow = projectionPeakRow(c.valley, static_cast<int>(config.skipTopFraction * size.height), upperRows);
    const cv::Rect upper(0, 0, size.width, upperRows);
    const cv::Mat binary =
        valleyBlocks(c.valley, valleyThreshold(c.valley(upper), c.inner(upper), config.valleyFraction, config.minValley),
                     config);
    if (debug) debug->blocks = binary;

    const double candidateArea = std::max(1, cv::countNonZero(c.region));
    std::vector<EyeBlock> blocks = findBlocks(binary, config.minAreaRatio * candidateArea,
                                              config.maxAreaRatio * candidateArea, config.maxEccentricity);
    std::erase_if(blocks, [&](const EyeBlock& b) {
        return b.centre.y > config.upperFraction * binary.rows ||                 // rule 2: the upper part
               std::abs(b.centre.y - peakRow) > config.peakTolerance * binary.rows;  // rule 1
    });
    if (debug) debug->blocksKept = static_cast<int>(blocks.size());

    std::optional<EyePair> best;  // rule 5: the most similar pair above minCorrelation
    forEachEyePair(blocks, PairRules(config, size.width), [&](const EyeBlock& a, const EyeBlock& b) {
        const double r = pairCorrelation(c.face, a, b, size.width, config, debug);
        if (r > config.minCorrelation && (!best || r > best->similarity)) best = EyePair{a.centre, b.centre, r};
    });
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
    const double minFace = std::max(4.0, static_cast<double>(config.minFaceWidth));
    const double step = std::max(1.05, config.scaleStep);
    for (double faceWidth = grey.cols; faceWidth >= minFace; faceWidth /= step) {
        // Resample so that the hypothesised face width becomes the canonical width.
        const double scale = canonical / faceWidth;
        const cv::Size size(std::max(4, static_cast<int>(std::lround(grey.cols * scale))),
                            std::max(4, static_cast<int>(std::lround(grey.rows * scale))));
        if (size.area() > config.maxCanonicalPixels) break;
        const ResampledCandidate c = resampleCandidate(grey, mask, size, scale, config);
        const cv::Mat binary =
            valleyBlocks(c.valley, valleyThreshold(c.valley, c.inner, config.valleyFraction, config.minValley), config);
        if (debug && faceWidth == grey.cols) debug->blocks = binary;

        // Rules 2 (area) and 3 (eccentricity) per block; the face's area is about canonical^2.
        const double faceArea = canonical * canonical;
        const std::vector<EyeBlock> blocks = findBlocks(binary, config.minAreaRatio * faceArea,
                                                        config.maxAreaRatio * faceArea, config.maxEccentricity);
        if (debug) debug->blocksKept += static_cast<int>(blocks.size());

        const cv::Rect all(0, 0, size.width, size.height);
        const auto passesFaceBox = [&](const EyeBlock& a, const EyeBlock& b) {
            // The face this pair implies (eq. 4.12) must be skin and lie mostly in the crop.
            const cv::Rect2d implied = faceFromEyes(a.centre, b.centre, boxConfig, 0.0).boundingBox();
            const cv::Rect box(cvFloor(implied.x), cvFloor(implied.y), cvCeil(implied.width), cvCeil(implied.height));
            const cv::Rect inside = box & all;
            if (inside.area() < 0.5 * box.area() || inside.height < 4) return false;
            if (cv::countNonZero(c.region(inside)) < config.minFaceSkin * box.area()) return false;
            // Rule 1: the eye row is near the peak of the valley projection in the box's upper part.
            const int upperRows = std::max(2, static_cast<int>(config.upperFraction * inside.height));
            const int first = static_cast<int>(config.skipTopFraction * inside.height);
            if (first + 1 >= upperRows) return false;
            const cv::Rect upper(inside.x, inside.y, inside.width, upperRows);
            const int peakRow = upper.y + projectionPeakRow(c.valley(upper), first, upperRows);
            return std::abs(0.5 * (a.centre.y + b.centre.y) - peakRow) <= config.peakTolerance * box.height;
        };
        const float back = static_cast<float>(1.0 / scale);
        forEachEyePair(blocks, PairRules(config, canonical), [&](const EyeBlock& a, const EyeBlock& b) {
            if (!passesFaceBox(a, b)) return;
            const double r = pairCorrelation(c.face, a, b, canonical, config, debug);
            if (r > config.minCorrelation) found.push_back(EyePair{a.centre * back, b.centre * back, r});
        });
    }
    return found;
}

}  // namespace mf::detect
