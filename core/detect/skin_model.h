#pragma once
// An image-adaptive skin model (ours; AdaptiveSkinConfig, README "Adaptive skin"): a
// Gaussian in CbCr (eq. 3.2) fitted to the cheeks of the faces in the photo that the eye cascade
// vouches for, then used to drop the other faces whose cheeks are not that colour. The fixed
// boxes of Table 4.1 and eq. 3.25 cover every skin under every light, and with it warm wood,
// hands in another light, clothing; within one photo the faces' skin is far tighter than that.

#include "core/detect/config.h"
#include "core/detect/face_box.h"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace mf::detect {

struct SkinModel {
    cv::Vec2d mean;           // (Cb, Cr)
    cv::Matx22d inverse;      // inverse covariance
};

// The CbCr of the cheek area of a face (between the pupils, 0.35 to 1.3 eye distances under the eye
// line, in the face's tilted frame) on a fixed grid of samples, from the BGR image.
std::vector<cv::Vec2d> cheekColours(const cv::Mat& bgr, const Face& face);

// The model fitted to the cheeks of the faces with eyeSupport >= config.minSupport, or none when
// they give fewer than config.minSamples samples. The spread is floored at config.minSpread.
std::optional<SkinModel> fitSkinModel(const cv::Mat& bgr, const std::vector<Face>& faces,
                                      const AdaptiveSkinConfig& config);

// The squared Mahalanobis distance of a CbCr colour from the model.
double skinDistance2(const SkinModel& model, cv::Vec2d cbcr);

// The share of a face's cheek samples within config.maxDistance (Mahalanobis) of the model.
double skinShare(const SkinModel& model, const cv::Mat& bgr, const Face& face, const AdaptiveSkinConfig& config);

// Drops the faces below config.minSupport whose cheeks share less than config.minShare of the
// model's colour; without a model (no vouched face in the photo) all faces are kept.
std::vector<Face> keepSkinConsistent(std::vector<Face> faces, const cv::Mat& bgr, const AdaptiveSkinConfig& config);

}  // namespace mf::detect
