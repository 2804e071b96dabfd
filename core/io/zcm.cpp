#include "core/io/zcm.h"

#include "core/io/model_text.h"
#include "core/util/atomic_file.h"

#include <algorithm>

namespace mf {
namespace {

using namespace modeltext;
using namespace text;

constexpr ModelFormat kZcm{'h', "h NUM", "the number of curves", "ZCM", "curve model", 'f', "-=cu", "curve"};

// Everything read about one curve after its definition line, before it is checked.
struct CurveDraft {
    Declared controlPointCount, knotCount;
    std::vector<Entry> controlPoints, knots;
};

class ZcmReader {
public:
    explicit ZcmReader(const std::string& fileName) : errors_(fileName) {}

    Result<CurveModel> read(std::string_view text) {
        const Declared header = readModelLines(
            text, kZcm, errors_, model_.comments, definitions_,
            [this](Fields& fields) -> std::optional<int> {
                const auto n = fields.count("the curve count", kMaxFeatures);
                if (!n || !fields.finish()) return std::nullopt;
                drafts_.resize(static_cast<size_t>(*n));
                return n;
            },
            [this](const TextLine& line, Fields& fields, int id) { readLine(line, fields, id); });
        if (header.given()) {
            reportMissingFeatures(definitions_, kZcm, header, errors_);
            for (size_t id = 0; id < drafts_.size(); ++id)
                if (definitions_[id].line) buildCurve(static_cast<int>(id), drafts_[id]);
        }
        if (!errors_.empty()) return errors_.error();
        return std::move(model_);
    }

private:
    void readLine(const TextLine& line, Fields& fields, int id) {
        CurveDraft& curve = drafts_[static_cast<size_t>(id)];
        const std::string owner = ownerName(kZcm, id);
        switch (line.tag) {
            case '-':
            case '=': {
                const bool points = line.tag == '-';
                const std::string what = owner + (points ? " control point count" : " knot count");
                const auto n = fields.count(what, points ? kMaxCurveControlPoints : kMaxKnots);
                if (n && fields.finish())
                    declare(points ? curve.controlPointCount : curve.knotCount, *n, line.number, what, errors_);
                return;
            }
            case 'c':
                return readControlPoint(line, fields, owner, curve);
            case 'u':
                return readKnot(line, fields, owner + " knot", kMaxKnots, curve.knots);
        }
    }

    void readControlPoint(const TextLine& line, Fields& fields, const std::string& owner, CurveDraft& curve) {
        const auto index = fields.integer(owner + " control point index", 0, kMaxCurveControlPoints - 1);
        if (!index) return;
        const std::string what = owner + " control point " + std::to_string(*index);
        const auto x = fields.number(what + " X");
        const auto y = x ? fields.number(what + " Y") : std::nullopt;
        const auto z = y ? fields.number(what + " Z") : std::nullopt;
        if (!z) return;
        double w = 1;
        if (fields.more()) {
            const auto weight = fields.number(what + " weight");
            if (!weight || !fields.finish()) return;
            const auto positive = positiveWeight(*weight, line.number, what, errors_);
            if (!positive) return;
            w = *positive;
        }
        curve.controlPoints.push_back(Entry{line.number, *index, 0, {*x, *y, *z, w}});
    }

    void buildCurve(int id, CurveDraft& draft) {
        const std::string owner = ownerName(kZcm, id);
        const int line = definitions_[static_cast<size_t>(id)].line;
        if (!draft.controlPointCount.given())
            errors_.add(line, owner + " has no '- " + std::to_string(id) + " NUM' line (its control point count)");
        if (!draft.knotCount.given())
            errors_.add(line, owner + " has no '= " + std::to_string(id) + " NUM' line (its knot count)");
        if (!draft.controlPointCount.given() || !draft.knotCount.given()) return;
        const int n = draft.controlPointCount.value;
        const int order = draft.knotCount.value - n;
        if (!orderIsSupported(order))
            return errors_.add(draft.knotCount.line, owner + " has " + std::to_string(draft.knotCount.value) +
                                                         " knots for " + std::to_string(n) +
                                                         " control points, so order " + std::to_string(order) + "; " +
                                                         supportedOrders());
        const auto points = placeEntries(std::move(draft.controlPoints), n, 1, draft.controlPointCount.line,
                                         {owner, "control point", false}, errors_);
        const auto knots = placeEntries(std::move(draft.knots), draft.knotCount.value, 1, draft.knotCount.line,
                                        {owner, "knot", false}, errors_);
        if (!points || !knots) return;

        CurveFeature feature{
            static_cast<CurveFeatureID>(id), std::move(definitions_[static_cast<size_t>(id)].description), {}};
        Curve<double>& curve = feature.curve;
        curve.degree = order - 1;
        for (const auto& k : *knots) curve.knots.push_back(k[0]);
        for (const auto& p : *points) curve.controlPoints.push_back(homogeneous(Vec3<double>(p[0], p[1], p[2]), p[3]));
        if (Status s = validateKnots<double>(curve.knots, curve.degree, n); !s)
            return errors_.add(draft.knotCount.line, owner + " knots: " + s.message());
        if (Status s = validateControlPoints<double>(curve.controlPoints,
                                                     [](size_t i) { return "control point " + std::to_string(i); });
            !s)
            return errors_.add(draft.controlPointCount.line, owner + " " + s.message());
        model_.features.push_back(std::move(feature));
    }

    ErrorList errors_;
    CurveModel model_;
    std::vector<Definition> definitions_;
    std::vector<CurveDraft> drafts_;
};

}  // namespace

Result<CurveModel> parseZcm(std::string_view text, const std::string& fileName) {
    return ZcmReader(fileName).read(text);
}

Result<CurveModel> readZcm(const std::string& path) {
    auto text = readTextFile(path, kMaxModelFileBytes);
    if (!text) return text.error();
    return parseZcm(*text, path);
}

Result<std::string> formatZcm(const CurveModel& model) {
    if (Status s = validateCurveModel(model); !s) return Error{"invalid curve model: " + s.message()};
    if (model.features.empty() || model.features.size() > static_cast<size_t>(kMaxFeatures))
        return Error{"a ZCM model holds 1 to " + std::to_string(kMaxFeatures) + " curves, not " +
                     std::to_string(model.features.size())};
    std::string out = commentLines(model.comments);
    out += "h " + std::to_string(model.features.size()) + "\n";
    for (const CurveFeature& feature : model.features) {
        const Curve<double>& c = feature.curve;
        if (c.numControlPoints() > kMaxCurveControlPoints)
            return Error{"curve " + std::to_string(feature.id) + " has " + std::to_string(c.numControlPoints()) +
                         " control points, over the reader's limit of " + std::to_string(kMaxCurveControlPoints)};
        const std::string id = std::to_string(feature.id);
        const bool rational = std::any_of(c.controlPoints.begin(), c.controlPoints.end(),
                                          [](const Vec4<double>& p) { return p.w != 1.0; });
        out += "f " + id;
        if (!feature.description.empty()) out.append(" ").append(feature.description);
        out += "\n";
        out += "- " + id + " " + std::to_string(c.numControlPoints()) + "\n";
        out += "= " + id + " " + std::to_string(c.knots.size()) + "\n";
        for (size_t i = 0; i < c.controlPoints.size(); ++i) {
            const Vec4<double>& pw = c.controlPoints[i];
            const Vec3<double> p = cartesian(pw);
            out += "c " + id + " " + std::to_string(i) + " " + formatNumber(p.x) + " " + formatNumber(p.y) + " " +
                   formatNumber(p.z);
            if (rational) out.append(" ").append(formatNumber(pw.w));
            out += "\n";
        }
        for (size_t i = 0; i < c.knots.size(); ++i)
            out += "u " + id + " " + std::to_string(i) + " " + formatNumber(c.knots[i]) + "\n";
    }
    return out;
}

Status writeZcm(const std::string& path, const CurveModel& model) {
    auto text = formatZcm(model);
    if (!text) return Error{path + ": nothing written: " + text.error().message};
    return writeFileAtomically(path, *text);
}

}  // namespace mf
