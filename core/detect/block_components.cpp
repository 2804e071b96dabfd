#include "core/detect/block_components.h"

#include "core/detect/run_components.h"

#include <algorithm>

namespace mf::detect {
namespace {

// The moments of a component with holes as findContours-based code reads it: its outer contour (traced
// on the component alone, the same contour findContours gives in the whole image) drawn filled, ANDed
// with the image.
cv::Moments filledMoments(const cv::Mat& binary, const RunComponents& found, int index) {
    const cv::Rect box = found.components()[static_cast<size_t>(index)].box;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(found.mask(index), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::Mat filled = cv::Mat::zeros(box.size(), CV_8U);
    cv::drawContours(filled, contours, 0, 255, cv::FILLED, cv::LINE_8);
    cv::bitwise_and(filled, binary(box), filled);
    return cv::moments(filled, true);
}

}  // namespace

void blockComponents(const cv::Mat& binary, double minBoxArea, double maxPixels, std::vector<BlockComponent>& out) {
    out.clear();
    thread_local RunComponents found;
    found.find(binary, 8);
    const std::vector<RunComponent>& components = found.components();
    for (size_t i = 0; i < components.size(); ++i) {
        const RunComponent& c = components[i];
        if (c.box.area() < minBoxArea || static_cast<double>(c.area) > maxPixels) continue;
        out.push_back({c.box, c.hasHoles() ? filledMoments(binary, found, static_cast<int>(i)) : c.moments()});
    }
    std::reverse(out.begin(), out.end());  // findContours lists outer contours last found first
}

}  // namespace mf::detect
