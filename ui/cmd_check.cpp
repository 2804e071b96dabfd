// mimicface check: validates a ZCM curve model or ZSM surface model file.

#include "core/io/model_text.h"
#include "core/io/zcm.h"
#include "core/io/zsm.h"
#include "core/util/atomic_file.h"
#include "ui/cli/args.h"
#include "ui/commands.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace mf::cli {
namespace {

enum class Format { Zcm, Zsm, Unknown };

std::string lowerExtension(const std::string& path) {
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return {};
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

// By extension; otherwise by the header, the first line that is not a comment (h: ZCM, f: ZSM).
Format detectFormat(const std::string& path, const std::string& text) {
    const std::string ext = lowerExtension(path);
    if (ext == "zcm") return Format::Zcm;
    if (ext == "zsm") return Format::Zsm;
    Format format = Format::Unknown;
    bool decided = false;
    text::scanLines(
        text,
        [&](const text::TextLine& line) {
            if (!decided) format = line.tag == 'h' ? Format::Zcm : line.tag == 'f' ? Format::Zsm : Format::Unknown;
            decided = true;
        },
        [](int, std::string_view) {});
    return format;
}

// The document's enumerator name applies to models of its layout (34 curves, 21 surfaces) only.
std::string featureLabel(bool documentLayout, std::string_view name, const std::string& description) {
    std::string label;
    if (documentLayout) label.append(" ").append(name);
    label += " \"";
    label += description;
    label += "\"";
    return label;
}

bool isRational(const std::vector<Vec4<double>>& points) {
    return std::any_of(points.begin(), points.end(), [](const Vec4<double>& p) { return p.w != 1.0; });
}

void printSummary(const std::string& path, const CurveModel& model) {
    const size_t n = model.features.size();
    std::printf("%s: valid ZCM curve model, %zu curve%s\n", path.c_str(), n, n == 1 ? "" : "s");
    for (const CurveFeature& f : model.features) {
        const Curve<double>& c = f.curve;
        std::printf("curve %d%s: degree %d, %d control points, %zu knots, domain [%s, %s], %s\n", f.id,
                    featureLabel(n == kCurveFeatureCount, featureName(f.id), f.description).c_str(), c.degree,
                    c.numControlPoints(), c.knots.size(), formatNumber(c.domainStart()).c_str(),
                    formatNumber(c.domainEnd()).c_str(), isRational(c.controlPoints) ? "rational" : "polynomial");
    }
}

void printSummary(const std::string& path, const SurfaceModel& model) {
    const size_t n = model.features.size();
    std::printf("%s: valid ZSM surface model, %zu surface%s\n", path.c_str(), n, n == 1 ? "" : "s");
    for (const SurfaceFeature& f : model.features) {
        const Surface<double>& s = f.surface;
        std::printf("surface %d%s: degree %d x %d, %d x %d control points, %zu + %zu knots, %s\n", f.id,
                    featureLabel(n == kSurfaceFeatureCount, featureName(f.id), f.description).c_str(), s.degreeU,
                    s.degreeV, s.rows, s.cols, s.knotsU.size(), s.knotsV.size(),
                    isRational(s.controlPoints) ? "rational" : "polynomial");
    }
}

template <class Model>
int report(const std::string& path, Result<Model> model) {
    printSummary(path, take(std::move(model)));
    return 0;
}

}  // namespace

int runCheck(CommandArgs args) {
    std::string path;
    ArgParser parser("check",
                     "Validates a ZCM curve model or ZSM surface model file (the source document's Appendix A).\n"
                     "The format follows the extension (.zcm, .zsm), else the first line that is not a comment\n"
                     "(h: ZCM, f: ZSM). Prints one line per feature when the file is valid (exit 0), or every\n"
                     "error found as FILE:LINE: rule (exit 1).");
    parser.positional("FILE", "the .zcm or .zsm file", &path);
    if (auto exit = parser.parse(args)) return *exit;

    const std::string text = take(readTextFile(path, modeltext::kMaxModelFileBytes));
    switch (detectFormat(path, text)) {
        case Format::Zcm:
            return report(path, parseZcm(text, path));
        case Format::Zsm:
            return report(path, parseZsm(text, path));
        case Format::Unknown:
            break;
    }
    throw Failure(path + ": neither a ZCM file (first line 'h NUM') nor a ZSM file (first line 'f NUM ...')");
}

}  // namespace mf::cli
