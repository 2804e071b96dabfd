#include "core/detect/area_resize.h"

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cfloat>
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

// The column table as columnStride weights per target (a multiple of 4, the vector width of the
// horizontal pass), each target's in the table's order from its first source, padded with zero weights.
void padColumns(int targetSize, AreaResizeBuffers& b) {
    std::vector<int> count(static_cast<size_t>(targetSize), 0);
    b.columnFirst.assign(static_cast<size_t>(targetSize), -1);
    for (const AreaResizeBuffers::Weight& w : b.columns) {
        ++count[static_cast<size_t>(w.target)];
        int& first = b.columnFirst[static_cast<size_t>(w.target)];
        if (first < 0) first = w.source;
    }
    b.columnStride = (*std::max_element(count.begin(), count.end()) + 3) / 4 * 4;
    b.columnAlpha.assign(static_cast<size_t>(targetSize * b.columnStride), 0.f);
    std::fill(count.begin(), count.end(), 0);
    for (const AreaResizeBuffers::Weight& w : b.columns)
        b.columnAlpha[static_cast<size_t>(w.target * b.columnStride + count[static_cast<size_t>(w.target)]++)] =
            w.alpha;
}

// A source row as floats (exact), followed by columnStride zeros that the padded weights read.
void loadRow(const uchar* row, int width, AreaResizeBuffers& b) {
    b.sourceRow.resize(static_cast<size_t>(width + b.columnStride));
    float* out = b.sourceRow.data();
    int x = 0;
    for (; x + 16 <= width; x += 16) {
        cv::v_uint16x8 low, high;
        cv::v_expand(cv::v_load(row + x), low, high);
        cv::v_uint32x4 parts[4];
        cv::v_expand(low, parts[0], parts[1]);
        cv::v_expand(high, parts[2], parts[3]);
        for (int i = 0; i < 4; ++i) cv::v_store(out + x + 4 * i, cv::v_cvt_f32(cv::v_reinterpret_as_s32(parts[i])));
    }
    for (; x < width; ++x) out[x] = row[x];
    std::fill(out + width, out + width + b.columnStride, 0.f);
}

// One target's horizontal sum in OpenCV's order: its terms summed from 0 in the table's order.
float targetSum(const float* source, const float* alpha, int terms) {
    float sum = 0.f;
    for (int k = 0; k < terms; ++k) sum += source[k] * alpha[k];
    return sum;
}

// The horizontal pass of b.sourceRow into b.rowPass, four targets at a time: each target's terms are
// loaded and multiplied four at a time, and after a 4 x 4 transpose the vectors of the four targets'
// first, second, ... terms are added in that order, so each target's sum takes the same additions in
// the same order as targetSum (0 + p0 = p0 exactly).
void rowPass(AreaResizeBuffers& b) {
    const float* row = b.sourceRow.data();
    const float* alpha = b.columnAlpha.data();
    const int* first = b.columnFirst.data();
    const int width = static_cast<int>(b.rowPass.size()), stride = b.columnStride;
    float* out = b.rowPass.data();
    int t = 0;
    // The products of terms k..k + 3 of targets t..t + 3, transposed: q[i] holds term k + i of each.
    const auto terms = [&](int t, int k, cv::v_float32x4 (&q)[4]) {
        cv::v_float32x4 p[4];
        for (int j = 0; j < 4; ++j)
            p[j] = cv::v_load(row + first[t + j] + k) * cv::v_load(alpha + (t + j) * stride + k);
        cv::v_transpose4x4(p[0], p[1], p[2], p[3], q[0], q[1], q[2], q[3]);
    };
    for (; t + 4 <= width; t += 4) {
        cv::v_float32x4 q[4];
        terms(t, 0, q);
        cv::v_float32x4 sum = ((q[0] + q[1]) + q[2]) + q[3];
        for (int k = 4; k < stride; k += 4) {
            terms(t, k, q);
            sum = (((sum + q[0]) + q[1]) + q[2]) + q[3];
        }
        cv::v_store(out + t, sum);
    }
    for (; t < width; ++t) out[t] = targetSum(row + first[t], alpha + t * stride, stride);
}

// sum = beta * rowPass (start) or sum += beta * rowPass, in vectors (the same multiply, then add).
void accumulate(AreaResizeBuffers& b, float beta, bool start) {
    float* sum = b.sum.data();
    const float* row = b.rowPass.data();
    const int width = static_cast<int>(b.sum.size());
    const cv::v_float32x4 scale = cv::v_setall_f32(beta);
    int x = 0;
    for (; x + 4 <= width; x += 4) {
        const cv::v_float32x4 term = scale * cv::v_load(row + x);
        cv::v_store(sum + x, start ? term : cv::v_load(sum + x) + term);
    }
    for (; x < width; ++x) sum[x] = start ? beta * row[x] : sum[x] + beta * row[x];
}

// A finished target row: saturate_cast<uchar>(sum), i.e. rounded to nearest even (cvRound) and clamped.
void storeRow(const std::vector<float>& sum, uchar* out) {
    const int width = static_cast<int>(sum.size());
    int x = 0;
    for (; x + 16 <= width; x += 16) {
        const float* s = sum.data() + x;
        const cv::v_int16x8 low = cv::v_pack(cv::v_round(cv::v_load(s)), cv::v_round(cv::v_load(s + 4)));
        const cv::v_int16x8 high = cv::v_pack(cv::v_round(cv::v_load(s + 8)), cv::v_round(cv::v_load(s + 12)));
        cv::v_store(out + x, cv::v_pack_u(low, high));
    }
    for (; x < width; ++x) out[x] = cv::saturate_cast<uchar>(sum[static_cast<size_t>(x)]);
}

// OpenCV's resizeArea_ with source cells of cellX x cellY target pixels (its scale_x, scale_y).
void resizeByCells(const cv::Mat& src, cv::Mat& dst, double cellX, double cellY, AreaResizeBuffers& b) {
    if (src.channels() == 3) {  // OpenCV's sums run per channel in the same order: one plane at a time
        cv::split(src, b.sourcePlanes);
        b.targetPlanes.resize(3);
        for (int c = 0; c < 3; ++c) {
            b.targetPlanes[c].create(dst.size(), CV_8UC1);
            resizeByCells(b.sourcePlanes[c], b.targetPlanes[c], cellX, cellY, b);
        }
        cv::merge(b.targetPlanes, dst);
        return;
    }
    areaWeights(src.cols, dst.cols, cellX, b.columns);
    areaWeights(src.rows, dst.rows, cellY, b.rows);
    padColumns(dst.cols, b);
    const size_t width = static_cast<size_t>(dst.cols);
    b.rowPass.resize(width);
    b.sum.resize(width);
    int target = b.rows.empty() ? 0 : b.rows.front().target, passed = -1;
    bool start = true;
    for (const AreaResizeBuffers::Weight& r : b.rows) {
        if (r.source != passed) loadRow(src.ptr<uchar>(r.source), src.cols, b), rowPass(b), passed = r.source;
        if (r.target != target) {  // a target row is complete
            storeRow(b.sum, dst.ptr<uchar>(target));
            target = r.target;
            start = true;
        }
        accumulate(b, r.alpha, start);
        start = false;
    }
    storeRow(b.sum, dst.ptr<uchar>(target));
}

}  // namespace

void resizeArea(const cv::Mat& src, cv::Mat& dst, double scale, AreaResizeBuffers& b) {
    CV_Assert((src.type() == CV_8UC1 || src.type() == CV_8UC3) && dst.type() == src.type() && scale > 0.0 &&
              scale < 1.0);
    resizeByCells(src, dst, 1.0 / scale, 1.0 / scale, b);  // OpenCV's scale_x = 1 / inv_scale_x
}

void resizeAreaTo(const cv::Mat& src, cv::Mat& dst, AreaResizeBuffers& b) {
    CV_Assert((src.type() == CV_8UC1 || src.type() == CV_8UC3) && dst.type() == src.type() && !src.empty() &&
              !dst.empty());
    // cv::resize with a target size: inv_scale = target / source per axis, scale = 1 / inv_scale.
    const double cellX = 1.0 / (static_cast<double>(dst.cols) / src.cols);
    const double cellY = 1.0 / (static_cast<double>(dst.rows) / src.rows);
    const auto whole = [](double cell) { return std::abs(cell - cv::saturate_cast<int>(cell)) < DBL_EPSILON; };
    if (cellX >= 1.0 && cellY >= 1.0 && !(whole(cellX) && whole(cellY)))
        resizeByCells(src, dst, cellX, cellY, b);
    else  // an enlargement (INTER_LINEAR in OpenCV) or whole factors (its exact-mean path)
        cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_AREA);
}

}  // namespace mf::detect
