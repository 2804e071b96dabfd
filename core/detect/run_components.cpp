#include "core/detect/run_components.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <numeric>
#include <tuple>

namespace mf::detect {
namespace {

// The first x in [x, end) where `row` is set (want == true) or unset (want == false), else end. Eight
// bytes at a time: the first non-zero byte of a little-endian word holds its lowest set bit, and the
// first zero byte its lowest bit of (v - 0x01..01) & ~v & 0x80..80 (a borrow only runs upwards).
int nextWhere(const uchar* row, int x, int end, bool want) {
    if constexpr (std::endian::native == std::endian::little) {
        for (; x + 8 <= end; x += 8) {
            std::uint64_t v;
            std::memcpy(&v, row + x, 8);
            const std::uint64_t hits = want ? v : (v - 0x0101010101010101u) & ~v & 0x8080808080808080u;
            if (hits) return x + std::countr_zero(hits) / 8;
        }
    }
    while (x < end && (row[x] != 0) != want) ++x;
    return x;
}

std::int64_t squaresUpTo(std::int64_t k) { return k * (k + 1) * (2 * k + 1) / 6; }  // 0^2 + ... + k^2

void addRun(RunComponent& c, const PixelRun& r) {
    const std::int64_t a = r.x0, b = r.x1, count = b - a + 1, row = r.y;
    const std::int64_t sx = (a + b) * count / 2;
    if (c.runs++ == 0) c.box = {r.x0, r.y, 0, 0};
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
        const uchar* row = binary.ptr<uchar>(y);
        for (int x = nextWhere(row, 0, binary.cols, ofSet); x < binary.cols;) {
            const int end = nextWhere(row, x, binary.cols, !ofSet);
            runs_.push_back({y, x, end - 1});
            x = nextWhere(row, end, binary.cols, ofSet);
        }
        rowStart_.push_back(static_cast<int>(runs_.size()));
    }

    // Union-find; the root of a set is its smallest run, so its first in raster order.
    parent_.resize(runs_.size());
    std::iota(parent_.begin(), parent_.end(), 0);
    std::vector<int> adjacencies(runs_.size(), 0);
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
                if (ra != ri) parent_[ri] = ra, adjacencies[ra] += adjacencies[ri];
                ++adjacencies[ra];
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
            components_.back().adjacencies = adjacencies[i];
        } else {
            componentOfRun_[i] = componentOfRun_[r];
        }
        addRun(components_[componentOfRun_[i]], runs_[i]);
    }
}

std::vector<int> RunComponents::labelOrder() const {
    // A component's first block: the least (block row, block column) over its runs.
    std::vector<std::tuple<int, int, int>> first;  // (block row, block column, index)
    first.reserve(components_.size());
    for (size_t c = 0; c < components_.size(); ++c)
        first.emplace_back(components_[c].box.y / 2, std::numeric_limits<int>::max(), c);
    for (size_t i = 0; i < runs_.size(); ++i) {
        auto& [blockRow, blockColumn, index] = first[componentOfRun_[i]];
        if (runs_[i].y / 2 == blockRow) blockColumn = std::min(blockColumn, runs_[i].x0 / 2);
    }
    std::sort(first.begin(), first.end());
    std::vector<int> order;
    order.reserve(first.size());
    for (const auto& f : first) order.push_back(std::get<2>(f));
    return order;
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
