#include "core/detect/detector.h"

#include "core/detect/area_resize.h"
#include "core/detect/colour.h"
#include "core/detect/window_cascade.h"
#include "core/detect/eye_scan.h"
#include "core/detect/eyes.h"
#include "core/detect/ranking.h"
#include "core/detect/regions.h"
#include "core/detect/skin.h"
#include "core/detect/skin_model.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mf::detect {

Status checkColourImage(const cv::Mat& image) {
    if (image.empty()) return Error{"the image is empty (0x0 pixels)"};
    if (image.type() != CV_8UC3) return Error{"the image is not 8-bit, 3-channel colour"};
    if (!isColourImage(image))
        return Error{"the image is greyscale: the skin-colour method (chapter 4) needs a colour photo"};
    return {};
}

namespace {

// One box per face (ranking.h), then, with the eye check's support measured, the faces whose cheeks
// do not have the colour of the photo's vouched faces are dropped (skin_model.h).
std::vector<Face> finalFaces(std::vector<Face> faces, const cv::Mat& bgr, const DetectorConfig& config) {
    faces = rankFaces(std::move(faces), config);
    if (config.scan.enabled && config.eyeCheck.enabled)
        faces = keepSkinConsistent(std::move(faces), bgr, config.adaptiveSkin);
    return faces;
}

}  // namespace

Result<std::vector<Face>> detectFaces(const cv::Mat& bgr, const DetectorConfig& config, DetectDebug* debug) {
    if (Status colour = checkColourImage(bgr); !colour) return colour.error();

    // Work at a bounded resolution; eyes are verified on the full-resolution grey image.
    const int longSide = std::max(bgr.cols, bgr.rows);
    const double scale = config.workingLongSide > 0 && longSide > config.workingLongSide
                             ? static_cast<double>(config.workingLongSide) / longSide : 1.0;
    cv::Mat work;
    if (scale < 1.0) {
        thread_local AreaResizeBuffers buffers;
        const double cell = 1.0 / scale;
        if (std::abs(cell - std::round(cell)) > 1e-9) {  // resizeArea: cv::resize's INTER_AREA, faster
            work.create(cvRound(bgr.rows * scale), cvRound(bgr.cols * scale), CV_8UC3);
            resizeArea(bgr, work, scale, buffers);
        } else {
            cv::resize(bgr, work, {}, scale, scale, cv::INTER_AREA);
        }
    } else {
        work = bgr;
    }

    const NormalisedImage normalised = normaliseLuminance(work, config.luminance);  // eq. 4.1
    const cv::Mat skin = segmentSkin(normalised.bgr, config.skin);                  // eqs. 4.2, 4.3, 3.25
    CandidateDebug candidateDebug;
    const std::vector<Candidate> candidates = findCandidates(skin, config.regions, debug ? &candidateDebug : nullptr);

    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    if (debug) {
        debug->skin = skin;
        debug->noiseReduced = candidateDebug.noiseReduced;
        debug->candidates = candidateDebug.candidates;
        debug->eyes = cv::Mat::zeros(work.size(), CV_8U);
        debug->luminanceRatio = normalised.ratio;
        debug->luminanceAdjusted = normalised.adjusted;
    }

    std::vector<Face> faces;
    if (config.scan.enabled) {
        Cascades cascades;
        if (config.eyeCheck.enabled) {
            Result<WindowCascade*> eyes = threadCascade(config.eyeCheck.cascadePath, kEyeCascade);
            if (!eyes) return eyes.error();
            cascades.eyes = *eyes;
            if (config.faceCascade.minWindows > 0 || config.faceCascade.vetoSupport > 0) {
                Result<WindowCascade*> faces = threadCascade(config.faceCascade.cascadePath, kFaceCascade);
                if (!faces) return faces.error();
                cascades.faces = *faces;
            }
        }
        cv::Mat workGrey = grey;  // the same conversion when the photo is worked on at full size
        if (scale < 1.0) cv::cvtColor(work, workGrey, cv::COLOR_BGR2GRAY);
        ScanDebug scanDebug;
        for (Face& f : scanFaces(workGrey, skin, config, debug ? &scanDebug : nullptr, cascades)) {
            f.scaleBy(1.0 / scale);
            faces.push_back(f);
        }
        if (debug) debug->eyes |= scanDebug.blocks;
    }
    const cv::Rect imageRect(0, 0, bgr.cols, bgr.rows);
    for (const Candidate& c : candidates) {
        const cv::Rect full = cv::Rect(cvRound(c.box.x / scale), cvRound(c.box.y / scale),
                                       cvRound(c.box.width / scale), cvRound(c.box.height / scale)) & imageRect;
        if (full.width < 4 || full.height < 4) continue;
        EyeDebug eyeDebug;
        std::vector<EyePair> pairs;
        if (auto eyes = findEyePair(grey(full), c.mask, config.eyes, debug ? &eyeDebug : nullptr)) {
            pairs.push_back(*eyes);  // the document's single hypothesis: the candidate is the face
        } else if (config.eyes.multiScale) {
            pairs = findEyePairs(grey(full), c.mask, config.eyes, config.box);
        }
        if (debug && !eyeDebug.blocks.empty()) {
            cv::Mat blocks;
            cv::resize(eyeDebug.blocks, blocks, c.box.size(), 0, 0, cv::INTER_NEAREST);
            debug->eyes(c.box).setTo(255, blocks);
        }
        const cv::Point2f offset(static_cast<float>(full.x), static_cast<float>(full.y));
        for (const EyePair& eyes : pairs)
            faces.push_back(faceFromEyes(eyes.left + offset, eyes.right + offset, config.box, eyes.similarity));
    }
    return finalFaces(std::move(faces), bgr, config);
}

cv::Mat drawFaces(const cv::Mat& bgr, const std::vector<Face>& faces) {
    cv::Mat out = bgr.clone();
    const int thickness = std::max(1, std::max(out.cols, out.rows) / 400);
    for (const Face& f : faces) {
        std::vector<cv::Point> corners(f.corners.begin(), f.corners.end());
        cv::polylines(out, corners, true, {0, 255, 0}, thickness, cv::LINE_AA);
        for (cv::Point2f eye : {f.leftEye, f.rightEye})
            cv::circle(out, eye, 2 * thickness + 1, {0, 0, 255}, cv::FILLED, cv::LINE_AA);
        char label[16];
        std::snprintf(label, sizeof label, "%.2f", f.score);
        cv::putText(out, label, corners[0], cv::FONT_HERSHEY_SIMPLEX, 0.4 * thickness, {0, 255, 0}, thickness);
    }
    return out;
}

}  // namespace mf::detect
