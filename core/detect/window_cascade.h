#pragma once
// A Haar cascade run only on windows around one point of a hypothesis, at the sizes its eye distance
// implies, in the frame of its eye line (ours, a deviation from chapter 4; README "Eye check", "Face
// cascade: route", "Face cascade: veto"): Debian opencv-data's haarcascade_eye.xml at each eye of a
// pair (the eye check) and haarcascade_frontalface_default.xml at the face centre it implies
// (FaceCascadeConfig). The face check's ratio cues measure brightness relations that nostrils, lids
// and clutter share with eyes; a classifier trained on eye or face appearance is evidence of a
// different kind. The cascade is evaluated here with OpenCV's arithmetic for each window, four
// neighbouring windows at a time in vector lanes, and a count stops as soon as it is decided:
// cv::CascadeClassifier::detectMultiScale scans every window of a crop, which doubles the detector's
// time (README, "OpenCV replicas").

#include "core/detect/config.h"
#include "core/util/result.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace mf::detect {

class WindowCascade {
public:
    // Loads a stump-based Haar cascade (OpenCV's XML format) from path, or when empty the file
    // debianName from the Debian opencv-data folders.
    static Result<WindowCascade> load(const std::string& path, const std::string& debianName);

    cv::Size windowSize() const { return window_; }

    // Whether the cascade accepts the window of its base size with this top-left corner, given the
    // integral images of the grey image (cv::integral: sums CV_32S, squares CV_64F). Not const: the
    // features' offsets into the integral image are prepared once per row stride (prepareOffsets).
    bool acceptsWindow(const cv::Mat& sums, const cv::Mat& squares, cv::Point topLeft);

    // The number of accepted windows of the grid's sizes (windowMin..windowMax eye distances, steps
    // of scaleFactor) centred within centreTolerance window sides of `point`, on a grid of two pixels
    // of the cascade's base window (OpenCV's step; a tenth of the eye cascade's), in the grey image
    // (CV_8U) of a face with this eye distance (px) and eye-line direction `along` (unit vector): the
    // image is resampled so that the eye line is horizontal. Counting stops at `enough` (the checks
    // need a count, not all windows).
    int windowsAt(const cv::Mat& grey, cv::Point2f point, cv::Point2f along, double eyeDistance,
                  const CascadeWindows& grid, int enough = 1 << 30);

    // Where a count of windowsAt stopped: the windows evaluated so far (in windowsAt's order) and how
    // many of them were accepted. Passing it again with a larger `enough` goes on from there instead
    // of evaluating the same windows again (a pair's eye confirmed by one window, then counted for
    // its support); the result equals windowsAt's with that `enough`.
    struct WindowCount {
        int evaluated = 0;
        int accepted = 0;
        bool finished = false;  // every window evaluated
    };
    int windowsAt(const cv::Mat& grey, cv::Point2f point, cv::Point2f along, double eyeDistance,
                  const CascadeWindows& grid, int enough, WindowCount& count);

private:
    struct Feature {
        cv::Rect rects[3];
        float weights[3] = {0.f, 0.f, 0.f};
    };
    struct Stump {
        int feature;
        float threshold, below, above;  // leaf values for feature < threshold and >= threshold
    };
    struct Stage {
        int first, count;
        float threshold;
    };
    // Where entry (x, y) of an integral image lies: y * row + x, or (windowsAt's crops) with each
    // row's even columns first and its odd columns from `odd` on, so that the windows at x, x + 2,
    // x + 4, ... (x even) find each corner in consecutive ints, one vector load for them all.
    struct Layout {
        size_t row = 0;  // ints per row
        int odd = 0;     // 0: the columns in order
        int at(int x, int y) const { return y * static_cast<int>(row) + (odd == 0 ? x : x / 2 + x % 2 * odd); }
        // The sum of rectangle r of the window whose top-left entry is `window`.
        int sum(const int* window, const cv::Rect& r) const {
            return window[at(r.x + r.width, r.y + r.height)] - window[at(r.x + r.width, r.y)] -
                   window[at(r.x, r.y + r.height)] + window[at(r.x, r.y)];
        }
        bool operator==(const Layout&) const = default;
    };
    // A stump's feature as offsets of its rectangles' corners from a window's top-left entry of an
    // integral image of one layout (the sum of rectangle r is at[o[r][0]] - at[o[r][1]] -
    // at[o[r][2]] + at[o[r][3]]), with its weights, next to each other for the cache.
    struct StumpOffsets {
        int o[3][4];
        float weights[3];
        int rects;
        float threshold;
        // The leaf for feature >= threshold ([0]) and < threshold ([1]), picked by index, not by a
        // branch: the comparison is unpredictable, and a mispredicted branch per stump would cost
        // about half of the cascade's time.
        float leaves[2];
    };
    struct Offsets {
        Layout layout;
        std::vector<StumpOffsets> stumps;
    };
    // The stumps' offsets in `table`, prepared again when its layout is not this one.
    const std::vector<StumpOffsets>& prepareOffsets(Offsets& table, const Layout& layout) const;
    // The window's inner rectangle, over which its grey levels are normalised.
    cv::Rect inner() const { return {1, 1, window_.width - 2, window_.height - 2}; }
    // The factor that normalises a window's features, given the sums of its inner rectangle's grey
    // levels and their squares, or 0 for a window rejected outright.
    float normalisation(double sum, double squares) const;
    // Which of the windows pass the stages from `stage` on, for one window or a batch (Lanes), given
    // their top-left entry in an integral image of the offsets' layout. It stops early when
    // Lanes::together says so; `stage` is left at the first stage not run.
    template <class Lanes>
    typename Lanes::Mask stagesAccept(const std::vector<StumpOffsets>& offsets, const int* origin,
                                      typename Lanes::Floats norm, typename Lanes::Mask alive, size_t& stage) const;
    // The windows at x, x + 2, ... (lanes of them, at most a batch) on row y of the current crop
    // that the cascade accepts, as bits (window i: bit i).
    unsigned batchAccepts(int x, int y, int lanes);
    // The current crop's integral images, as cv::integral's (exact sums, the same numbers): the
    // sums in columns_ in a layout of split columns (batchOffsets_'s), with room past each row's even
    // and odd columns for the loads of a batch's last windows, the squares in squares_.
    void integrate();

    cv::Size window_;
    std::vector<Feature> features_;
    std::vector<Stump> stumps_;
    std::vector<Stage> stages_;
    Offsets rowOffsets_, batchOffsets_;  // for acceptsWindow's integral images and windowsAt's crops
    // Reused between calls, so that a count allocates nothing once warm: the current crop and its
    // integral images.
    cv::Mat crop_, squares_;
    std::vector<int> columns_;
};

inline const std::string kEyeCascade = "haarcascade_eye.xml";
inline const std::string kFaceCascade = "haarcascade_frontalface_default.xml";

// The path of Debian opencv-data's cascade file `name`, or empty when it is not installed.
std::string debianCascade(const std::string& name);

// WindowCascade::load(path, debianName), once per thread (windowsAt reuses buffers); an error
// names the file that could not be loaded.
Result<WindowCascade*> threadCascade(const std::string& path, const std::string& debianName);

}  // namespace mf::detect
