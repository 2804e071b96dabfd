#include "core/io/expression_file.h"

#include "core/util/atomic_file.h"
#include "core/io/model_text.h"
#include "core/util/format.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace mf {
namespace {

using namespace modeltext;
using namespace text;


class ExpressionReader {
public:
    ExpressionReader(const std::string& fileName, const SurfaceModel& model) : errors_(fileName), model_(model) {
        for (const SurfaceFeature& f : model.features) {
            offsets_.push_back(points_);
            points_ += static_cast<size_t>(f.surface.rows) * static_cast<size_t>(f.surface.cols);
        }
    }

    Result<ExpressionSet> read(std::string_view text) {
        scanLines(
            text, [this](const TextLine& line) { readLine(line); },
            [this](int, std::string_view comment) {
                if (!header_.given()) set_.comments.emplace_back(comment);
            });
        if (!stopped_ && !header_.given()) errors_.add(0, "no 'h UNITS SURFACES' line: this is not an expression file");
        if (!stopped_ && header_.given() && units_ != header_.value)
            errors_.add(header_.line, "the header declares " + std::to_string(header_.value) +
                                          " expression units, but the file has " + std::to_string(units_) + " e lines");
        if (!errors_.empty()) return errors_.error();
        return std::move(set_);
    }

private:
    void readLine(const TextLine& line) {
        if (stopped_) return;
        Fields fields(line, errors_);
        if (!header_.given()) return readHeader(line, fields);
        switch (line.tag) {
            case 'h':
                return errors_.add(line.number,
                                   "the h line is given twice (first on line " + std::to_string(header_.line) + ")");
            case 'e':
                return readUnit(line, fields);
            case 'd':
                return readDelta(line, fields);
            default:
                return errors_.add(line.number, "unknown line type '" + std::string(1, line.tag) +
                                                    "' (an expression file has #, h, e and d lines)");
        }
    }

    void readHeader(const TextLine& line, Fields& fields) {
        stopped_ = true;  // unless the header is right: nothing after a wrong one can be read
        if (line.tag != 'h')
            return errors_.add(line.number,
                               "the first line that is not a comment must be 'h UNITS SURFACES' (the "
                               "number of expression units and of the model's surfaces)");
        const auto units = fields.count("the unit count", kMaxExpressionUnits);
        const auto surfaces = units ? fields.count("the surface count", kMaxFeatures) : std::nullopt;
        if (!surfaces || !fields.finish()) return;
        if (static_cast<size_t>(*surfaces) != model_.features.size())
            return errors_.add(line.number, "the deltas are for a model of " + std::to_string(*surfaces) +
                                                " surfaces; the model has " + std::to_string(model_.features.size()));
        if (static_cast<size_t>(*units) * points_ > kMaxExpressionDeltas)
            return errors_.add(line.number, std::to_string(*units) + " units of the model's " +
                                                std::to_string(points_) +
                                                " control points are over the reader's limit of " +
                                                std::to_string(kMaxExpressionDeltas) + " deltas");
        stopped_ = false;
        header_ = Declared{*units, line.number};
        firstLine_.assign(points_, 0);
    }

    void readUnit(const TextLine& line, Fields& fields) {
        current_ = nullptr;  // the d lines that follow a refused e line are checked, not kept
        ++units_;
        const std::string name = fields.rest();
        if (!isName(name)) return errors_.add(line.number, "expression name '" + name + "' " + kNameRule);
        if (const auto [it, added] = names_.emplace(name, line.number); !added)
            return errors_.add(line.number, "expression '" + name + "' is given twice (first on line " +
                                                std::to_string(it->second) + ")");
        if (units_ > header_.value)
            return errors_.add(line.number, "expression '" + name + "' is unit " + std::to_string(units_) +
                                                ", more than the header's " + std::to_string(header_.value));
        ExpressionUnit unit{name, {}};
        for (const SurfaceFeature& f : model_.features)
            unit.surfaceDeltas.emplace_back(static_cast<size_t>(f.surface.rows) * static_cast<size_t>(f.surface.cols),
                                            glm::dvec4(0));
        set_.units.push_back(std::move(unit));
        current_ = &set_.units.back();
        std::fill(firstLine_.begin(), firstLine_.end(), 0);
    }

    void readDelta(const TextLine& line, Fields& fields) {
        if (units_ == 0) return errors_.add(line.number, "a d line must follow the e line of its expression unit");
        const auto id = fields.integer("surface ID", 0, static_cast<int>(model_.features.size()) - 1);
        if (!id) return;
        const Surface<double>& s = model_.features[static_cast<size_t>(*id)].surface;
        const std::string owner = "surface " + std::to_string(*id) + " control point";
        const auto row = fields.integer(owner + " row", 0, s.rows - 1);
        const auto col = row ? fields.integer(owner + " column", 0, s.cols - 1) : std::nullopt;
        if (!col) return;
        const std::string what = owner + " (" + std::to_string(*row) + "," + std::to_string(*col) + ")";
        glm::dvec4 delta(0);
        static constexpr const char* kNames[] = {" DX", " DY", " DZ", " DW"};
        for (int k = 0; k < 4; ++k) {
            if (k == 3 && !fields.more()) break;
            const auto v = fields.number(what + kNames[k]);
            if (!v) return;
            delta[k] = *v;
        }
        if (!fields.finish() || !current_) return;
        const size_t index = offsets_[static_cast<size_t>(*id)] +
                             static_cast<size_t>(*row) * static_cast<size_t>(s.cols) + static_cast<size_t>(*col);
        if (firstLine_[index])
            return errors_.add(line.number, "expression '" + current_->name + "': " + what +
                                                " is given twice (first on line " + std::to_string(firstLine_[index]) +
                                                ")");
        firstLine_[index] = line.number;
        current_->surfaceDeltas[static_cast<size_t>(*id)][index - offsets_[static_cast<size_t>(*id)]] = delta;
    }

    ErrorList errors_;
    const SurfaceModel& model_;
    std::vector<size_t> offsets_;  // first stored index of each surface's net
    size_t points_ = 0;
    ExpressionSet set_;
    Declared header_;
    int units_ = 0;                      // e lines read
    ExpressionUnit* current_ = nullptr;  // the unit the d lines belong to
    std::map<std::string, int> names_;   // name -> its e line
    std::vector<int> firstLine_;         // per stored index: the current unit's d line for it
    bool stopped_ = false;
};

}  // namespace

Status validateExpressionSet(const ExpressionSet& set, const SurfaceModel& model) {
    if (set.units.empty() || set.units.size() > static_cast<size_t>(kMaxExpressionUnits))
        return Error{"an expression set holds 1 to " + std::to_string(kMaxExpressionUnits) + " units, not " +
                     std::to_string(set.units.size())};
    for (const std::string& c : set.comments)
        if (c.find_first_of("\r\n") != std::string::npos) return Error{"a comment spans more than one line"};
    std::set<std::string> names;
    for (const ExpressionUnit& unit : set.units) {
        if (!isName(unit.name)) return Error{"expression name '" + unit.name + "' " + kNameRule};
        if (!names.insert(unit.name).second) return Error{"expression '" + unit.name + "' is given twice"};
        if (unit.surfaceDeltas.size() != model.features.size())
            return Error{"expression '" + unit.name + "' has " + std::to_string(unit.surfaceDeltas.size()) +
                         " delta nets for " + std::to_string(model.features.size()) + " surfaces"};
        for (size_t s = 0; s < model.features.size(); ++s) {
            const DeltaNet& net = unit.surfaceDeltas[s];
            const Surface<double>& surface = model.features[s].surface;
            if (net.size() != static_cast<size_t>(surface.rows) * static_cast<size_t>(surface.cols))
                return Error{"expression '" + unit.name + "' has " + std::to_string(net.size()) +
                             " deltas for surface " + std::to_string(s) + "'s " + std::to_string(surface.rows) + " x " +
                             std::to_string(surface.cols) + " control points"};
            for (const glm::dvec4& d : net)
                if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) || !std::isfinite(d.w))
                    return Error{"expression '" + unit.name + "' has a non-finite delta on surface " +
                                 std::to_string(s)};
        }
    }
    return {};
}

Result<ExpressionSet> parseExpressions(std::string_view text, const std::string& fileName, const SurfaceModel& model) {
    return ExpressionReader(fileName, model).read(text);
}

Result<ExpressionSet> readExpressions(const std::string& path, const SurfaceModel& model) {
    auto text = readTextFile(path);
    if (!text) return text.error();
    return parseExpressions(*text, path, model);
}

Result<std::string> formatExpressions(const ExpressionSet& set, const SurfaceModel& model) {
    if (Status s = validateExpressionSet(set, model); !s) return Error{"invalid expression set: " + s.message()};
    std::string out = commentLines(set.comments);
    out += "h " + std::to_string(set.units.size()) + " " + std::to_string(model.features.size()) + "\n";
    for (const ExpressionUnit& unit : set.units) {
        out += "e " + unit.name + "\n";
        for (size_t s = 0; s < model.features.size(); ++s) {
            const int cols = model.features[s].surface.cols;
            const DeltaNet& net = unit.surfaceDeltas[s];
            for (size_t k = 0; k < net.size(); ++k) {
                const glm::dvec4& d = net[k];
                if (d == glm::dvec4(0)) continue;
                out.append("d ")
                    .append(std::to_string(s))
                    .append(" ")
                    .append(std::to_string(k / static_cast<size_t>(cols)));
                out.append(" ").append(std::to_string(k % static_cast<size_t>(cols)));
                for (int c = 0; c < 3; ++c) out.append(" ").append(formatNumber(d[c]));
                if (d.w != 0) out.append(" ").append(formatNumber(d.w));
                out += '\n';
            }
        }
    }
    return out;
}

Status writeExpressions(const std::string& path, const ExpressionSet& set, const SurfaceModel& model) {
    auto text = formatExpressions(set, model);
    if (!text) return Error{path + ": nothing written: " + text.error().message};
    return writeFileAtomically(path, *text);
}

}  // namespace mf
