#include "core/io/identity_file.h"

#include "core/io/expression_file.h"
#include "core/io/model_text.h"
#include "core/util/atomic_file.h"
#include "core/util/format.h"

#include <charconv>
#include <cmath>
#include <map>

namespace mf {
namespace {

using namespace text;

// The reader holds UNITS dense delta nets: their total size is bounded too (256 MiB of deltas).
constexpr size_t kMaxIdentityDeltas = size_t{1} << 23;

class IdentityReader {
public:
    IdentityReader(const std::string& fileName, const SurfaceModel& model) : errors_(fileName), model_(model) {
        for (const SurfaceFeature& f : model.features)
            points_ += static_cast<size_t>(f.surface.rows) * static_cast<size_t>(f.surface.cols);
    }

    Result<ExpressionSet> read(std::string_view text) {
        scanLines(
            text, [this](const TextLine& line) { readLine(line); },
            [this](int, std::string_view comment) {
                if (!header_.given()) set_.comments.emplace_back(comment);
            });
        if (!stopped_ && !header_.given())
            errors_.add(0, "no 'h UNITS SURFACES STEP' line: this is not an identity file");
        if (!stopped_ && header_.given() && units_ != header_.value)
            errors_.add(header_.line, "the header declares " + std::to_string(header_.value) + " units, but the file has " +
                                          std::to_string(units_) + " e lines");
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
            case 's':
                return readSurface(line, fields);
            default:
                return errors_.add(line.number, "unknown line type '" + std::string(1, line.tag) +
                                                    "' (an identity file has #, h, e and s lines)");
        }
    }

    void readHeader(const TextLine& line, Fields& fields) {
        stopped_ = true;  // unless the header is right: nothing after a wrong one can be read
        if (line.tag != 'h')
            return errors_.add(line.number,
                               "the first line that is not a comment must be 'h UNITS SURFACES STEP' (the number of "
                               "units, of the model's surfaces, and the quantum in cm)");
        const auto units = fields.count("the unit count", kMaxIdentityUnits);
        const auto surfaces = units ? fields.count("the surface count", modeltext::kMaxFeatures) : std::nullopt;
        const auto step = surfaces ? fields.number("the step") : std::nullopt;
        if (!step || !fields.finish()) return;
        if (!(*step > 0 && *step <= kMaxIdentityStep))
            return errors_.add(line.number, "the step " + formatNumber(*step) + " is outside (0, " +
                                                formatNumber(kMaxIdentityStep) + "] cm");
        if (static_cast<size_t>(*surfaces) != model_.features.size())
            return errors_.add(line.number, "the deltas are for a model of " + std::to_string(*surfaces) +
                                                " surfaces; the model has " + std::to_string(model_.features.size()));
        if (static_cast<size_t>(*units) * points_ > kMaxIdentityDeltas)
            return errors_.add(line.number, std::to_string(*units) + " units of the model's " + std::to_string(points_) +
                                                " control points are over the reader's limit of " +
                                                std::to_string(kMaxIdentityDeltas) + " deltas");
        stopped_ = false;
        header_ = Declared{*units, line.number};
        step_ = *step;
    }

    void readUnit(const TextLine& line, Fields& fields) {
        current_ = nullptr;  // the s lines that follow a refused e line are checked, not kept
        ++units_;
        const std::string name = fields.rest();
        unitName_ = name;
        surfaceLines_.assign(model_.features.size(), 0);
        if (!isName(name)) return errors_.add(line.number, "unit name '" + name + "' " + kNameRule);
        if (const auto [it, added] = names_.emplace(name, line.number); !added)
            return errors_.add(line.number, "unit '" + name + "' is given twice (first on line " +
                                                std::to_string(it->second) + ")");
        if (units_ > header_.value)
            return errors_.add(line.number, "unit '" + name + "' is unit " + std::to_string(units_) +
                                                ", more than the header's " + std::to_string(header_.value));
        ExpressionUnit unit{name, {}};
        for (const SurfaceFeature& f : model_.features)
            unit.surfaceDeltas.emplace_back(static_cast<size_t>(f.surface.rows) * static_cast<size_t>(f.surface.cols),
                                            glm::dvec4(0));
        set_.units.push_back(std::move(unit));
        current_ = &set_.units.back();
    }

    void readSurface(const TextLine& line, Fields& fields) {
        if (units_ == 0) return errors_.add(line.number, "an s line must follow the e line of its unit");
        const auto id = fields.integer("surface ID", 0, static_cast<int>(model_.features.size()) - 1);
        if (!id) return;
        const std::string owner = "surface " + std::to_string(*id);
        const Surface<double>& s = model_.features[static_cast<size_t>(*id)].surface;
        const size_t wanted = 3 * static_cast<size_t>(s.rows) * static_cast<size_t>(s.cols);
        // The numbers are read here, not through Fields: a line holds thousands of them, and names
        // are only built for an error.
        std::string_view rest = line.fields;
        rest.remove_prefix(std::min(rest.size(), rest.find_first_not_of(" \t\f\v")));
        rest.remove_prefix(std::min(rest.size(), rest.find_first_of(" \t\f\v")));  // the surface id
        std::vector<long long> steps;
        steps.reserve(wanted);
        bool more = false;  // numbers beyond the net's
        while (true) {
            const size_t start = rest.find_first_not_of(" \t\f\v");
            if (start == std::string_view::npos) break;
            rest.remove_prefix(start);
            const size_t end = std::min(rest.size(), rest.find_first_of(" \t\f\v"));
            const std::string_view word = rest.substr(0, end);
            rest.remove_prefix(end);
            long long n = 0;
            const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), n);
            if (ptr != word.data() + word.size() || ec != std::errc())
                return errors_.add(line.number, owner + " delta " + std::to_string(steps.size()) + " '" +
                                                    std::string(word) + "' is not an integer");
            if (n < -kMaxIdentitySteps || n > kMaxIdentitySteps)
                return errors_.add(line.number, owner + " delta " + std::to_string(steps.size()) + " " +
                                                    std::string(word) + " is outside -" +
                                                    std::to_string(kMaxIdentitySteps) + ".." +
                                                    std::to_string(kMaxIdentitySteps) + " steps");
            if (steps.size() == wanted) {
                more = true;
                break;
            }
            steps.push_back(n);
        }
        if (steps.size() != wanted || more)
            return errors_.add(line.number, owner + " has " + (more ? "more than " : "") +
                                                std::to_string(steps.size()) + " numbers; its " + std::to_string(s.rows) +
                                                " x " + std::to_string(s.cols) + " net needs " + std::to_string(wanted) +
                                                " (DX DY DZ per control point)");
        int& first = surfaceLines_[static_cast<size_t>(*id)];
        if (first)
            return errors_.add(line.number, "unit '" + unitName_ + "': " + owner +
                                                " is given twice (first on line " + std::to_string(first) + ")");
        first = line.number;
        if (!current_) return;
        DeltaNet& net = current_->surfaceDeltas[static_cast<size_t>(*id)];
        for (size_t k = 0; k < net.size(); ++k)
            net[k] = glm::dvec4(steps[3 * k] * step_, steps[3 * k + 1] * step_, steps[3 * k + 2] * step_, 0.0);
    }

    ErrorList errors_;
    const SurfaceModel& model_;
    size_t points_ = 0;
    ExpressionSet set_;
    Declared header_;
    double step_ = 0;
    int units_ = 0;                      // e lines read
    ExpressionUnit* current_ = nullptr;  // the unit the s lines belong to
    std::map<std::string, int> names_;   // name -> its e line
    std::string unitName_;               // of the last e line
    std::vector<int> surfaceLines_;      // per surface: the current unit's s line for it
    bool stopped_ = false;
};

}  // namespace

Result<ExpressionSet> parseIdentities(std::string_view text, const std::string& fileName, const SurfaceModel& model) {
    return IdentityReader(fileName, model).read(text);
}

Result<ExpressionSet> readIdentities(const std::string& path, const SurfaceModel& model) {
    auto text = readTextFile(path);
    if (!text) return text.error();
    return parseIdentities(*text, path, model);
}

Result<std::string> formatIdentities(const ExpressionSet& set, const SurfaceModel& model, double step) {
    if (!(step > 0 && step <= kMaxIdentityStep))
        return Error{"the step " + formatNumber(step) + " is outside (0, " + formatNumber(kMaxIdentityStep) + "] cm"};
    if (set.units.size() > static_cast<size_t>(kMaxIdentityUnits))
        return Error{"an identity file holds at most " + std::to_string(kMaxIdentityUnits) + " units, not " +
                     std::to_string(set.units.size())};
    if (Status s = validateExpressionSet(set, model); !s) return Error{"invalid unit set: " + s.message()};
    std::string out = text::commentLines(set.comments);
    out += "h " + std::to_string(set.units.size()) + " " + std::to_string(model.features.size()) + " " +
           formatNumber(step) + "\n";
    std::vector<long long> steps;
    for (const ExpressionUnit& unit : set.units) {
        out += "e " + unit.name + "\n";
        for (size_t s = 0; s < unit.surfaceDeltas.size(); ++s) {
            steps.clear();
            bool moves = false;
            for (const glm::dvec4& d : unit.surfaceDeltas[s]) {
                if (d.w != 0) return Error{"unit '" + unit.name + "' changes a weight: identity files hold none"};
                for (int c = 0; c < 3; ++c) {
                    const double n = std::round(d[c] / step);
                    if (std::abs(n) > static_cast<double>(kMaxIdentitySteps))
                        return Error{"unit '" + unit.name + "' moves a control point of surface " + std::to_string(s) +
                                     " by " + formatNumber(d[c]) + " cm, over " + std::to_string(kMaxIdentitySteps) +
                                     " steps of " + formatNumber(step) + " cm"};
                    steps.push_back(static_cast<long long>(n));
                    moves = moves || n != 0;
                }
            }
            if (!moves) continue;
            out += "s " + std::to_string(s);
            for (long long n : steps) out.append(" ").append(std::to_string(n));
            out += '\n';
        }
    }
    return out;
}

Status writeIdentities(const std::string& path, const ExpressionSet& set, const SurfaceModel& model, double step) {
    auto text = formatIdentities(set, model, step);
    if (!text) return Error{path + ": nothing written: " + text.error().message};
    return writeFileAtomically(path, *text);
}

}  // namespace mf
