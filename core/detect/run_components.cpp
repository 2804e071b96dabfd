#include "core/detect/run_components.h"

#include <opencv2/core/hal/intrin.hpp>

#include <algorithm>
#include <bit>
#include <cstring>
#include <numeric>

namespace mf::detect {
namespace {

// Bit i: whether pixel x + i of the row is set (non-zero), for the 64 pixels from x (those from `end`
// on count as unset); 16 pixels per vector comparison.
std::uint64_t setBits(const uchar* row, int x, int end) {
    alignas(16) uchar tail[64];
    const uchar* p = row + x;
    if (end - x < 64) {  // the row's last pixels, padded with unset ones
        std::memset(tail, 0, sizeof tail);
        p = static_cast<const uchar*>(std::memcpy(tail, p, static_cast<size_t>(end - x)));
    }
    const cv::v_uint8x16 zero = cv::v_setzero_u8();
    std::uint64_t bits = 0;
    for (int i = 0; i < 4; ++i)
        bits |= static_cast<std::uint64_t>(static_cast<std::uint16_t>(cv::v_signmask(cv::v_load(p + 16 * i) != zero)))
                << (16 * i);
    return bits;
}

// The runs of pixels of one row that are set (ofSet) or unset, appended to `runs`: 64 pixels at a time,
// each run's start and end found as the lowest set bit of the word or of its complement.
void rowRuns(const uchar* row, int y, int width, bool ofSet, std::vector<PixelRun>& runs) {
    int start = -1;  // of the run still open, or -1
    for (int x = 0; x < width; x += 64) {
        const int valid = std::min(64, width - x);
        const std::uint64_t inside = valid == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << valid) - 1;
        const std::uint64_t bits = ofSet ? setBits(row, x, width) : ~setBits(row, x, width) & inside;
        for (int from = 0; from < 64;) {
            const std::uint64_t wanted = (start < 0 ? bits : ~bits) & (~std::uint64_t{0} << from);
            if (wanted == 0) break;
            from = std::countr_zero(wanted);
            if (start < 0) {
                start = x + from;
            } else {
                runs.push_back({y, start, x + from - 1});
                start = -1;
            }
        }
    }
    if (start >= 0) runs.push_back({y, start, width - 1});
}

// 0^2 + 1^2 + ... + k^2
std::int64_t squaresUpTo(std::int64_t k) {
    return k * (k + 1) * (2 * k + 1) / 6;
}

void addRun(RunComponent& c, const PixelRun& r) {
    const std::int64_t a = r.x0, b = r.x1, count = b - a + 1, row = r.y;
    const std::int64_t sx = (a + b) * count / 2;
    if (c.area == 0) c.box = {r.x0, r.y, 0, 0};
    const int x1 = std::max(c.box.x + c.box.width - 1, r.x1), x0 = std::min(c.box.x, r.x0);
    c.box = {x0, c.box.y, x1 - x0 + 1, r.y - c.box.y + 1};
    c.area += count, c.x += sx, c.y += row * count;
    c.xx += squaresUpTo(b) - squaresUpTo(a - 1), c.xy += row * sx, c.yy += row * row * count;
}

}  // namespace

cv::Moments RunComponent::moments() const {
    const std::int64_t ox = box.x, oy = box.y, n = area;
    const std::int64_t mx = x - n * ox, my = y - n * oy;
    const std::int64_t mxx = xx - 2 * ox * x + n * ox * ox, myy = yy - 2 * oy * y + n * oy * oy;
    const std::int64_t mxy = xy - ox * y - oy * x + n * ox * oy;
    return cv::Moments(static_cast<double>(n), static_cast<double>(mx), static_cast<double>(my),
                       static_cast<double>(mxx), static_cast<double>(mxy), static_cast<double>(myy), 0, 0, 0, 0);
}

void RunComponents::find(const cv::Mat& binary, int connectivity, bool ofSet) {
    CV_Assert(binary.type() == CV_8UC1 && (connectivity == 4 || connectivity == 8));
    runs_.clear();
    rowStart_.assign(1, 0);
    for (int y = 0; y < binary.rows; ++y) {
        rowRuns(binary.ptr<uchar>(y), y, binary.cols, ofSet, runs_);
        rowStart_.push_back(static_cast<int>(runs_.size()));
    }

    // Union-find; the root of a set is its smallest run, so its first in raster order.
    parent_.resize(runs_.size());
    std::iota(parent_.begin(), parent_.end(), 0);
    const auto root = [this](int i) {
        while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
        return i;
    };
    const int reach = connectivity == 8 ? 1 : 0;  // diagonal neighbours touch in 8-connectivity
    for (size_t y = 1; y + 1 < rowStart_.size(); ++y) {
        int above = rowStart_[y - 1];
        for (int i = rowStart_[y]; i < rowStart_[y + 1]; ++i) {
            while (above < rowStart_[y] && runs_[above].x1 < runs_[i].x0 - reach) ++above;
            for (int a = above; a < rowStart_[y] && runs_[a].x0 <= runs_[i].x1 + reach; ++a) {
                int ra = root(a), ri = root(i);
                if (ra > ri) std::swap(ra, ri);
                parent_[ri] = ra;
            }
        }
    }

    components_.clear();
    componentOfRun_.resize(runs_.size());
    for (int i = 0; i < static_cast<int>(runs_.size()); ++i) {
        const int r = root(i);
        if (r == i) {
            componentOfRun_[i] = static_cast<int>(components_.size());
            components_.push_back({});
            components_.back().firstRun = i;
        } else {
            componentOfRun_[i] = componentOfRun_[r];
        }
        addRun(components_[componentOfRun_[i]], runs_[i]);
    }
}

void RunComponents::draw(int index, cv::Mat& image, uchar value, cv::Point offset) const {
    const RunComponent& c = components_[index];
    const int endRow = c.box.y + c.box.height;
    for (int i = c.firstRun; i < static_cast<int>(runs_.size()) && runs_[i].y < endRow; ++i) {
        if (componentOfRun_[i] != index) continue;
        const PixelRun& r = runs_[i];
        uchar* row = image.ptr<uchar>(r.y - offset.y);
        std::fill(row + r.x0 - offset.x, row + r.x1 - offset.x + 1, value);
    }
}

cv::Mat RunComponents::mask(int index) const {
    const cv::Rect& box = components_[index].box;
    cv::Mat out = cv::Mat::zeros(box.size(), CV_8U);
    draw(index, out, 255, box.tl());
    return out;
}

}  // namespace mf::detect
