#include "core/detect/window_cascade.h"

#include <opencv2/imgproc.hpp>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>

namespace mf::detect {
namespace {

// The sum of a rectangle from an integral image, at the window's offset.
template <class T>
double rectSum(const cv::Mat& integral, cv::Point at, const cv::Rect& r) {
    const int x0 = at.x + r.x, y0 = at.y + r.y, x1 = x0 + r.width, y1 = y0 + r.height;
    return static_cast<double>(integral.at<T>(y1, x1)) - integral.at<T>(y0, x1) - integral.at<T>(y1, x0) +
           integral.at<T>(y0, x0);
}

// The stages' arithmetic on one window (acceptsWindow) or on a batch of windows side by side
// (windowsAt), one lane each: WindowCascade::stagesAccept runs the same float and double operations
// in the same order on either, so a lane decides exactly as the single window does. (Vectors of
// GCC's extension: plain SSE2 on x86-64, no target flags; no FMA contraction without FMA flags.)
struct OneWindow {
    using Ints = int;
    using Floats = float;
    using Doubles = double;
    using Mask = bool;
    static Ints load(const int* at) { return *at; }
    static Floats toFloat(Ints v) { return static_cast<float>(v); }
    static void addLeaf(Doubles& total, bool below, const float leaves[2]) { total += leaves[below]; }
    // As !(total < threshold), OpenCV's rejection: a total of finite leaves is never NaN.
    static Mask atLeast(const Doubles& total, float threshold) { return total >= threshold; }
    static bool together(Mask alive) { return alive; }
};

constexpr int kBatch = 4;  // windows per batch: one SSE2 register of ints or floats

struct WindowBatch {
    typedef int Ints __attribute__((vector_size(kBatch * sizeof(int))));
    typedef float Floats __attribute__((vector_size(kBatch * sizeof(float))));
    typedef double Pair __attribute__((vector_size(2 * sizeof(double))));
    // The lanes' totals as two SSE2 registers: GCC keeps a vector wider than the hardware's in
    // memory, which put a store and a load on each stump's chain of additions.
    struct Doubles {
        Pair low{}, high{};
    };
    using Mask = Ints;  // -1 (true) or 0 per lane
    static Ints load(const int* at) {
        Ints v;
        std::memcpy(&v, at, sizeof v);
        return v;
    }
    static Floats toFloat(Ints v) { return __builtin_convertvector(v, Floats); }
    static void addLeaf(Doubles& total, Mask below, const float leaves[2]) {
        typedef double Quad __attribute__((vector_size(4 * sizeof(double))));
        const Quad leaf = __builtin_convertvector(below ? leaves[1] : leaves[0], Quad);
        total.low += __builtin_shufflevector(leaf, leaf, 0, 1);
        total.high += __builtin_shufflevector(leaf, leaf, 2, 3);
    }
    static Mask atLeast(const Doubles& total, float threshold) {
        const double t = threshold;
        const auto low = total.low >= t, high = total.high >= t;
        return Mask{static_cast<int>(low[0]), static_cast<int>(low[1]), static_cast<int>(high[0]),
                    static_cast<int>(high[1])};
    }
    // Whether at least two windows are left: one alone is cheaper per stump on its own (OneWindow).
    static bool together(Mask alive) {
        int left = 0;
        for (int i = 0; i < kBatch; ++i) left += alive[i] != 0;
        return left >= 2;
    }
};
static_assert(kBatch == 4, "WindowBatch::Doubles holds two pairs");

}  // namespace

std::string debianCascade(const std::string& name) {
    for (const char* dir : {"/usr/share/opencv4/haarcascades", "/usr/share/opencv/haarcascades"}) {
        const std::string candidate = std::string(dir) + "/" + name;
        if (std::filesystem::exists(candidate)) return candidate;
    }
    return {};
}

Result<WindowCascade> WindowCascade::load(const std::string& path, const std::string& debianName) {
    const std::string file = path.empty() ? debianCascade(debianName) : path;
    if (file.empty())
        return Error{debianName + " not found in /usr/share/opencv4/haarcascades (install Debian's opencv-data)"};
    const auto fail = [&](const std::string& why) { return Error{"cascade '" + file + "': " + why}; };
    WindowCascade c;
    try {
        cv::FileStorage fs(file, cv::FileStorage::READ);
        if (!fs.isOpened()) return fail("cannot be read");
        const cv::FileNode root = fs["cascade"];
        if (root.empty() || (std::string)root["stageType"] != "BOOST" || (std::string)root["featureType"] != "HAAR")
            return fail("not a boosted Haar cascade in OpenCV's format");
        c.window_ = {(int)root["width"], (int)root["height"]};
        for (const cv::FileNode& f : root["features"]) {
            if ((int)f["tilted"] != 0) return fail("tilted features are not supported");
            Feature feature;
            int i = 0;
            for (const cv::FileNode& r : f["rects"]) {
                if (i == 3 || r.size() != 5) return fail("a feature needs 1-3 rectangles of 5 numbers");
                feature.rects[i] = {(int)r[0], (int)r[1], (int)r[2], (int)r[3]};
                feature.weights[i++] = (float)r[4];
            }
            c.features_.push_back(feature);
        }
        for (const cv::FileNode& s : root["stages"]) {
            Stage stage{static_cast<int>(c.stumps_.size()), 0, (float)s["stageThreshold"]};
            for (const cv::FileNode& w : s["weakClassifiers"]) {
                const cv::FileNode nodes = w["internalNodes"], leaves = w["leafValues"];
                if (nodes.size() != 4 || leaves.size() != 2) return fail("only stump cascades are supported");
                const int feature = (int)nodes[2];
                if (feature < 0 || feature >= static_cast<int>(c.features_.size())) return fail("bad feature index");
                c.stumps_.push_back({feature, (float)nodes[3], (float)leaves[0], (float)leaves[1]});
                ++stage.count;
            }
            c.stages_.push_back(stage);
        }
    } catch (const cv::Exception& e) {
        return fail(e.what());
    }
    if (c.window_.width < 4 || c.window_.height < 4 || c.stages_.empty()) return fail("no window size or stages");
    return c;
}

const std::vector<WindowCascade::StumpOffsets>& WindowCascade::prepareOffsets(Offsets& table,
                                                                              const Layout& layout) const {
    if (table.layout == layout && table.stumps.size() == stumps_.size()) return table.stumps;
    table.layout = layout;
    table.stumps.resize(stumps_.size());
    for (size_t i = 0; i < stumps_.size(); ++i) {
        const Feature& f = features_[stumps_[i].feature];
        StumpOffsets& o = table.stumps[i];
        o.rects = 0;
        o.threshold = stumps_[i].threshold;
        o.leaves[0] = stumps_[i].above;
        o.leaves[1] = stumps_[i].below;
        for (int r = 0; r < 3; ++r) {
            o.weights[r] = f.weights[r];
            if (o.rects == r && f.weights[r] != 0.f) ++o.rects;
            const cv::Rect& b = f.rects[r];
            o.o[r][0] = layout.at(b.x + b.width, b.y + b.height);
            o.o[r][1] = layout.at(b.x + b.width, b.y);
            o.o[r][2] = layout.at(b.x, b.y + b.height);
            o.o[r][3] = layout.at(b.x, b.y);
        }
    }
    return table.stumps;
}

float WindowCascade::normalisation(double sum, double squares) const {
    // OpenCV's HaarEvaluator: features are normalised by the grey-level spread of the window's inner
    // rectangle, and a window too flat to hold an eye or a face is rejected outright.
    const double area = inner().area();
    const double spread = area * squares - sum * sum;
    if (spread <= 0.0 || area >= 0.1 * std::sqrt(spread)) return 0.f;
    return static_cast<float>(1.0 / std::sqrt(spread));
}

template <class Lanes>
typename Lanes::Mask WindowCascade::stagesAccept(const std::vector<StumpOffsets>& offsets, const int* origin,
                                                 typename Lanes::Floats norm, typename Lanes::Mask alive,
                                                 size_t& stage) const {
    // Sums in int are exact (a crop's integral stays far below 2^31), as the double sums they replace.
    for (; stage < stages_.size() && Lanes::together(alive); ++stage) {
        typename Lanes::Doubles total{};  // OpenCV's predictOrderedStump sums in double
        for (int i = stages_[stage].first; i < stages_[stage].first + stages_[stage].count; ++i) {
            const StumpOffsets& o = offsets[i];
            typename Lanes::Floats value{};
            for (int r = 0; r < o.rects; ++r) {
                const int* k = o.o[r];
                value += o.weights[r] * Lanes::toFloat(Lanes::load(origin + k[0]) - Lanes::load(origin + k[1]) -
                                                       Lanes::load(origin + k[2]) + Lanes::load(origin + k[3]));
            }
            Lanes::addLeaf(total, value * norm < o.threshold, o.leaves);
        }
        alive = alive & Lanes::atLeast(total, stages_[stage].threshold);
    }
    return alive;
}

bool WindowCascade::acceptsWindow(const cv::Mat& sums, const cv::Mat& squares, cv::Point at) {
    const float norm = normalisation(rectSum<int>(sums, at, inner()), rectSum<double>(squares, at, inner()));
    if (norm == 0.f) return false;
    const std::vector<StumpOffsets>& offsets = prepareOffsets(rowOffsets_, {sums.step1(), 0});
    size_t stage = 0;
    return stagesAccept<OneWindow>(offsets, sums.ptr<int>(at.y) + at.x, norm, true, stage);
}

unsigned WindowCascade::batchAccepts(int x, int y, int lanes) {
    const int* origin = columns_.data() + batchOffsets_.layout.at(x, y);  // window i's entry: origin + i
    WindowBatch::Floats norm{};
    WindowBatch::Mask alive{};  // the lanes past `lanes` stay off, whatever their sums hold
    for (int i = 0; i < lanes; ++i) {
        norm[i] = normalisation(batchOffsets_.layout.sum(origin + i, inner()),
                                rectSum<double>(squares_, {x + 2 * i, y}, inner()));
        alive[i] = norm[i] == 0.f ? 0 : -1;
    }
    size_t stage = 0;
    const WindowBatch::Mask left = stagesAccept<WindowBatch>(batchOffsets_.stumps, origin, norm, alive, stage);
    unsigned bits = 0;
    for (int i = 0; i < lanes; ++i) bits |= (left[i] != 0 ? 1u : 0u) << i;
    if (stage < stages_.size() && bits != 0) {  // one window left (half the batches' stumps)
        const int i = std::countr_zero(bits);
        if (!stagesAccept<OneWindow>(batchOffsets_.stumps, origin + i, norm[i], true, stage)) bits = 0;
    }
    return bits;
}

void WindowCascade::integrate() {
    const int width = crop_.cols + 1, height = crop_.rows + 1;
    const int odd = (width + 2 * kBatch - 1) / 2;  // past the even columns a batch's last window reads
    const Layout layout{2 * static_cast<size_t>(odd), odd};
    prepareOffsets(batchOffsets_, layout);
    columns_.resize(layout.row * height);  // the padding is read by windows that are off only
    std::fill_n(columns_.begin(), layout.row, 0);
    squares_.create(height, width, CV_64F);
    squares_.row(0).setTo(0.0);
    for (int y = 1; y < height; ++y) {
        const uchar* grey = crop_.ptr(y - 1);
        const int* sumsAbove = columns_.data() + layout.at(0, y - 1);
        int* sums = columns_.data() + layout.at(0, y);
        const double* squaresAbove = squares_.ptr<double>(y - 1);
        double* squares = squares_.ptr<double>(y);
        int rowSum = 0;
        long long rowSquares = 0;
        sums[0] = 0;
        squares[0] = 0.0;
        for (int x = 1; x < width; ++x) {
            rowSum += grey[x - 1];
            rowSquares += grey[x - 1] * grey[x - 1];
            sums[layout.at(x, 0)] = sumsAbove[layout.at(x, 0)] + rowSum;
            squares[x] = squaresAbove[x] + static_cast<double>(rowSquares);
        }
    }
}

int WindowCascade::windowsAt(const cv::Mat& grey, cv::Point2f point, cv::Point2f along, double eyeDistance,
                             const CascadeWindows& grid, int enough) {
    WindowCount count;
    return windowsAt(grey, point, along, eyeDistance, grid, enough, count);
}

int WindowCascade::windowsAt(const cv::Mat& grey, cv::Point2f point, cv::Point2f along, double eyeDistance,
                             const CascadeWindows& grid, int enough, WindowCount& count) {
    if (count.finished || count.accepted >= enough) return count.accepted;
    const double base = window_.width;
    const double step = std::max(1.05, grid.scaleFactor);
    const int reach = static_cast<int>(std::floor(grid.centreTolerance * base));
    const auto centred = [reach](int x, int y) {
        return (x - reach) * (x - reach) + (y - reach) * (y - reach) <= reach * reach;
    };
    int perSize = 0;  // windows per size: every size has the same grid
    for (int y = 0; y <= 2 * reach; y += 2)
        for (int x = 0; x <= 2 * reach; x += 2) perSize += centred(x, y);
    int index = 0;  // of the window in windowsAt's order, over all sizes
    for (double size = grid.windowMin; size <= grid.windowMax + 1e-9; size *= step, index += perSize) {
        if (index + perSize <= count.evaluated) continue;  // evaluated by an earlier call: no crop needed
        // A crop in which a window of `size` eye distances is the cascade's base window, holding every
        // window centred within the tolerance; one crop pixel steps e along the eye line, n across it.
        const double pixel = size * eyeDistance / base;  // image pixels per crop pixel
        const cv::Size side(window_.width + 2 * reach, window_.height + 2 * reach);
        const cv::Point2d e = cv::Point2d(along) * pixel, n(-e.y, e.x);
        const cv::Point2d c(0.5 * side.width, 0.5 * side.height);
        const cv::Matx23d toImage(e.x, n.x, point.x - c.x * e.x - c.y * n.x, e.y, n.y, point.y - c.x * e.y - c.y * n.y);
        cv::warpAffine(grey, crop_, cv::Mat(toImage), side, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                       cv::BORDER_REPLICATE);
        integrate();
        int window = index;
        for (int y = 0; y <= 2 * reach; y += 2) {
            int first = 0, last = 2 * reach;  // the row's windows in the circle: one run
            while (first <= last && !centred(first, y)) first += 2;
            while (last >= first && !centred(last, y)) last -= 2;
            for (int x = first; x <= last; x += 2 * kBatch) {
                const int lanes = std::min(kBatch, (last - x) / 2 + 1);
                const unsigned accepted = window + lanes > count.evaluated ? batchAccepts(x, y, lanes) : 0u;
                for (int i = 0; i < lanes; ++i, ++window) {
                    if (window < count.evaluated) continue;
                    count.evaluated = window + 1;
                    if ((accepted >> i & 1u) && ++count.accepted >= enough) return count.accepted;
                }
            }
        }
    }
    count.finished = true;
    return count.accepted;
}

Result<WindowCascade*> threadCascade(const std::string& path, const std::string& debianName) {
    thread_local std::map<std::pair<std::string, std::string>, std::unique_ptr<WindowCascade>> loaded;
    const std::pair key(path, debianName);
    auto it = loaded.find(key);
    if (it == loaded.end()) {
        Result<WindowCascade> cascade = WindowCascade::load(path, debianName);
        if (!cascade) return cascade.error();
        it = loaded.emplace(key, std::make_unique<WindowCascade>(std::move(*cascade))).first;
    }
    return it->second.get();
}

}  // namespace mf::detect
