#include "core/detect/eye_scan.h"

#include "core/detect/area_resize.h"
#include "core/detect/eyes.h"
#include "core/detect/face_check.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>

namespace mf::detect {
namespace {

struct Block : EyeBlock {
    bool strict = false;  // found only by the strict binarisation (ScanConfig::strictRelativeValley)
};

// The document's radius r (for a face EyeConfig::canonicalWidth wide) at a face width of `width`.
int scaledRadius(int r, double width, const EyeConfig& eyes) {
    return std::max(1, static_cast<int>(std::lround(r * width / eyes.canonicalWidth)));
}

// Images of one pyramid level, each a view of a buffer that only grows (to the first, largest level
// of the largest photo seen): the scan allocates no image per level or threshold, since fresh
// multi-megabyte buffers cost a page fault per 4 KiB (README, "Speed").
struct LevelImages {
    cv::Mat grey, skin, closed, valley, nearSkin, candidates, threshold, binary, blocks, scratch;

    void resize(cv::Size size) {
        cv::Mat* images[] = {&grey,       &skin,      &closed, &valley, &nearSkin,
                             &candidates, &threshold, &binary, &blocks, &scratch};
        for (size_t i = 0; i < std::size(images); ++i) view(storage[i], *images[i], size);
    }

private:
    static void view(cv::Mat& storage, cv::Mat& image, cv::Size size) {
        if (storage.cols < size.width || storage.rows < size.height)
            storage.create(std::max(storage.rows, size.height), std::max(storage.cols, size.width), CV_8U);
        image = storage(cv::Rect({0, 0}, size));
    }
    cv::Mat storage[10];
};

// The box `box` grown by `margin` pixels on each side, within an image of `size`.
cv::Rect grown(cv::Rect box, int margin, cv::Size size) {
    return (box + cv::Point(-margin, -margin) + cv::Size(2 * margin, 2 * margin)) & cv::Rect({0, 0}, size);
}

// The radius of the blocks' closing at the scan's face width.
int blockCloseRadius(const DetectorConfig& config) {
    return scaledRadius(config.eyes.blockCloseRadius, config.scan.canonicalFaceWidth, config.eyes);
}

// The blocks of one binarised valley image (images.binary within `work`, which holds every set pixel
// with a margin of twice the closing radius: the closing is the same there, and nothing outside): closing,
// rule 2's area and rule 3's eccentricity; a block already found by an earlier binarisation (same place,
// similar size) is not added again. New blocks are marked `strict` as given.
void addBlocks(LevelImages& images, cv::Rect work, const DetectorConfig& config, std::vector<Block>& blocks,
               cv::Mat* debug, bool strict) {
    const ScanConfig& scan = config.scan;
    cv::Mat closed = images.blocks(work), scratch = images.scratch(work);
    closeWithDisk(images.binary(work), blockCloseRadius(config), closed, scratch);
    if (debug) (*debug)(work) |= closed;
    const double faceArea = scan.canonicalFaceWidth * scan.canonicalFaceWidth;
    const size_t known = blocks.size();
    for (const EyeBlock& block : findBlocks(closed, scan.minBlockArea * faceArea, scan.maxBlockArea * faceArea,
                                            config.eyes.maxEccentricity, work.tl())) {
        const auto end = blocks.begin() + static_cast<std::ptrdiff_t>(known);
        const bool seen = std::any_of(blocks.begin(), end, [&](const Block& o) {
            return cv::norm(o.centre - block.centre) < 1.0 &&
                   std::min(o.area, block.area) > 0.8 * std::max(o.area, block.area);
        });
        if (!seen) blocks.push_back({block, strict});
    }
}

// images.binary within `work` (which holds every candidate pixel): the candidate pixels at least `ratio`
// darker than the closing.
void binariseRelative(LevelImages& images, cv::Rect work, double ratio) {
    const cv::Mat threshold = images.threshold(work), binary = images.binary(work);
    images.closed(work).convertTo(threshold, CV_8U, ratio);
    cv::compare(images.valley(work), threshold, binary, cv::CMP_GE);
    cv::bitwise_and(binary, images.candidates(work), binary);
}

// images.candidates: the pixels whose valley is at least `minValley` and that lie within `near` pixels
// (a square) of skin. Outside the skin's box grown by `near` no pixel is near skin, so the dilation
// and the tests are done within that box only.
void nearSkinCandidates(LevelImages& images, int near, int minValley) {
    images.candidates.setTo(0);
    const cv::Rect skinBox = cv::boundingRect(images.skin);
    if (skinBox.empty()) return;
    const cv::Rect region = grown(skinBox, near, images.skin.size());
    const cv::Mat nearSkin = images.nearSkin(region), candidates = images.candidates(region);
    // Views: pixels outside the level are the border; skin pixels outside `region` do not exist.
    cv::dilate(images.skin(region), nearSkin, cv::getStructuringElement(cv::MORPH_RECT, {2 * near + 1, 2 * near + 1}),
               {-1, -1}, 1, cv::BORDER_CONSTANT | cv::BORDER_ISOLATED, cv::morphologyDefaultBorderValue());
    cv::compare(images.valley(region), minValley, candidates, cv::CMP_GE);
    cv::bitwise_and(candidates, nearSkin, candidates);
}

// images.binary within `work` (which holds the candidates' box `region`): the candidate pixels whose
// valley is at least `fraction` of the deepest valley within `half` pixels (a square window). The deepest
// valley is only needed at candidate pixels, so it is computed within their box (plus the window's reach:
// the same maxima there), not over the level.
void binariseLocal(LevelImages& images, cv::Rect work, cv::Rect region, int half, double fraction) {
    images.binary(work).setTo(0);
    const cv::Rect reach = grown(region, half, images.valley.size());
    const cv::Mat window = cv::getStructuringElement(cv::MORPH_RECT, {2 * half + 1, 2 * half + 1});
    // Views: pixels outside the level are the border, outside `reach` within the level never in a window.
    cv::dilate(images.valley(reach), images.threshold(reach), window, {-1, -1}, 1,
               cv::BORDER_CONSTANT | cv::BORDER_ISOLATED, cv::morphologyDefaultBorderValue());
    const cv::Mat threshold = images.threshold(region), binary = images.binary(region);
    threshold.convertTo(threshold, CV_8U, fraction);
    cv::compare(images.valley(region), threshold, binary, cv::CMP_GE);
    cv::bitwise_and(binary, images.candidates(region), binary);
}

// Valley blocks at one pyramid level (faces scan.canonicalFaceWidth wide; images.grey and .skin
// filled): eq. 4.7, binarised relative to the closing (relativeValley) and to the neighbourhood
// (localValley), near skin only; with `strict`, also by the strict binarisation (strictRelativeValley).
std::vector<Block> levelBlocks(LevelImages& images, const DetectorConfig& config, bool strict, cv::Mat* debug) {
    const ScanConfig& scan = config.scan;
    const double width = scan.canonicalFaceWidth;
    closeWithDisk(images.grey, scaledRadius(config.eyes.valleyCloseRadius, width, config.eyes), images.closed,
                  images.scratch);
    cv::subtract(images.closed, images.grey, images.valley);  // eq. 4.7 (saturating: closing never darkens)
    const int near = std::max(1, static_cast<int>(std::lround(scan.nearSkinFraction * width)));
    nearSkinCandidates(images, near, scan.minValley);
    if (debug) *debug = cv::Mat::zeros(images.grey.size(), CV_8U);

    std::vector<Block> blocks;
    // Every binarisation is of candidate pixels only: the images are made within the candidates' box
    // grown by twice the blocks' closing radius (addBlocks), not over the level.
    const cv::Rect region = cv::boundingRect(images.candidates);
    if (region.empty()) return blocks;
    const cv::Rect work = grown(region, 2 * blockCloseRadius(config), images.grey.size());
    binariseRelative(images, work, scan.relativeValley);
    addBlocks(images, work, config, blocks, debug, false);
    if (scan.localValley > 0.0) {
        const int half = static_cast<int>(std::lround(0.5 * scan.localWindow * width));
        binariseLocal(images, work, region, half, scan.localValley);
        addBlocks(images, work, config, blocks, debug, false);
    }
    if (strict) {
        binariseRelative(images, work, scan.strictRelativeValley);
        addBlocks(images, work, config, blocks, debug, true);
    }
    std::sort(blocks.begin(), blocks.end(), [](const Block& a, const Block& b) { return a.centre.x < b.centre.x; });
    return blocks;
}

// The level's grey image (level sized for it): cv::resize's INTER_AREA below the working size
// (INTER_LINEAR above), with resizeArea's faster pass where it gives the same bytes.
void resampleLevel(const cv::Mat& grey, double scale, cv::Mat& level) {
    thread_local AreaResizeBuffers buffers;
    const double cell = 1.0 / scale;
    if (scale < 1.0 && std::abs(cell - std::round(cell)) > 1e-9)
        resizeArea(grey, level, scale, buffers);
    else
        cv::resize(grey, level, {}, scale, scale, scale < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
}

// Counts of accepted eye-cascade windows at a pair's eyes, each evaluated only when asked for and only
// as far as asked (WindowCascade::windowsAt): asking again for more goes on where the count stopped.
class EyeWindows {
public:
    EyeWindows(const Face& face, const cv::Mat& grey, const EyeCheckConfig& check, WindowCascade& classifier)
        : face_(face), grey_(grey), check_(check), classifier_(classifier) {
        const cv::Point2f axis = face.rightEye - face.leftEye;
        distance_ = cv::norm(axis);
        along_ = axis * static_cast<float>(1.0 / distance_);
    }
    int left(int enough) { return count(left_, face_.leftEye, enough); }
    int right(int enough) { return count(right_, face_.rightEye, enough); }
    // Accepted windows at the weaker eye, counted up to upTo (the right eye only when the left has some).
    int support(int upTo) {
        const int l = left(upTo);
        return std::min({l, l > 0 ? right(upTo) : 0, upTo});
    }

private:
    int count(WindowCascade::WindowCount& state, cv::Point2f eye, int enough) {
        return classifier_.windowsAt(grey_, eye, along_, distance_, check_.windows, enough, state);
    }
    const Face& face_;
    const cv::Mat& grey_;
    const EyeCheckConfig& check_;
    WindowCascade& classifier_;
    double distance_;
    cv::Point2f along_;
    WindowCascade::WindowCount left_, right_;
};

// The eye check of a pair that uses a block of the strict binarisation (ScanConfig::strictRelativeValley)
// and passed the face check: both eyes confirmed (EyeCheckConfig::strictWindows). Most such pairs fail
// it, so the eye of the strict block (the likelier to fail) is classified first, each eye only up to the
// count needed, and the support (up to supportWindows, as for any accepted pair) only once accepted.
bool acceptStrictPair(Face& face, const EyeCheckConfig& check, EyeWindows& windows, bool leftFirst) {
    const int needed = check.strictWindows;
    if (needed > 0 && (leftFirst ? windows.left(needed) < needed || windows.right(needed) < needed
                                 : windows.right(needed) < needed || windows.left(needed) < needed))
        return false;
    if (check.supportWindows > 0) {
        face.eyeSupport = windows.support(check.supportWindows);  // the counts go on where they stopped
    }
    return true;
}

// Whether the scan uses the face-cascade route (FaceCascadeConfig; it measures the eye support).
bool faceCascadeRoute(const DetectorConfig& config, const Cascades& cascades) {
    return cascades.eyes && cascades.faces && config.faceCascade.minWindows > 0;
}

// Accepted face-cascade windows at the face centre the pair implies (FaceCascadeConfig), counted up to
// `enough`.
int faceWindows(const Face& face, const cv::Mat& grey, const FaceCascadeConfig& route, WindowCascade& cascade,
                int enough) {
    const cv::Point2f axis = face.rightEye - face.leftEye;
    const double distance = cv::norm(axis);
    const cv::Point2f along = axis * static_cast<float>(1.0 / distance), down(-along.y, along.x);
    const cv::Point2f centre =
        0.5f * (face.leftEye + face.rightEye) + down * static_cast<float>(route.centreBelow * distance);
    return cascade.windowsAt(grey, centre, along, distance, route.windows, enough);
}

// The face check, and with the eye cascade the learned eye check's veto (EyeCheckConfig): one eye
// confirmed suffices. A `strict` pair (one of its blocks is the strict binarisation's; `strictLeft`: the
// left one) needs both eyes confirmed. The second eye is only classified when the first does not
// decide, or for the support of an accepted pair (EyeCheckConfig::supportWindows: windows at the
// weaker eye), which is stored in `face`. `eyeWindows`: null without the eye cascade.
bool acceptByChecks(const FaceEvidence& e, Face& face, const DetectorConfig& config, EyeWindows* eyeWindows,
                    bool strict, bool strictLeft) {
    const EyeCheckConfig& check = config.eyeCheck;
    if (!fitsSkin(e, config.scan) || !hasFaceContrasts(e, config.scan)) return false;
    if (!eyeWindows) return true;
    EyeWindows& windows = *eyeWindows;
    if (strict) return acceptStrictPair(face, check, windows, strictLeft);
    const int needed = check.vetoWindows;
    const int enough = std::max(needed, check.supportWindows);  // one count serves the check and the support
    if (needed > 0 && windows.left(enough) < needed && windows.right(enough) < needed) return false;
    if (check.supportWindows > 0) face.eyeSupport = std::min(windows.support(enough), check.supportWindows);
    return true;
}

// The face-cascade route (FaceCascadeConfig) for a pair the checks rejected: some skin on its cheeks,
// the contrasts within the route's slack, and the face cascade's windows at its face centre; its eye
// support is measured as any accepted pair's, going on with the counts the checks left in `windows`.
bool acceptByFaceCascade(const FaceEvidence& e, Face& face, const cv::Mat& grey, const DetectorConfig& config,
                         const Cascades& cascades, EyeWindows* windows) {
    const FaceCascadeConfig& route = config.faceCascade;
    if (!faceCascadeRoute(config, cascades) || e.cheekSkin < route.skinFloor ||
        !hasFaceContrasts(e, config.scan, route.slack) ||
        faceWindows(face, grey, route, *cascades.faces, route.minWindows) < route.minWindows)
        return false;
    const int support = config.eyeCheck.supportWindows;
    if (support > 0) face.eyeSupport = windows->support(support);
    return true;
}

// The face cascade's veto (FaceCascadeConfig::vetoSupport) on a pair the checks accepted: with one eye
// confirmed only, the face needs a face window too.
bool passesFaceVeto(const Face& face, const cv::Mat& grey, const DetectorConfig& config, const Cascades& cascades) {
    const FaceCascadeConfig& veto = config.faceCascade;
    return !cascades.eyes || !cascades.faces || veto.vetoSupport <= 0 || face.eyeSupport >= veto.vetoSupport ||
           faceWindows(face, grey, veto, *cascades.faces, 1) >= 1;
}

// The eye-and-cheek area inside the image, then the checks and the face cascade's veto, or else the
// face-cascade route. `face` is in grey's pixels.
bool acceptPair(const FaceEvidence& e, Face& face, const cv::Mat& grey, const DetectorConfig& config,
                const Cascades& cascades, bool strict, bool strictLeft) {
    if (!e.inside) return false;
    std::optional<EyeWindows> windows;  // one count for the checks and the route
    if (cascades.eyes) windows.emplace(face, grey, config.eyeCheck, *cascades.eyes);
    EyeWindows* eyeWindows = windows ? &*windows : nullptr;
    if (acceptByChecks(e, face, config, eyeWindows, strict, strictLeft))
        return passesFaceVeto(face, grey, config, cascades);
    return acceptByFaceCascade(e, face, grey, config, cascades, eyeWindows);
}

}  // namespace

std::vector<Face> scanFaces(const cv::Mat& grey, const cv::Mat& skin, const DetectorConfig& config, ScanDebug* debug,
                            const Cascades& cascades) {
    const ScanConfig& scan = config.scan;
    const EyeConfig& eyes = config.eyes;
    std::vector<Face> faces;
    if (debug) debug->blocks = cv::Mat::zeros(grey.size(), CV_8U);
    const double width = scan.canonicalFaceWidth;
    const double step = std::max(1.05, scan.scaleStep);
    const double largest = std::min(grey.cols, grey.rows);
    // Kept between calls (per thread): the next photo of a similar size reuses the touched pages.
    thread_local LevelImages images;
    const bool strict = cascades.eyes && scan.strictRelativeValley > 0.0 && config.eyeCheck.strictWindows > 0;
    // The least cheek skin with which a pair can be accepted: pairs with less are not measured further
    // (with debug output, every pair is).
    const double routeFloor = std::min(config.faceCascade.skinFloor, scan.minCheekSkin);
    const double skinFloor = debug ? 0.0 : faceCascadeRoute(config, cascades) ? routeFloor : scan.minCheekSkin;
    for (double faceWidth = std::max(4.0, scan.minFaceWidth); faceWidth <= largest; faceWidth *= step) {
        const double scale = width / faceWidth;
        // The size cv::resize computes for these factors, so that it writes into the views.
        images.resize({cvRound(grey.cols * scale), cvRound(grey.rows * scale)});
        const cv::Mat& g = images.grey;
        const cv::Mat& s = images.skin;
        resampleLevel(grey, scale, images.grey);
        cv::resize(skin, images.skin, images.skin.size(), 0, 0, cv::INTER_NEAREST);
        cv::Mat levelDebug;
        const std::vector<Block> blocks = levelBlocks(images, config, strict, debug ? &levelDebug : nullptr);
        if (debug) {
            cv::resize(levelDebug, levelDebug, grey.size(), 0, 0, cv::INTER_NEAREST);
            debug->blocks |= levelDebug;
        }
        const PairRules rules(eyes, width);
        for (size_t i = 0; i < blocks.size(); ++i)  // blocks sorted by x: a pair spans at most maxDistance in x
            for (size_t j = i + 1; j < blocks.size() && blocks[j].centre.x - blocks[i].centre.x <= rules.maxDistance; ++j) {
                const Block& a = blocks[i];
                const Block& b = blocks[j];
                if (!rules.accept(a, b)) continue;
                const FaceEvidence evidence = measureFace(g, s, a.centre, b.centre, scan, eyes, config.box, skinFloor);
                const float back = static_cast<float>(1.0 / scale);
                Face face = faceFromEyes(a.centre * back, b.centre * back, config.box, faceScore(evidence));
                if (debug) debug->tested.push_back(face), debug->evidence.push_back(evidence);
                if (acceptPair(evidence, face, grey, config, cascades, a.strict || b.strict, a.strict))
                    faces.push_back(face);
            }
    }
    return faces;
}

}  // namespace mf::detect
