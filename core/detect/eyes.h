#pragma once
// Eye-pair verification of a face candidate (section 4.4): the valley image (eq. 4.7), its
// horizontal projection, binarisation, closing, and rules 1-5 with the correlation of eq. 4.9.
// The valley blocks and the pair rules are shared with the eye-pair scan (eye_scan.h).

#include "core/detect/config.h"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace mf::detect {

// Eq. 4.7: V = close(I, disk of radius) - I; dark, small features (eyes, brows) come out bright.
cv::Mat valleyImage(const cv::Mat& grey, int radius);

// A round structuring element of the given radius (the document's "disk").
cv::Mat disk(int radius);

// Closing with disk(radius), the document's closing.
cv::Mat closeWithDisk(const cv::Mat& image, int radius);
// The same into `closed`, with `scratch`: both of image's size and type already (e.g. views of
// larger buffers, whose neighbouring pixels are not the image's), so that nothing is allocated.
void closeWithDisk(const cv::Mat& image, int radius, cv::Mat& closed, cv::Mat& scratch);

// Eccentricity of the ellipse with the same second moments as a region (eq. 4.8's e(S)).
double eccentricity(const cv::Moments& m);

// Eq. 4.9, the correlation coefficient of the two discs of this radius centred at a and b
// (the second mirrored left-right when mirror is set). In [-1, 1]; 0 when either disc is flat.
double patchCorrelation(const cv::Mat& grey, cv::Point2f a, cv::Point2f b, int radius, bool mirror);

// A valley block: an 8-connected component of a binarised valley image.
struct EyeBlock {
    cv::Point2f centre;  // its centroid
    double area = 0.0;   // its pixel count
};

// The blocks of `binary` (CV_8U, non-zero = set) with an area in [minArea, maxArea] (rule 2) and an
// eccentricity of at most maxEccentricity (rule 3), in raster order of their first pixels; centres in
// binary's pixels plus `offset`.
std::vector<EyeBlock> findBlocks(const cv::Mat& binary, double minArea, double maxArea, double maxEccentricity,
                                 cv::Point offset = {});

// Rules 3 (similar areas) and 4 (the eye distance within [minDistance, maxDistance] of the face width)
// and the eye line's tilt, for a face `faceWidth` pixels wide.
struct PairRules {
    PairRules(const EyeConfig& config, double faceWidth);
    // For blocks `left` and `right` with left.centre.x <= right.centre.x.
    bool accept(const EyeBlock& left, const EyeBlock& right) const;

    double minAreaSimilarity, minDistance, maxDistance;  // distances in pixels
    double maxTilt;                                      // tan of EyeConfig::maxTiltDegrees
};

struct EyePair {
    cv::Point2f left, right;  // in the candidate's pixels (left = smaller x)
    double similarity = 0.0;  // eq. 4.9 of the chosen pair
};

struct EyeDebug {
    cv::Mat blocks;  // the binarised, closed valley blocks at the canonical width (Figure 4.4 (e))
    int blocksKept = 0, pairsTested = 0;  // blocks passing rules 1-3, pairs passing rule 4
    double bestCorrelation = -1.0;
};

// Looks for the eye pair in a candidate: its grey crop (CV_8U) and filled skin mask (any
// resolution with the same aspect; it is resampled with the crop).
std::optional<EyePair> findEyePair(const cv::Mat& grey, const cv::Mat& mask, const EyeConfig& config,
                                   EyeDebug* debug = nullptr);

// The multi-scale search (EyeConfig::multiScale): every eye pair found in the candidate under the
// face-width hypotheses region width, /scaleStep, ... (>= minFaceWidth), each checked against the
// face box it implies (eq. 4.12 with `box`): skin fraction, rule 1 within the box, rules 2-5.
// Positions are in the crop's pixels; several pairs may describe the same face.
std::vector<EyePair> findEyePairs(const cv::Mat& grey, const cv::Mat& mask, const EyeConfig& config,
                                  const FaceBoxConfig& box, EyeDebug* debug = nullptr);

}  // namespace mf::detect
