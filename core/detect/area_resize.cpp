#include "core/detect/area_resize.h"

#include <algorithm>
#include <cmath>

namespace mf::detect {
namespace {

// OpenCV's computeResizeAreaTab: the source cells covering each target cell, with the covered
// fraction of the cell as weight (the same double arithmetic, rounded to float at the same place).
void areaWeights(int sourceSize, int targetSize, double cell, std::vector<AreaResizeBuffers::Weight>& tab) {
    tab.clear();
    for (int t = 0; t < targetSize; ++t) {
        const double f1 = t * cell, f2 = f1 + cell;
        const double width = std::min(cell, sourceSize - f1);
        int s2 = std::min(static_cast<int>(std::floor(f2)), sourceSize - 1);
        const int s1 = std::min(static_cast<int>(std::ceil(f1)), s2);
        if (s1 - f1 > 1e-3) tab.push_back({t, s1 - 1, static_cast<float>((s1 - f1) / width)});
        for (int s = s1; s < s2; ++s) tab.push_back({t, s, static_cast<float>(1.0 / width)});
        if (f2 - s2 > 1e-3) tab.push_back({t, s2, static_cast<float>(std::min(std::min(f2 - s2, 1.), width) / width)});
    }
}

// The horizontal pass of one source row into `out` (target width floats), in OpenCV's order (each
// target's terms are contiguous in the table, so a running sum per target adds them the same way).
void rowPass(const uchar* row, const std::vector<AreaResizeBuffers::Weight>& columns, std::vector<float>& out) {
    std::fill(out.begin(), out.end(), 0.f);  // a target without source terms (none at scale < 1) stays 0
    float sum = 0.f;
    int target = columns.empty() ? 0 : columns.front().target;
    for (const AreaResizeBuffers::Weight& w : columns) {
        if (w.target != target) out[target] = sum, sum = 0.f, target = w.target;
        sum += row[w.source] * w.alpha;
    }
    if (!columns.empty()) out[target] = sum;
}

}  // namespace

void resizeArea(const cv::Mat& src, cv::Mat& dst, double scale, AreaResizeBuffers& b) {
    CV_Assert(src.type() == CV_8UC1 && dst.type() == CV_8UC1 && scale > 0.0 && scale < 1.0);
    const double cell = 1.0 / scale;  // OpenCV's scale_x = 1 / inv_scale_x
    areaWeights(src.cols, dst.cols, cell, b.columns);
    areaWeights(src.rows, dst.rows, cell, b.rows);
    const size_t width = static_cast<size_t>(dst.cols);
    b.rowPass.resize(width);
    b.sum.assign(width, 0.f);
    int target = b.rows.empty() ? 0 : b.rows.front().target, passed = -1;
    for (const AreaResizeBuffers::Weight& r : b.rows) {
        if (r.source != passed) rowPass(src.ptr<uchar>(r.source), b.columns, b.rowPass), passed = r.source;
        const float beta = r.alpha;
        if (r.target != target) {  // a target row is complete
            uchar* out = dst.ptr<uchar>(target);
            for (size_t x = 0; x < width; ++x) out[x] = cv::saturate_cast<uchar>(b.sum[x]), b.sum[x] = beta * b.rowPass[x];
            target = r.target;
        } else {
            for (size_t x = 0; x < width; ++x) b.sum[x] += beta * b.rowPass[x];
        }
    }
    uchar* out = dst.ptr<uchar>(target);
    for (size_t x = 0; x < width; ++x) out[x] = cv::saturate_cast<uchar>(b.sum[x]);
}

}  // namespace mf::detect
