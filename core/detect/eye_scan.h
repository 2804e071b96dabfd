#pragma once
// The eye-pair scan (ScanConfig, README "Eye-pair scan"): valley blocks (eq. 4.7) near skin over
// an image pyramid, paired by rules 3-4 and verified in the face frame each pair implies
// (face_check.h). Skin thus serves as evidence for a face, not as its outline, so faces merged
// with warm background, hair or each other in the skin mask are still found.

#include "core/detect/config.h"
#include "core/detect/window_cascade.h"
#include "core/detect/face_box.h"
#include "core/detect/face_check.h"

#include <opencv2/core.hpp>

#include <vector>

namespace mf::detect {

struct ScanDebug {
    cv::Mat blocks;  // the valley blocks of every level, at grey's size
    // Every pair that passed rules 3-4, accepted or not, with its evidence (for tuning and tests).
    std::vector<Face> tested;
    std::vector<FaceEvidence> evidence;
};

// The cascades of the learned checks (window_cascade.h); null: that check is off.
struct Cascades {
    WindowCascade* eyes = nullptr;   // the eye check (EyeCheckConfig)
    WindowCascade* faces = nullptr;  // the face cascade's route and veto (FaceCascadeConfig; needs `eyes`)
};

// Faces in the grey image (CV_8U) with its skin mask (same size), before duplicate removal;
// score = faceScore. With the eye cascade, a pair must also pass the learned eye check
// (config.eyeCheck's veto), and each face carries its eyeSupport for the ranking; with the face
// cascade too, pairs with one eye confirmed only need a face window, and pairs the checks reject may
// be accepted by the face-cascade route.
std::vector<Face> scanFaces(const cv::Mat& grey, const cv::Mat& skin, const DetectorConfig& config,
                            ScanDebug* debug = nullptr, const Cascades& cascades = {});

}  // namespace mf::detect
