// mimicface detect / detect-eval: the chapter-4 skin-colour face detector on a photo, and its
// evaluation on an annotated photo set against OpenCV's Haar cascade.

#include "core/detect/detector.h"
#include "core/detect/evaluation.h"
#include "core/detect/haar_baseline.h"
#include "core/detect/image_io.h"
#include "ui/cli/args.h"
#include "ui/cli/json.h"
#include "ui/commands.h"

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace mf::cli {
namespace {

namespace fs = std::filesystem;


// Writes through a temporary next to the target, then renames (no half-written files).
Status writeImage(const fs::path& path, const cv::Mat& image) {
    fs::path temporary = path;
    temporary.replace_filename(path.stem().string() + ".part" + path.extension().string());
    bool written = false;
    try {
        written = cv::imwrite(temporary.string(), image);
    } catch (const cv::Exception& e) {
        return Error{"cannot write '" + path.string() + "': " + e.what()};
    }
    if (!written) return Error{"cannot write '" + path.string() + "' (unknown image extension or unwritable folder)"};
    std::error_code ec;
    fs::rename(temporary, path, ec);
    if (ec) return Error{"cannot write '" + path.string() + "': " + ec.message()};
    return {};
}

Status writeDebugImages(const fs::path& dir, const detect::DetectDebug& debug, const cv::Mat& annotated) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return Error{"cannot create '" + dir.string() + "': " + ec.message()};
    const std::pair<const char*, const cv::Mat*> images[] = {
        {"1_skin.png", &debug.skin}, {"2_noise_reduced.png", &debug.noiseReduced},
        {"3_candidates.png", &debug.candidates}, {"4_eyes.png", &debug.eyes}, {"5_detected.png", &annotated}};
    for (const auto& [name, image] : images)
        if (Status s = writeImage(dir / name, *image); !s) return s;
    return {};
}

void writePoint(JsonWriter& json, cv::Point2f p) { json.beginArray().value(double(p.x)).value(double(p.y)).endArray(); }

void writeFaces(JsonWriter& json, const std::vector<detect::Face>& faces) {
    json.beginArray();
    for (const detect::Face& f : faces) {
        const cv::Rect2d box = f.boundingBox();
        json.beginObject().key("corners").beginArray();
        for (cv::Point2f c : f.corners) writePoint(json, c);
        json.endArray().key("left_eye");
        writePoint(json, f.leftEye);
        json.key("right_eye");
        writePoint(json, f.rightEye);
        json.key("tilt_degrees").value(f.tiltDegrees).key("score").value(f.score);
        json.key("box").beginArray().value(box.x).value(box.y).value(box.width).value(box.height).endArray();
        json.endObject();
    }
    json.endArray();
}

void writeSummary(JsonWriter& json, const detect::EvalSummary& s) {
    json.key("images").value(s.images).key("faces").value(s.faces).key("hits").value(s.hits);
    json.key("detection_rate").value(s.detectionRate()).key("false_positives").value(s.falsePositives);
    json.key("ms_per_image_mean").value(s.msMean).key("ms_per_image_max").value(s.msMax);
    json.key("per_image").beginArray();
    for (const detect::ImageResult& r : s.perImage) {
        json.beginObject().key("file").value(r.file).key("faces").value(r.counts.faces);
        json.key("detections").value(r.detections).key("hits").value(r.counts.hits);
        json.key("false_positives").value(r.counts.falsePositives).key("ms").value(r.ms);
        if (!r.error.empty()) json.key("error").value(r.error);
        json.endObject();
    }
    json.endArray();
}

void printSummary(const char* name, const detect::EvalSummary& s) {
    std::printf("%s: %d images, %d faces: detection rate %d/%d = %.1f%%, false positives %d, "
                "%.1f ms/image mean, %.1f max\n",
                name, s.images, s.faces, s.hits, s.faces, 100.0 * s.detectionRate(), s.falsePositives, s.msMean, s.msMax);
    for (const detect::ImageResult& r : s.perImage)
        std::printf("  %-28s %4dx%-4d faces %d  dets %d  hits %d  FP %d  %7.1f ms%s%s\n", r.file.c_str(), r.size.width,
                    r.size.height, r.counts.faces, r.detections, r.counts.hits, r.counts.falsePositives, r.ms,
                    r.error.empty() ? "" : "  error: ", r.error.c_str());
}

}  // namespace

int runDetect(CommandArgs args) {
    std::string image, out, debugDir;
    bool json = false;
    ArgParser parser("detect", "Detect faces in a colour photo with the skin-colour and eye-pair method (chapter 4).\n"
                               "Prints each face's tilted box (4 corners), eye centres and score.");
    parser.positional("IMAGE", "a colour photo (PNG, JPEG, ...; at most 50 megapixels)", &image);
    parser.option("out", "ANNOTATED.png", "write the photo with the detected faces drawn on it", &out);
    parser.flag("json", "print the result as JSON", &json);
    parser.option("debug-dir", "DIR", "write the intermediate images of Figure 4.9 into DIR", &debugDir);
    detect::DetectorConfig config;
    parser.flag("normalise-luminance", "apply the document's luminance normalisation (eq. 4.1; off by default)",
                &config.luminance.enabled);
    parser.flag("multi-scale", "search eye pairs under several face-width hypotheses where the candidate-sized "
                "search finds none (off by default)", &config.eyes.multiScale);
    bool documentOnly = false;
    parser.flag("document-only", "only the document's candidate-by-candidate eye search (no eye-pair scan)",
                &documentOnly);
    if (auto exit = parser.parse(args)) return *exit;
    config.scan.enabled = !documentOnly;

    Result<cv::Mat> photo = detect::loadImage(image);
    if (!photo) throw Failure(photo.error().message);
    detect::DetectDebug debug;
    const auto start = std::chrono::steady_clock::now();
    Result<std::vector<detect::Face>> faces = detect::detectFaces(*photo, config, debugDir.empty() ? nullptr : &debug);
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    if (!faces) throw Failure("'" + image + "': " + faces.error().message);

    if (!out.empty() || !debugDir.empty()) {
        const cv::Mat annotated = detect::drawFaces(*photo, *faces);
        if (!out.empty())
            if (Status s = writeImage(out, annotated); !s) throw Failure(s.message());
        if (!debugDir.empty())
            if (Status s = writeDebugImages(debugDir, debug, annotated); !s) throw Failure(s.message());
    }
    if (json) {
        JsonWriter w;
        w.beginObject().key("image").value(image).key("width").value(photo->cols).key("height").value(photo->rows);
        w.key("ms").value(elapsed.count()).key("faces");
        writeFaces(w, *faces);
        w.endObject();
        std::puts(w.str().c_str());
    } else {
        std::printf("%s: %zu face(s), %.1f ms\n", image.c_str(), faces->size(), elapsed.count());
        for (const detect::Face& f : *faces)
            std::printf("  box (%.0f,%.0f) (%.0f,%.0f) (%.0f,%.0f) (%.0f,%.0f)  eyes (%.0f,%.0f) (%.0f,%.0f)  "
                        "tilt %.1f deg  score %.2f\n",
                        f.corners[0].x, f.corners[0].y, f.corners[1].x, f.corners[1].y, f.corners[2].x, f.corners[2].y,
                        f.corners[3].x, f.corners[3].y, f.leftEye.x, f.leftEye.y, f.rightEye.x, f.rightEye.y,
                        f.tiltDegrees, f.score);
    }
    return 0;
}

int runDetectEval(CommandArgs args) {
    std::string annotations, baseline, repeatsText = "3";
    bool json = false;
    ArgParser parser("detect-eval",
                     "Evaluate the face detector on an annotated photo set (CSV file,x,y,w,h,ignore; paths relative\n"
                     "to the CSV). A hit is IoU >= 0.4 with an unmatched face, matched greedily; detections touching\n"
                     "an ignore box are not false positives. Times exclude decoding and use one thread.");
    parser.positional("ANNOTATIONS.csv", "the annotations file", &annotations);
    parser.option("baseline", "haar", "also run OpenCV's Haar cascade (frontalface_default) on the same images", &baseline);
    parser.option("repeats", "N", "timed runs per image after one warm-up; the median is kept (default 3)", &repeatsText);
    parser.flag("json", "print the figures as JSON", &json);
    detect::DetectorConfig config;
    parser.flag("normalise-luminance", "apply the document's luminance normalisation (eq. 4.1; off by default)",
                &config.luminance.enabled);
    parser.flag("multi-scale", "search eye pairs under several face-width hypotheses where the candidate-sized "
                "search finds none (off by default)", &config.eyes.multiScale);
    bool documentOnly = false;
    parser.flag("document-only", "only the document's candidate-by-candidate eye search (no eye-pair scan)",
                &documentOnly);
    if (auto exit = parser.parse(args)) return *exit;
    config.scan.enabled = !documentOnly;
    int repeats = 3;
    static constexpr const char* kBaselines[] = {"haar"};
    if (parser.given("baseline")) baseline = parseChoice(baseline, "--baseline", kBaselines);
    repeats = static_cast<int>(parseInteger(repeatsText, "--repeats", 1, 100));

    Result<std::vector<detect::AnnotatedImage>> set = detect::readAnnotations(annotations);
    if (!set) throw Failure(set.error().message);
    std::vector<detect::BoxDetector> detectors = {[config](const cv::Mat& bgr) -> Result<std::vector<cv::Rect2d>> {
        Result<std::vector<detect::Face>> faces = detect::detectFaces(bgr, config);
        if (!faces) return faces.error();
        std::vector<cv::Rect2d> boxes;
        for (const detect::Face& f : *faces) boxes.push_back(f.boundingBox());
        return boxes;
    }};
    std::string haarPath;
    if (!baseline.empty()) {
        Result<detect::HaarDetector> haar = detect::HaarDetector::load();
        if (!haar) throw Failure(haar.error().message);
        haarPath = haar->path();
        detectors.push_back([h = std::move(*haar)](const cv::Mat& bgr) mutable -> Result<std::vector<cv::Rect2d>> {
            return h.detect(bgr);
        });
    }
    cv::setNumThreads(1);  // honest single-core timing for both detectors
    Result<std::vector<detect::EvalSummary>> results = detect::evaluateDetectors(annotations, *set, detectors, repeats);
    if (!results) throw Failure(results.error().message);

    if (json) {
        JsonWriter w;
        w.beginObject().key("method").value("skin-colour + eye pair (chapter 4)").key("threads").value(1);
        w.key("repeats").value(repeats).key("luminance_normalisation").value(config.luminance.enabled).key("multi_scale").value(config.eyes.multiScale);
        w.key("eye_pair_scan").value(config.scan.enabled);
        writeSummary(w, (*results)[0]);
        if (results->size() > 1) {
            w.key("baseline").beginObject().key("name").value("haar").key("cascade").value(haarPath);
            writeSummary(w, (*results)[1]);
            w.endObject();
        }
        w.endObject();
        std::puts(w.str().c_str());
    } else {
        printSummary("skin-colour + eyes", (*results)[0]);
        if (results->size() > 1) printSummary("haar baseline", (*results)[1]);
        std::printf("(one thread, median of %d timed runs per image, decoding excluded)\n", repeats);
    }
    return 0;
}

}  // namespace mf::cli
