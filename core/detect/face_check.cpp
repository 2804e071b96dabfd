#include "core/detect/face_check.h"

#include "core/detect/eyes.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace mf::detect {

cv::Size normalisedFaceSize(const ScanConfig& scan, const FaceBoxConfig& box) {
    const double d = scan.eyeDistance;
    return {static_cast<int>(std::lround((box.left + 1.0 + box.right) * d)),
            static_cast<int>(std::lround((box.above + box.below) * d))};
}

cv::Point2f normalisedEye(bool right, const ScanConfig& scan, const FaceBoxConfig& box) {
    const double d = scan.eyeDistance;
    return {static_cast<float>((box.left + (right ? 1.0 : 0.0)) * d), static_cast<float>(box.above * d)};
}

cv::Matx23d normalisedFaceToImage(cv::Point2f leftEye, cv::Point2f rightEye, const ScanConfig& scan,
                                  const FaceBoxConfig& box) {
    // One normalised pixel steps e along the eye line and n across it (image y points down, so n
    // is e turned clockwise on screen); the left eye's canonical place maps onto the left eye.
    const cv::Point2d e = cv::Point2d(rightEye - leftEye) / static_cast<double>(scan.eyeDistance);
    const cv::Point2d n(-e.y, e.x);
    const cv::Point2d u = normalisedEye(false, scan, box);
    const cv::Point2d t = cv::Point2d(leftEye) - u.x * e - u.y * n;
    return {e.x, n.x, t.x, e.y, n.y, t.y};
}

namespace {

double meanIn(const cv::Mat& image, cv::Rect r) {
    r &= cv::Rect(0, 0, image.cols, image.rows);
    return r.area() > 0 ? cv::mean(image(r))[0] : 0.0;
}

cv::Rect centred(cv::Point2f c, double w, double h) {
    return {static_cast<int>(std::lround(c.x - 0.5 * w)), static_cast<int>(std::lround(c.y - 0.5 * h)),
            std::max(1, static_cast<int>(std::lround(w))), std::max(1, static_cast<int>(std::lround(h)))};
}

// The darkest mean of a side x side box whose centre lies within `reach` px of c (an iris or pupil,
// which stays dark behind a bright spectacle lens or a lid highlight), from the integral image
// (CV_32S) of the normalised face.
double darkestSpot(const cv::Mat& sums, cv::Point2f c, double side, int reach) {
    const cv::Rect inside(0, 0, sums.cols - 1, sums.rows - 1);
    double darkest = 255.0;
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
            const cv::Rect r = centred({c.x + static_cast<float>(dx), c.y + static_cast<float>(dy)}, side, side) & inside;
            if (r.area() == 0) continue;
            const double sum = sums.at<int>(r.y + r.height, r.x + r.width) - sums.at<int>(r.y, r.x + r.width) -
                               sums.at<int>(r.y + r.height, r.x) + sums.at<int>(r.y, r.x);
            darkest = std::min(darkest, sum / r.area());
        }
    return darkest;
}

double ratio(double a, double b) {
    return b > 0.0 ? a / b : 1.0;
}

}  // namespace

double sampledMean(const cv::Mat& image, const cv::Matx23d& m, cv::Rect box) {
    if (box.area() <= 0) return 0.0;
    long sum = 0;
    for (int y = box.y; y < box.y + box.height; ++y) {
        const double rowX = m(0, 1) * y + m(0, 2), rowY = m(1, 1) * y + m(1, 2);
        for (int x = box.x; x < box.x + box.width; ++x) {
            const int sx = cvRound(m(0, 0) * x + rowX), sy = cvRound(m(1, 0) * x + rowY);
            if (sx >= 0 && sy >= 0 && sx < image.cols && sy < image.rows) sum += image.at<uchar>(sy, sx);
        }
    }
    return static_cast<double>(sum) / box.area();
}

FaceEvidence measureFace(const cv::Mat& grey, const cv::Mat& skin, cv::Point2f leftEye, cv::Point2f rightEye,
                         const ScanConfig& scan, const EyeConfig& eyes, const FaceBoxConfig& box, double skinFloor) {
    FaceEvidence e;
    const cv::Size size = normalisedFaceSize(scan, box);
    const cv::Matx23d toImage = normalisedFaceToImage(leftEye, rightEye, scan, box);
    const double d = scan.eyeDistance;
    const cv::Point2f l = normalisedEye(false, scan, box), r = normalisedEye(true, scan, box);

    // The eyes and the area under them must lie in the image (the hair above may be cut off).
    const double x0 = l.x - 0.3 * d, x1 = r.x + 0.3 * d, y0 = l.y - 0.3 * d, y1 = l.y + 1.3 * d;
    e.inside = true;
    for (double cx : {x0, x1})
        for (double cy : {y0, y1}) {
            const double x = toImage(0, 0) * cx + toImage(0, 1) * cy + toImage(0, 2);
            const double y = toImage(1, 0) * cx + toImage(1, 1) * cy + toImage(1, 2);
            if (x < 0 || y < 0 || x >= grey.cols || y >= grey.rows) e.inside = false;
        }
    if (!e.inside) return e;

    // Nose, cheeks and upper lip: between the pupils, from just under the eyes to above the mouth.
    const cv::Rect cheeks(cvRound(l.x), cvRound(l.y + 0.35 * d), cvRound(d), cvRound(0.95 * d));
    e.cheekSkin = sampledMean(skin, toImage, cheeks) / 255.0;
    e.bridgeSkin = sampledMean(skin, toImage, centred({0.5f * (l.x + r.x), l.y}, 0.4 * d, 0.4 * d)) / 255.0;
    if (e.cheekSkin < skinFloor) return e;

    cv::Mat face;
    cv::warpAffine(grey, face, cv::Mat(toImage), size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);

    // Rule 5 with the document's patch radius scaled to the face width (EyeConfig::patchRadiusFraction).
    const int radius = std::max(2, static_cast<int>(std::lround(eyes.patchRadiusFraction * size.width)));
    e.correlation = patchCorrelation(face, l, r, radius, true);

    // Face structure (ours; the relations of Sinha's ratio template): each eye is darker than the
    // nose bridge between the eyes and than the cheek under it. An eye's grey is its darkest
    // iris-sized spot near the block, not the block's mean: behind a bright spectacle lens or a lid
    // highlight the pupil stays dark.
    const int reach = static_cast<int>(std::lround(scan.eyeSpotReach * d));
    cv::Mat sums;
    cv::integral(face, sums, CV_32S);
    const double eyeL = darkestSpot(sums, l, scan.eyeSpotSize * d, reach);
    const double eyeR = darkestSpot(sums, r, scan.eyeSpotSize * d, reach);
    const double bridge = meanIn(face, centred({0.5f * (l.x + r.x), l.y}, 0.3 * d, 0.3 * d));
    const float below = static_cast<float>(0.55 * d);
    const double cheekL = meanIn(face, centred({l.x, l.y + below}, 0.4 * d, 0.3 * d));
    const double cheekR = meanIn(face, centred({r.x, r.y + below}, 0.4 * d, 0.3 * d));
    e.eyeBridgeRatio = std::max(ratio(eyeL, bridge), ratio(eyeR, bridge));
    e.eyeCheekRatio = std::max(ratio(eyeL, cheekL), ratio(eyeR, cheekR));

    // The mouth is a dark horizontal band about one eye distance under the eyes.
    const cv::Rect mouthBand(cvRound(l.x), cvRound(l.y + 0.8 * d), cvRound(d), cvRound(0.6 * d));
    const cv::Rect noseBand(cvRound(l.x), cvRound(l.y + 0.35 * d), cvRound(d), cvRound(0.4 * d));
    cv::Mat rows;
    cv::reduce(face(mouthBand & cv::Rect(0, 0, size.width, size.height)), rows, 1, cv::REDUCE_AVG, CV_64F);
    double darkest = 0.0;
    cv::minMaxLoc(rows, &darkest);
    e.mouthRatio = ratio(darkest, meanIn(face, noseBand));
    return e;
}

bool fitsSkin(const FaceEvidence& e, const ScanConfig& scan) {
    return e.inside && e.cheekSkin >= scan.minCheekSkin && e.bridgeSkin >= scan.minBridgeSkin;
}

bool hasFaceContrasts(const FaceEvidence& e, const ScanConfig& scan, double slack) {
    return e.eyeBridgeRatio <= scan.maxEyeBridgeRatio + slack && e.eyeCheekRatio <= scan.maxEyeCheekRatio + slack &&
           e.mouthRatio <= scan.maxMouthRatio + slack;
}

bool acceptFace(const FaceEvidence& e, const ScanConfig& scan) {
    return fitsSkin(e, scan) && hasFaceContrasts(e, scan);
}

double faceScore(const FaceEvidence& e) {
    return e.correlation + (1.0 - e.eyeBridgeRatio) + (1.0 - e.eyeCheekRatio) + (1.0 - e.mouthRatio);
}

}  // namespace mf::detect
