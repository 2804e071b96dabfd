#pragma once
// The chapter-4 face detector (Figure 4.1): colour check, luminance normalisation, skin
// segmentation, face candidates, eye-pair verification, tilted face boxes.

#include "core/detect/config.h"
#include "core/detect/face_box.h"
#include "core/util/result.h"

#include <opencv2/core.hpp>

#include <vector>

namespace mf::detect {

// The intermediate images of Figure 4.9, at the working resolution.
struct DetectDebug {
    cv::Mat skin;          // (b) skin colour segmentation
    cv::Mat noiseReduced;  // (c) regions above the area threshold (eq. 4.4)
    cv::Mat candidates;    // (d)-(e) separated, filled regions passing the aspect rule
    cv::Mat eyes;          // the eye blocks found in each candidate (Figure 4.4 (e))
    double luminanceRatio = 1.0;  // eq. 4.1
    bool luminanceAdjusted = false;
};

// Step 1 of Figure 4.1: an error unless the image is a non-empty 8-bit colour image.
Status checkColourImage(const cv::Mat& image);

// Detects faces in an 8-bit BGR image. Errors for empty or greyscale input.
Result<std::vector<Face>> detectFaces(const cv::Mat& bgr, const DetectorConfig& config = {},
                                      DetectDebug* debug = nullptr);

// A copy of the image with each face's tilted box, eye centres and score drawn on it.
cv::Mat drawFaces(const cv::Mat& bgr, const std::vector<Face>& faces);

}  // namespace mf::detect
