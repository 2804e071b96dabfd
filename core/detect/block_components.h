#pragma once
// The valley blocks of a binary image as the scan reads them (eye_scan.cpp): its 8-connected
// components, in the order cv::findContours (RETR_CCOMP) lists their outer contours, each with the
// moments of the pixels its outer contour drawn filled and ANDed with the image holds. Found from the
// image's runs of set pixels, joined row to row, with the moments summed in closed form per run
// (instead of contour tracing, ninth round, then pixel-by-pixel flood fills, tenth round); only a
// component with holes (rare) has its outer contour traced and drawn.

#include <opencv2/imgproc.hpp>

#include <vector>

namespace mf::detect {

struct BlockComponent {
    cv::Rect box;       // the component's bounding box (that of its outer contour)
    cv::Moments moments;  // spatial moments in box coordinates (central ones from them)
};

// The components of `binary` (CV_8U, non-zero = set) whose box has at least `minBoxArea` pixels and
// that have at most `maxPixels` pixels of their own (the others are left out: their filled area
// could only be larger). The moments are of the component's own pixels, or, when it has holes, of
// every set pixel inside its outer contour (a component within one of its holes counts for it too).
// The result is bit-identical to reading cv::findContours' outer contours (a unit test compares).
void blockComponents(const cv::Mat& binary, double minBoxArea, double maxPixels, std::vector<BlockComponent>& out);

}  // namespace mf::detect
