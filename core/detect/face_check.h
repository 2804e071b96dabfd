#pragma once
// Verification of an eye-pair hypothesis in the face frame it implies (eqs. 4.10-4.12): the grey
// image and skin mask are resampled so that the eyes lie on one row, eyeDistance px apart, and the
// document's rule 5 plus face-structure checks (ours) are measured there, independent of tilt and size.

#include "core/detect/config.h"

#include <opencv2/core.hpp>

namespace mf::detect {

struct FaceEvidence {
    double cheekSkin = 0.0;       // skin fraction of the nose-and-cheeks box under the eyes
    double correlation = 0.0;     // rule 5, eq. 4.9 (second eye mirrored)
    double eyeBridgeRatio = 1.0;  // eye grey (darkest spot) / nose-bridge grey (the bridge is no valley)
    double eyeCheekRatio = 1.0;   // eye grey / cheek grey (the larger of the two eyes' ratios)
    double bridgeSkin = 0.0;      // skin fraction of the nose bridge between the eyes
    double mouthRatio = 1.0;      // darkest row of the mouth band / mean grey of nose and cheeks
    bool inside = false;          // the eye-and-cheek area lies inside the image
};

// The affine map from the normalised face (eyes at their canonical places) to image pixels, as
// used with cv::WARP_INVERSE_MAP.
cv::Matx23d normalisedFaceToImage(cv::Point2f leftEye, cv::Point2f rightEye, const ScanConfig& scan,
                                  const FaceBoxConfig& box);

// The normalised face's size and its left/right eye positions.
cv::Size normalisedFaceSize(const ScanConfig& scan, const FaceBoxConfig& box);
cv::Point2f normalisedEye(bool right, const ScanConfig& scan, const FaceBoxConfig& box);

// The mean of the CV_8U image over `box`, a box of the normalised face, each of its pixels sampled at
// the nearest image pixel to where toImage maps it (0 outside the image): the face check reads two
// small boxes of the skin mask, which costs less than warping the whole face.
double sampledMean(const cv::Mat& image, const cv::Matx23d& toImage, cv::Rect box);

// The evidence for the pair. The grey measurements (the costlier half) are left at their defaults when
// the cheeks' skin fraction is below skinFloor (0: always measured): the caller passes the least cheek
// skin with which a pair can still be accepted.
FaceEvidence measureFace(const cv::Mat& grey, const cv::Mat& skin, cv::Point2f leftEye, cv::Point2f rightEye,
                         const ScanConfig& scan, const EyeConfig& eyes, const FaceBoxConfig& box,
                         double skinFloor = 0.0);

// The skin part of the face check: the eye-and-cheek area lies in the image, nose, cheeks and
// bridge are skin.
bool fitsSkin(const FaceEvidence& e, const ScanConfig& scan);
// The contrast part: each eye darker than bridge and cheek, the mouth darker than the nose band,
// each ratio at most its bound plus `slack`.
bool hasFaceContrasts(const FaceEvidence& e, const ScanConfig& scan, double slack = 0.0);
// Both parts.
bool acceptFace(const FaceEvidence& e, const ScanConfig& scan);

// One number to rank overlapping hypotheses: rule 5's correlation plus the three contrasts.
double faceScore(const FaceEvidence& e);

}  // namespace mf::detect
