#pragma once
// Synthetic test photos with known answers: a skin-coloured ellipse with two dark eyes on a blue
// background, optionally rotated about the image centre.

#include <opencv2/core.hpp>

namespace mf::detect::test {

inline const cv::Scalar kSkinBgr(120, 150, 200);   // R 200, G 150, B 120: skin by every rule
inline const cv::Scalar kBackgroundBgr(200, 80, 40);  // blue: never skin

struct SyntheticFace {
    cv::Mat image;
    cv::Point2f leftEye, rightEye;  // where the eyes were drawn
};

// A 300x300 photo: face centre (150, 160), half-axes 60 x 80, eyes 50 px apart at y = 140;
// rotated anticlockwise on screen by rotationDegrees about (150, 150).
SyntheticFace makeSyntheticFace(double rotationDegrees = 0.0);

}  // namespace mf::detect::test
