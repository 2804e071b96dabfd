#pragma once
// The Viola-Jones baseline the detector is compared with: OpenCV's haarcascade_frontalface_default.xml
// with scaleFactor 1.1, minNeighbors 5, minSize 20x20 on the histogram-equalised grey image.

#include "core/util/result.h"

#include <opencv2/objdetect.hpp>

#include <string>
#include <vector>

namespace mf::detect {

class HaarDetector {
public:
    // Loads the cascade from path, or when empty from the Debian opencv-data folders.
    static Result<HaarDetector> load(const std::string& path = {});

    std::vector<cv::Rect2d> detect(const cv::Mat& bgr);
    const std::string& path() const { return path_; }

private:
    cv::CascadeClassifier cascade_;
    std::string path_;
};

}  // namespace mf::detect
