#include "core/io/zsm.h"

#include "core/io/model_text.h"
#include "core/util/atomic_file.h"

#include <limits>

namespace mf {
namespace {

using namespace modeltext;
using namespace text;

constexpr int kNumbersPerPoint = 4;  // the `d ID 4` line: X Y Z W

constexpr ModelFormat kZsm{
    'f', "f NUM DESCRIPTION", "the number of surfaces", "ZSM", "surface model", 's', "rcdo*|>-^", "surface"};

// Everything read about one surface after its definition line, before it is checked.
struct SurfaceDraft {
    Declared rows, cols, dimension, order, uKnotCount, vKnotCount;
    std::vector<Entry> controlPoints, uKnots, vKnots;
};

class ZsmReader {
public:
    explicit ZsmReader(const std::string& fileName) : errors_(fileName) {}

    Result<SurfaceModel> read(std::string_view text) {
        const Declared header = readModelLines(
            text, kZsm, errors_, model_.comments, definitions_,
            [this](Fields& fields) -> std::optional<int> {
                const auto n = fields.count("the surface count", kMaxFeatures);
                if (!n) return std::nullopt;
                model_.countDescription = fields.rest();
                drafts_.resize(static_cast<size_t>(*n));
                return n;
            },
            [this](const TextLine& line, Fields& fields, int id) { readLine(line, fields, id); });
        if (header.given()) {
            reportMissingFeatures(definitions_, kZsm, header, errors_);
            for (size_t id = 0; id < drafts_.size(); ++id)
                if (definitions_[id].line) buildSurface(static_cast<int>(id), drafts_[id]);
        }
        if (!errors_.empty()) return errors_.error();
        return std::move(model_);
    }

private:
    void readLine(const TextLine& line, Fields& fields, int id) {
        SurfaceDraft& surface = drafts_[static_cast<size_t>(id)];
        const std::string owner = ownerName(kZsm, id);
        constexpr int kMaxKnots = kMaxNetSide + kMaxOrder;
        switch (line.tag) {
            case 'r':
                return readCount(line, fields, owner + " row count", kMaxNetSide, surface.rows);
            case 'c':
                return readCount(line, fields, owner + " column count", kMaxNetSide, surface.cols);
            case '|':
                return readCount(line, fields, owner + " u knot count", kMaxKnots, surface.uKnotCount);
            case '-':
                return readCount(line, fields, owner + " v knot count", kMaxKnots, surface.vKnotCount);
            case 'd': {
                const auto n = fields.integer(owner + " dimension", 0, std::numeric_limits<int>::max());
                if (!n || !fields.finish()) return;
                if (*n != kNumbersPerPoint)
                    return errors_.add(line.number, owner + " dimension is " + std::to_string(*n) +
                                                        ": ZSM control points have 4 numbers (X Y Z W)");
                return declare(surface.dimension, *n, line.number, owner + " dimension", errors_);
            }
            case 'o': {
                const auto n = fields.integer(owner + " order", 0, std::numeric_limits<int>::max());
                if (!n || !fields.finish()) return;
                if (!orderIsSupported(*n))
                    return errors_.add(line.number,
                                       owner + " has order " + std::to_string(*n) + "; " + supportedOrders());
                return declare(surface.order, *n, line.number, owner + " order", errors_);
            }
            case '*':
                return readControlPoint(line, fields, owner, surface);
            case '>':
                return readKnot(line, fields, owner + " u knot", kMaxKnots, surface.uKnots);
            case '^':
                return readKnot(line, fields, owner + " v knot", kMaxKnots, surface.vKnots);
        }
    }

    void readCount(const TextLine& line, Fields& fields, const std::string& what, int max, Declared& d) {
        const auto n = fields.count(what, max);
        if (n && fields.finish()) declare(d, *n, line.number, what, errors_);
    }

    void readControlPoint(const TextLine& line, Fields& fields, const std::string& owner, SurfaceDraft& surface) {
        const auto row = fields.integer(owner + " control point row", 0, kMaxNetSide - 1);
        const auto col = row ? fields.integer(owner + " control point column", 0, kMaxNetSide - 1) : std::nullopt;
        if (!col) return;
        const std::string what = owner + " control point (" + std::to_string(*row) + "," + std::to_string(*col) + ")";
        std::array<double, 4> value{};
        static constexpr const char* names[] = {" X", " Y", " Z", " weight"};
        for (int k = 0; k < 4; ++k) {
            const auto v = fields.number(what + names[k]);
            if (!v) return;
            value[static_cast<size_t>(k)] = *v;
        }
        if (!fields.finish() || !positiveWeight(value[3], line.number, what, errors_)) return;
        surface.controlPoints.push_back(Entry{line.number, *row, *col, value});
    }

    // Reports a setting line that the surface lacks; true when it is there.
    bool require(const Declared& d, int id, const char* tag, const char* meaning) {
        if (d.given()) return true;
        errors_.add(definitions_[static_cast<size_t>(id)].line, "surface " + std::to_string(id) + " has no '" + tag +
                                                                    " " + std::to_string(id) + " NUM' line (its " +
                                                                    meaning + ")");
        return false;
    }

    void buildSurface(int id, SurfaceDraft& draft) {
        const std::string owner = ownerName(kZsm, id);
        bool complete = require(draft.rows, id, "r", "row count");
        complete &= require(draft.cols, id, "c", "column count");
        complete &= require(draft.dimension, id, "d", "dimension, 4");
        complete &= require(draft.order, id, "o", "order");
        complete &= require(draft.uKnotCount, id, "|", "u knot count");
        complete &= require(draft.vKnotCount, id, "-", "v knot count");
        if (!complete) return;
        const int rows = draft.rows.value, cols = draft.cols.value;
        const auto points = placeEntries(std::move(draft.controlPoints), rows, cols, draft.rows.line,
                                         {owner, "control point", true}, errors_);
        const auto uKnots = placeEntries(std::move(draft.uKnots), draft.uKnotCount.value, 1, draft.uKnotCount.line,
                                         {owner, "u knot", false}, errors_);
        const auto vKnots = placeEntries(std::move(draft.vKnots), draft.vKnotCount.value, 1, draft.vKnotCount.line,
                                         {owner, "v knot", false}, errors_);
        if (!points || !uKnots || !vKnots) return;

        SurfaceFeature feature{
            static_cast<SurfaceFeatureID>(id), std::move(definitions_[static_cast<size_t>(id)].description), {}};
        Surface<double>& s = feature.surface;
        s.degreeU = s.degreeV = draft.order.value - 1;
        s.rows = rows;
        s.cols = cols;
        for (const auto& k : *uKnots) s.knotsU.push_back(k[0]);
        for (const auto& k : *vKnots) s.knotsV.push_back(k[0]);
        for (const auto& p : *points) s.controlPoints.push_back(homogeneous(Vec3<double>(p[0], p[1], p[2]), p[3]));
        bool valid = true;
        if (Status k = validateKnots<double>(s.knotsU, s.degreeU, rows); !k)
            valid = false, errors_.add(draft.uKnotCount.line, owner + " u knots: " + k.message());
        if (Status k = validateKnots<double>(s.knotsV, s.degreeV, cols); !k)
            valid = false, errors_.add(draft.vKnotCount.line, owner + " v knots: " + k.message());
        if (!valid) return;
        if (Status c = validateSurface(s); !c) return errors_.add(draft.rows.line, owner + ": " + c.message());
        model_.features.push_back(std::move(feature));
    }

    ErrorList errors_;
    SurfaceModel model_;
    std::vector<Definition> definitions_;
    std::vector<SurfaceDraft> drafts_;
};

}  // namespace

Result<SurfaceModel> parseZsm(std::string_view text, const std::string& fileName) {
    return ZsmReader(fileName).read(text);
}

Result<SurfaceModel> readZsm(const std::string& path) {
    auto text = readTextFile(path, kMaxModelFileBytes);
    if (!text) return text.error();
    return parseZsm(*text, path);
}

namespace {

void appendKnots(std::string& out, char tag, const std::string& id, const std::vector<double>& knots) {
    for (size_t i = 0; i < knots.size(); ++i)
        out += std::string(1, tag) + " " + id + " " + std::to_string(i) + " " + formatNumber(knots[i]) + "\n";
}

}  // namespace

Result<std::string> formatZsm(const SurfaceModel& model) {
    if (Status s = validateSurfaceModel(model); !s) return Error{"invalid surface model: " + s.message()};
    if (model.features.empty() || model.features.size() > static_cast<size_t>(kMaxFeatures))
        return Error{"a ZSM model holds 1 to " + std::to_string(kMaxFeatures) + " surfaces, not " +
                     std::to_string(model.features.size())};
    std::string out = commentLines(model.comments);
    out += "f " + std::to_string(model.features.size());
    if (!model.countDescription.empty()) out.append(" ").append(model.countDescription);
    out += "\n";
    for (const SurfaceFeature& feature : model.features) {
        const Surface<double>& s = feature.surface;
        const std::string id = std::to_string(feature.id);
        if (s.degreeU != s.degreeV)
            return Error{"surface " + id + " has degrees " + std::to_string(s.degreeU) + " (u) and " +
                         std::to_string(s.degreeV) + " (v): a ZSM file stores one order per surface"};
        if (s.rows > kMaxNetSide || s.cols > kMaxNetSide)
            return Error{"surface " + id + " has a " + std::to_string(s.rows) + " x " + std::to_string(s.cols) +
                         " net, over the reader's limit of " + std::to_string(kMaxNetSide) + " per side"};
        out += "s " + id;
        if (!feature.description.empty()) out.append(" ").append(feature.description);
        out += "\n";
        out += "r " + id + " " + std::to_string(s.rows) + "\n";
        out += "c " + id + " " + std::to_string(s.cols) + "\n";
        out += "d " + id + " " + std::to_string(kNumbersPerPoint) + "\n";
        out += "o " + id + " " + std::to_string(s.degreeU + 1) + "\n";
        for (int i = 0; i < s.rows; ++i)
            for (int j = 0; j < s.cols; ++j) {
                const Vec4<double>& pw = s.at(i, j);
                const Vec3<double> p = cartesian(pw);
                out += "* " + id + " " + std::to_string(i) + " " + std::to_string(j) + " " + formatNumber(p.x) + " " +
                       formatNumber(p.y) + " " + formatNumber(p.z) + " " + formatNumber(pw.w) + "\n";
            }
        out += "| " + id + " " + std::to_string(s.knotsU.size()) + "\n";
        appendKnots(out, '>', id, s.knotsU);
        out += "- " + id + " " + std::to_string(s.knotsV.size()) + "\n";
        appendKnots(out, '^', id, s.knotsV);
    }
    return out;
}

Status writeZsm(const std::string& path, const SurfaceModel& model) {
    auto text = formatZsm(model);
    if (!text) return Error{path + ": nothing written: " + text.error().message};
    return writeFileAtomically(path, *text);
}

}  // namespace mf
