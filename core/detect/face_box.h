#pragma once
// The face region from an eye pair, tilted with the eye line (section 4.4.3, eqs. 4.10-4.12).

#include "core/detect/config.h"

#include <opencv2/core.hpp>

#include <array>

namespace mf::detect {

struct Face {
    // Corners in drawing order: A (above P1), B (above P2), D (below P2), C (below P1).
    std::array<cv::Point2f, 4> corners;
    cv::Point2f leftEye, rightEye;  // P1, P2 in image pixels
    double tiltDegrees = 0.0;       // theta of eq. 4.12, clockwise on screen (image y points down)
    double score = 0.0;             // the eyes' similarity, eq. 4.9
    // Windows the eye cascade accepts at the weaker eye, up to EyeCheckConfig::supportWindows;
    // -1: not measured (the document's search, or the eye check off).
    int eyeSupport = -1;

    cv::Rect2d boundingBox() const;  // the axis-aligned box around the corners (for evaluation)
    void scaleBy(double factor);     // corners and eyes times factor (working -> input resolution)
};

// Eq. 4.11's rotation angle theta = atan((y2 - y1) / (x2 - x1)), in degrees.
double tiltDegrees(cv::Point2f p1, cv::Point2f p2);

// Eqs. 4.10 and 4.12: in the frame x' along P1P2, y' towards the forehead, the box is
// A(-d1, d3), B(d12 + d2, d3), C(-d1, -d4), D(d12 + d2, -d4), mapped back to the image; the
// distances d1..d4 are the config's multiples of the eye distance d12.
Face faceFromEyes(cv::Point2f p1, cv::Point2f p2, const FaceBoxConfig& config, double score);

}  // namespace mf::detect
