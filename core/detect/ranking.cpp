#include "core/detect/ranking.h"

#include "core/detect/matching.h"

#include <algorithm>
#include <cmath>

namespace mf::detect {

bool isUnderFace(const Face& lower, const Face& upper, const ScanConfig& scan, const FaceBoxConfig& box) {
    const cv::Point2f axis = upper.rightEye - upper.leftEye;
    const double d = std::hypot(axis.x, axis.y);
    if (d <= 0.0 || cv::norm(lower.rightEye - lower.leftEye) > scan.featureScale * d) return false;
    const cv::Point2d e(axis.x / d, axis.y / d), n(-e.y, e.x);  // n: towards upper's chin
    for (cv::Point2f p : {lower.leftEye, lower.rightEye}) {
        const cv::Point2d q = cv::Point2d(p - upper.leftEye) / d;
        const double x = q.dot(e), y = q.dot(n);
        if (y < scan.featureDepth || y > scan.maxFeatureDepth || x < -box.left || x > 1.0 + box.right) return false;
    }
    return true;
}

bool isPartOf(const Face& inner, const Face& outer, const ScanConfig& scan) {
    const cv::Rect2d a = inner.boundingBox();
    // The eye cascade vouches better for the inner pair: the outer one is a wider pair of the same face
    // (an eye and an ear or a hair edge), not the face the inner pair is a part of.
    if (inner.eyeSupport > std::max(0, outer.eyeSupport)) return false;
    return cv::norm(outer.rightEye - outer.leftEye) >= scan.partScale * cv::norm(inner.rightEye - inner.leftEye) &&
           (a & outer.boundingBox()).area() > scan.maxContainment * a.area();
}

std::vector<Face> rankFaces(std::vector<Face> faces, const DetectorConfig& config) {
    const ScanConfig& scan = config.scan;
    if (scan.enabled) {
        // The dark pairs under a face's eyes (nostrils, mouth corners, teeth; chin, necklace and
        // collar further down) pass the check at their own scale, their "mouth" being the chin or
        // a fold, and may score higher than the face: the face, not its parts, is kept. Pairs above
        // the eyes (brows) are left to the overlap rule below, which compares scores.
        std::vector<Face> upper;
        for (const Face& f : faces)
            if (std::none_of(faces.begin(), faces.end(),
                             [&](const Face& o) { return &o != &f && isUnderFace(f, o, scan, config.box); }))
                upper.push_back(f);
        faces = std::move(upper);
    }
    if (scan.enabled && scan.partScale > 0.0) {
        // Dark pairs inside a face (between spectacle rims, a lid and a brow, an eye and a nostril)
        // pass the check at their own scale and may outscore it; a face contains no smaller face,
        // so they go, whatever they score.
        std::vector<Face> wholes;
        for (const Face& f : faces) {
            const auto contains = [&](const Face& o) { return &o != &f && isPartOf(f, o, scan); };
            if (std::none_of(faces.begin(), faces.end(), contains)) wholes.push_back(f);
        }
        faces = std::move(wholes);
    }
    const double maxContainment = scan.enabled ? scan.maxContainment : 1.0;
    // Eye support first (unmeasured counts as none), then the score: see EyeCheckConfig::supportWindows.
    std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) {
        const int sa = std::max(0, a.eyeSupport), sb = std::max(0, b.eyeSupport);
        return sa != sb ? sa > sb : a.score > b.score;
    });
    std::vector<Face> kept;
    auto clashes = [&](const Face& k, const Face& f) {
        const cv::Rect2d a = k.boundingBox(), b = f.boundingBox();
        const double shared = (a & b).area();
        return iou(a, b) > config.duplicateIoU || shared > maxContainment * std::min(a.area(), b.area());
    };
    for (const Face& f : faces)
        if (std::none_of(kept.begin(), kept.end(), [&](const Face& k) { return clashes(k, f); })) kept.push_back(f);
    return kept;
}

}  // namespace mf::detect
