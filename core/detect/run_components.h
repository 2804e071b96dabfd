#pragma once
// Connected components of a binary image from its runs: the runs of each row are joined to the
// touching runs of the row above by union-find, and each component's area, box and moments are summed
// in closed form per run; no label image is written. The scan and the document's region and eye
// searches label many images per photo, and this is about twice as fast for the whole detector as
// cv::connectedComponentsWithStats with cv::moments per component (README, "OpenCV replicas").

#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <vector>

namespace mf::detect {

// A horizontal run of pixels, x0..x1 inclusive, of row y.
struct PixelRun {
    int y, x0, x1;
};

// One component: its pixel count, bounding box and exact sums of x, y, x^2, xy, y^2 (image coordinates).
struct RunComponent {
    int firstRun = 0;  // its first run in raster order
    std::int64_t area = 0, x = 0, y = 0, xx = 0, xy = 0, yy = 0;
    cv::Rect box;

    // Spatial moments in box coordinates, equal to cv::moments of the component's mask in its box
    // (the same exact integer sums).
    cv::Moments moments() const;
};

class RunComponents {
public:
    // The components of the pixels of `binary` (CV_8U) that are set (non-zero; `ofSet` false: the
    // unset ones), 4- or 8-connected, in raster order of their first pixels.
    void find(const cv::Mat& binary, int connectivity, bool ofSet = true);

    const std::vector<RunComponent>& components() const { return components_; }
    const std::vector<PixelRun>& runs() const { return runs_; }

    // Sets `value` in `image` (of the labelled image's size, or of the component's box with `offset`
    // its top-left corner) on the pixels of component `index`.
    void draw(int index, cv::Mat& image, uchar value, cv::Point offset = {}) const;
    // The component's mask in its box (255 on its pixels).
    cv::Mat mask(int index) const;

private:
    std::vector<PixelRun> runs_;
    std::vector<int> rowStart_, parent_, componentOfRun_;  // reused between calls
    std::vector<RunComponent> components_;
};

}  // namespace mf::detect
