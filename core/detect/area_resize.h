#pragma once
// Downsampling by area averaging, what cv::resize(src, dst, {}, scale, scale, cv::INTER_AREA) computes
// for a non-integer 1 / scale (in OpenCV 4.6 to the byte: its weights and float sums in the same
// order), faster: OpenCV repeats a source row's horizontal pass for each of the (one or two) output
// rows it straddles, and the sums here run in 4-wide vectors. The scan resamples the photo at every
// pyramid level; with cv::resize instead the detector takes about a fifth more time (README,
// "OpenCV replicas").

#include <opencv2/core.hpp>

#include <vector>

namespace mf::detect {

// Weights and rows reused between calls, so that a resize allocates nothing once warm.
struct AreaResizeBuffers {
    struct Weight {
        int target, source;
        float alpha;
    };
    std::vector<Weight> columns, rows;
    // A target column's sources are consecutive: from columnFirst[t], columnStride weights each,
    // padded with zero weights (adding 0 changes no sum), so that the horizontal pass has no branch on
    // where a target's terms end, and four targets' terms load as four vectors.
    int columnStride = 0;
    std::vector<int> columnFirst;
    std::vector<float> columnAlpha;
    std::vector<float> sourceRow, rowPass, sum;  // sourceRow: a source row as floats, then zeros
    std::vector<cv::Mat> sourcePlanes, targetPlanes;  // of a colour image
};

// src CV_8UC1 or CV_8UC3 (the photo's reduction to the working size), dst of its type and
// already of the size cv::resize computes (cvRound(src size x scale)); 0 < scale < 1. Integer factors
// (1 / scale whole) take OpenCV's other, exact-mean path: use cv::resize.
void resizeArea(const cv::Mat& src, cv::Mat& dst, double scale, AreaResizeBuffers& buffers);

// cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_AREA) (the document's eye search resamples each
// candidate to its canonical width): by the same passes where OpenCV takes the area table (both axes
// reduced, not both by whole factors), by cv::resize itself otherwise.
void resizeAreaTo(const cv::Mat& src, cv::Mat& dst, AreaResizeBuffers& buffers);

}  // namespace mf::detect
