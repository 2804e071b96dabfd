#include "core/detect/evaluation.h"

#include "core/detect/image_io.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mf::detect {
namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    std::string field;
    while (std::getline(in, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    return fields;
}

bool parseInt(const std::string& text, int& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

Result<std::vector<AnnotatedImage>> readAnnotations(const std::string& csvPath) {
    std::ifstream in(csvPath);
    if (!in) return Error{"cannot open annotations '" + csvPath + "'"};
    std::vector<AnnotatedImage> images;
    std::string line;
    int lineNumber = 0;
    auto fail = [&](const std::string& why) { return Error{csvPath + ":" + std::to_string(lineNumber) + ": " + why}; };
    while (std::getline(in, line)) {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (lineNumber == 1) {
            if (line != "file,x,y,w,h,ignore") return fail("expected the header 'file,x,y,w,h,ignore'");
            continue;
        }
        if (line.empty()) continue;
        const std::vector<std::string> f = splitCsvLine(line);
        if (f.size() != 6) return fail("expected 6 fields (file,x,y,w,h,ignore), found " + std::to_string(f.size()));
        if (f[0].empty()) return fail("empty file name");
        auto it = std::find_if(images.begin(), images.end(), [&](const AnnotatedImage& a) { return a.file == f[0]; });
        if (it == images.end()) it = images.insert(images.end(), AnnotatedImage{f[0], {}});
        if (f[1].empty() && f[2].empty() && f[3].empty() && f[4].empty()) continue;  // an image without faces
        int x, y, w, h, ignore = 0;
        if (!parseInt(f[1], x) || !parseInt(f[2], y) || !parseInt(f[3], w) || !parseInt(f[4], h))
            return fail("x, y, w, h must be integers");
        if (w <= 0 || h <= 0) return fail("box width and height must be positive");
        if (!f[5].empty() && (!parseInt(f[5], ignore) || (ignore != 0 && ignore != 1)))
            return fail("ignore must be 0 or 1");
        it->truth.push_back({cv::Rect2d(x, y, w, h), ignore == 1});
    }
    if (images.empty()) return Error{csvPath + ": no images listed"};
    return images;
}

Result<std::vector<EvalSummary>> evaluateDetectors(const std::string& csvPath, const std::vector<AnnotatedImage>& set,
                                                   const std::vector<BoxDetector>& detectors, int repeats) {
    const std::filesystem::path baseDir = std::filesystem::path(csvPath).parent_path();
    std::vector<EvalSummary> summaries(detectors.size());
    for (const AnnotatedImage& entry : set) {
        Result<cv::Mat> image = loadImage((baseDir / entry.file).string());
        if (!image) return image.error();
        for (size_t d = 0; d < detectors.size(); ++d) {
            ImageResult row;
            row.file = entry.file;
            row.size = image->size();
            std::vector<double> times;
            Result<std::vector<cv::Rect2d>> boxes = std::vector<cv::Rect2d>{};
            const int runs = repeats > 1 ? repeats + 1 : 1;
            for (int run = 0; run < runs; ++run) {
                const auto start = std::chrono::steady_clock::now();
                boxes = detectors[d](*image);
                const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
                if (runs == 1 || run > 0) times.push_back(elapsed.count());
            }
            std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
            row.ms = times[times.size() / 2];
            if (boxes) {
                row.detections = static_cast<int>(boxes->size());
                row.counts = matchDetections(*boxes, entry.truth);
            } else {
                row.error = boxes.error().message;
                row.counts = matchDetections({}, entry.truth);
            }
            EvalSummary& s = summaries[d];
            ++s.images;
            s.faces += row.counts.faces;
            s.hits += row.counts.hits;
            s.falsePositives += row.counts.falsePositives;
            s.msMean += row.ms;
            s.msMax = std::max(s.msMax, row.ms);
            s.perImage.push_back(std::move(row));
        }
    }
    for (EvalSummary& s : summaries)
        if (s.images > 0) s.msMean /= s.images;
    return summaries;
}

}  // namespace mf::detect
