#include "core/detect/haar_baseline.h"

#include "core/detect/window_cascade.h"

#include <opencv2/imgproc.hpp>

namespace mf::detect {

Result<HaarDetector> HaarDetector::load(const std::string& path) {
    const std::string file = path.empty() ? debianCascade(kFaceCascade) : path;
    if (file.empty())
        return Error{kFaceCascade + " not found in /usr/share/opencv4/haarcascades (install Debian's opencv-data)"};
    HaarDetector detector;
    detector.path_ = file;
    try {
        if (!detector.cascade_.load(file)) return Error{"cannot load the Haar cascade '" + file + "'"};
    } catch (const cv::Exception& e) {
        return Error{"cannot load the Haar cascade '" + file + "': " + e.what()};
    }
    return detector;
}

std::vector<cv::Rect2d> HaarDetector::detect(const cv::Mat& bgr) {
    cv::Mat grey = bgr.channels() == 1 ? bgr.clone() : cv::Mat();
    if (grey.empty()) cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::equalizeHist(grey, grey);
    std::vector<cv::Rect> found;
    cascade_.detectMultiScale(grey, found, 1.1, 5, 0, {20, 20});
    return {found.begin(), found.end()};
}

}  // namespace mf::detect
