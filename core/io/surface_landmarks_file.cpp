#include "core/io/surface_landmarks_file.h"

#include "core/util/atomic_file.h"
#include "core/util/format.h"
#include "core/util/text_reader.h"

namespace mf {
namespace {

using namespace text;

class SurfaceLandmarkReader {
public:
    SurfaceLandmarkReader(const std::string& fileName, const SurfaceModel& model) : errors_(fileName), model_(model) {}

    Result<SurfaceLandmarks> read(std::string_view text) {
        scanLines(
            text, [this](const TextLine& line) { readLine(line); },
            [this](int, std::string_view comment) {
                if (!count_.given()) out_.comments.emplace_back(comment);
            });
        if (!stopped_ && !count_.given()) errors_.add(0, "no 'n COUNT' line: this is not a surface landmark file");
        for (size_t i = 0; i < lines_.size(); ++i)
            if (!lines_[i])
                errors_.add(count_.line, "landmark " + std::to_string(i) + " has no 'l " + std::to_string(i) +
                                             " SURFACE U V' line");
        if (!errors_.empty()) return errors_.error();
        return std::move(out_);
    }

private:
    void readLine(const TextLine& line) {
        if (stopped_) return;
        Fields fields(line, errors_);
        if (!count_.given()) {
            stopped_ = true;
            if (line.tag != 'n')
                return errors_.add(line.number,
                                   "the first line that is not a comment must be 'n COUNT' (the number of landmarks)");
            const auto n = fields.count("the landmark count", kMaxSurfaceLandmarks);
            if (!n || !fields.finish()) return;
            stopped_ = false;
            count_ = Declared{*n, line.number};
            out_.points.resize(static_cast<size_t>(*n));
            lines_.assign(static_cast<size_t>(*n), 0);
            return;
        }
        if (line.tag == 'n')
            return errors_.add(line.number, "the n line is given twice (first on line " + std::to_string(count_.line) + ")");
        if (line.tag != 'l')
            return errors_.add(line.number, "unknown line type '" + std::string(1, line.tag) +
                                                "' (a surface landmark file has #, n and l lines)");
        const auto index = fields.integer("landmark index", 0, count_.value - 1);
        if (!index) return;
        const std::string what = "landmark " + std::to_string(*index);
        int& first = lines_[static_cast<size_t>(*index)];
        if (first)
            return errors_.add(line.number, what + " is given twice (first on line " + std::to_string(first) + ")");
        first = line.number;  // a line with a wrong value is reported as such, not as missing
        const auto surface = fields.integer("surface ID", 0, static_cast<int>(model_.features.size()) - 1);
        if (!surface) return;
        const auto u = fields.number(what + " U");
        const auto v = u ? fields.number(what + " V") : std::nullopt;
        if (!v || !fields.finish()) return;
        const Surface<double>& s = model_.features[static_cast<size_t>(*surface)].surface;
        if (*u < s.uStart() || *u > s.uEnd() || *v < s.vStart() || *v > s.vEnd())
            return errors_.add(line.number, what + " at (" + formatNumber(*u) + ", " + formatNumber(*v) +
                                                ") is outside surface " + std::to_string(*surface) + "'s domain [" +
                                                formatNumber(s.uStart()) + ", " + formatNumber(s.uEnd()) + "] x [" +
                                                formatNumber(s.vStart()) + ", " + formatNumber(s.vEnd()) + "]");
        out_.points[static_cast<size_t>(*index)] = {*surface, *u, *v};
    }

    ErrorList errors_;
    const SurfaceModel& model_;
    SurfaceLandmarks out_;
    Declared count_;
    std::vector<int> lines_;  // per landmark: its l line
    bool stopped_ = false;
};

}  // namespace

Result<SurfaceLandmarks> parseSurfaceLandmarks(std::string_view text, const std::string& fileName,
                                               const SurfaceModel& model) {
    return SurfaceLandmarkReader(fileName, model).read(text);
}

Result<SurfaceLandmarks> readSurfaceLandmarks(const std::string& path, const SurfaceModel& model) {
    auto text = readTextFile(path);
    if (!text) return text.error();
    return parseSurfaceLandmarks(*text, path, model);
}

std::string formatSurfaceLandmarks(const SurfaceLandmarks& landmarks) {
    std::string out = commentLines(landmarks.comments);
    out += "n " + std::to_string(landmarks.points.size()) + "\n";
    for (size_t i = 0; i < landmarks.points.size(); ++i) {
        const SurfacePoint& p = landmarks.points[i];
        out += "l " + std::to_string(i) + " " + std::to_string(p.surface) + " " + formatNumber(p.u) + " " +
               formatNumber(p.v) + "\n";
    }
    return out;
}

Status writeSurfaceLandmarks(const std::string& path, const SurfaceLandmarks& landmarks) {
    return writeFileAtomically(path, formatSurfaceLandmarks(landmarks));
}

}  // namespace mf
