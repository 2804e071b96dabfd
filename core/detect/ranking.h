#pragma once
// One box per face: the hypotheses of the document's search and of the eye-pair scan overlap (a
// face's eyes, its brows, its nostrils or mouth corners, even its collar form "pairs" that pass
// the face check at their own scale); this keeps one per face.

#include "core/detect/config.h"
#include "core/detect/face_box.h"

#include <vector>

namespace mf::detect {

// Whether `lower` lies under `upper` closer than a second head could (ScanConfig::featureDepth,
// maxFeatureDepth, featureScale): in upper's frame (eye distance 1, y towards the chin) both of
// lower's eyes are between featureDepth and maxFeatureDepth below upper's eye line and within its
// box's width, and lower's eye distance is at most featureScale times upper's.
bool isUnderFace(const Face& lower, const Face& upper, const ScanConfig& scan, const FaceBoxConfig& box);

// Whether `inner` is a part of `outer` (ScanConfig::partScale): more than maxContainment of inner's box
// lies in outer's, outer's eye distance is at least partScale times inner's, and inner has no more
// eye support (Face::eyeSupport) than outer.
bool isPartOf(const Face& inner, const Face& outer, const ScanConfig& scan);

// Drops faces under another face and parts of another face (scan on only), then keeps the
// better-supported (Face::eyeSupport), then better-scoring, of faces whose boxes overlap by more than
// duplicateIoU or share more than ScanConfig::maxContainment of the smaller box (with the scan off, the
// document's search alone, only the IoU rule applies).
std::vector<Face> rankFaces(std::vector<Face> faces, const DetectorConfig& config);

}  // namespace mf::detect
