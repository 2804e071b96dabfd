#include "synthetic_face.h"

#include <opencv2/imgproc.hpp>

namespace mf::detect::test {

SyntheticFace makeSyntheticFace(double rotationDegrees) {
    SyntheticFace face;
    face.image = cv::Mat(300, 300, CV_8UC3, kBackgroundBgr);
    cv::ellipse(face.image, {150, 160}, {60, 80}, 0, 0, 360, kSkinBgr, cv::FILLED);
    const cv::Point eyes[] = {{125, 140}, {175, 140}};
    for (cv::Point eye : eyes) cv::ellipse(face.image, eye, {9, 5}, 0, 0, 360, {40, 40, 60}, cv::FILLED);
    cv::ellipse(face.image, {150, 200}, {18, 5}, 0, 0, 360, {60, 60, 140}, cv::FILLED);  // mouth
    const cv::Mat rotation = cv::getRotationMatrix2D({150, 150}, rotationDegrees, 1.0);
    if (rotationDegrees != 0.0)
        cv::warpAffine(face.image, face.image, rotation, face.image.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                       kBackgroundBgr);
    auto moved = [&](cv::Point p) {
        return cv::Point2f(static_cast<float>(rotation.at<double>(0, 0) * p.x + rotation.at<double>(0, 1) * p.y + rotation.at<double>(0, 2)),
                           static_cast<float>(rotation.at<double>(1, 0) * p.x + rotation.at<double>(1, 1) * p.y + rotation.at<double>(1, 2)));
    };
    face.leftEye = moved(eyes[0]);
    face.rightEye = moved(eyes[1]);
    return face;
}

}  // namespace mf::detect::test
