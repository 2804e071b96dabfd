#include "core/mesh/scan_displacements.h"

#include "core/util/atomic_file.h"
#include "core/util/text_reader.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace mf {
namespace {

using namespace text;

class ScanDisplacementReader {
public:
    explicit ScanDisplacementReader(const std::string& fileName) : errors_(fileName) {}

    Result<ScanDisplacements> read(std::string_view text) {
        scanLines(
            text, [this](const TextLine& line) { readLine(line); },
            [this](int, std::string_view comment) {
                if (!header_.given()) out_.comments.emplace_back(comment);
            });
        if (!stopped_ && !header_.given())
            errors_.add(0, "no 'n VERTICES UNITS' line: this is not a scan displacement file");
        if (!stopped_ && header_.given() && static_cast<int>(out_.shapes.size()) + refused_ != header_.value)
            errors_.add(header_.line,
                        "the header declares " + std::to_string(header_.value) + " shapes, but the file has " +
                            std::to_string(out_.shapes.size() + static_cast<size_t>(refused_)) + " e lines");
        if (!errors_.empty()) return errors_.error();
        return std::move(out_);
    }

private:
    void readLine(const TextLine& line) {
        if (stopped_) return;
        Fields fields(line, errors_);
        if (!header_.given()) {
            stopped_ = true;
            if (line.tag != 'n')
                return errors_.add(line.number, "the first line that is not a comment must be 'n VERTICES UNITS'");
            const auto vertices = fields.count("the vertex count", kMaxScanVertices);
            const auto units = vertices ? fields.count("the shape count", kMaxScanShapes) : std::nullopt;
            if (!units || !fields.finish()) return;
            if (static_cast<size_t>(*vertices) * static_cast<size_t>(*units) > kMaxScanDisplacements)
                return errors_.add(line.number, std::to_string(*units) + " shapes of " + std::to_string(*vertices) +
                                                    " vertices are over the reader's limit of " +
                                                    std::to_string(kMaxScanDisplacements) + " displacements");
            stopped_ = false;
            header_ = Declared{*units, line.number};
            out_.vertexCount = *vertices;
            return;
        }
        switch (line.tag) {
            case 'n':
                return errors_.add(line.number,
                                   "the n line is given twice (first on line " + std::to_string(header_.line) + ")");
            case 'r':
                return readRange(line, fields);
            case 'e':
                return readShape(line, fields);
            case 'v':
                return readDisplacement(line, fields);
            default:
                return errors_.add(line.number, "unknown line type '" + std::string(1, line.tag) +
                                                    "' (a scan displacement file has #, n, r, e and v lines)");
        }
    }

    void readRange(const TextLine& line, Fields& fields) {
        if (shapeLines_ > 0) return errors_.add(line.number, "r lines must come before the first e line");
        const auto first = fields.integer("the range's first vertex", 0, out_.vertexCount - 1);
        const auto last =
            first ? fields.integer("the range's last vertex", *first, out_.vertexCount - 1) : std::nullopt;
        if (!last || !fields.finish()) return;
        if (!out_.covered.empty() && *first <= out_.covered.back().second + 1)
            return errors_.add(line.number, "range " + std::to_string(*first) + ".." + std::to_string(*last) +
                                                " must start at vertex " +
                                                std::to_string(out_.covered.back().second + 2) +
                                                " or later (ranges ascend, apart)");
        out_.covered.emplace_back(*first, *last);
    }

    void readShape(const TextLine& line, Fields& fields) {
        current_ = nullptr;
        ++shapeLines_;
        const std::string name = fields.rest();
        std::string problem;
        if (!isName(name))
            problem = "shape name '" + name + "' must be 1 to 64 of A-Z a-z 0-9 _ . -";
        else if (const auto [it, added] = names_.emplace(name, line.number); !added)
            problem = "shape '" + name + "' is given twice (first on line " + std::to_string(it->second) + ")";
        else if (static_cast<int>(out_.shapes.size()) >= header_.value)
            problem = "shape '" + name + "' is one more than the header's " + std::to_string(header_.value);
        if (!problem.empty()) {
            ++refused_;  // its v lines are checked, not kept
            return errors_.add(line.number, problem);
        }
        out_.shapes.push_back({name, std::vector<glm::ivec3>(static_cast<size_t>(out_.vertexCount), glm::ivec3(0))});
        current_ = &out_.shapes.back();
        firstLine_.assign(static_cast<size_t>(out_.vertexCount), 0);
    }

    void readDisplacement(const TextLine& line, Fields& fields) {
        if (shapeLines_ == 0) return errors_.add(line.number, "a v line must follow the e line of its shape");
        const auto vertex = fields.integer("vertex", 0, out_.vertexCount - 1);
        if (!vertex) return;
        glm::ivec3 steps(0);
        static constexpr const char* kNames[] = {" DX", " DY", " DZ"};
        for (int k = 0; k < 3; ++k) {
            const auto v =
                fields.integer("vertex " + std::to_string(*vertex) + kNames[k], -kMaxScanSteps, kMaxScanSteps);
            if (!v) return;
            steps[k] = *v;
        }
        if (!fields.finish()) return;
        if (!out_.covers(*vertex))
            return errors_.add(line.number,
                               "vertex " + std::to_string(*vertex) + " is not in a covered range (r lines)");
        if (!current_) return;
        int& first = firstLine_[static_cast<size_t>(*vertex)];
        if (first)
            return errors_.add(line.number, "shape '" + current_->name + "': vertex " + std::to_string(*vertex) +
                                                " is given twice (first on line " + std::to_string(first) + ")");
        first = line.number;
        current_->steps[static_cast<size_t>(*vertex)] = steps;
    }

    ErrorList errors_;
    ScanDisplacements out_;
    Declared header_;
    int shapeLines_ = 0, refused_ = 0;
    ScanShape* current_ = nullptr;
    std::map<std::string, int> names_;
    std::vector<int> firstLine_;
    bool stopped_ = false;
};

}  // namespace

bool ScanDisplacements::covers(int vertex) const {
    const auto it = std::upper_bound(covered.begin(), covered.end(), vertex,
                                     [](int v, const std::pair<int, int>& r) { return v < r.first; });
    return it != covered.begin() && vertex <= std::prev(it)->second;
}

std::vector<glm::dvec3> ScanDisplacements::displacements(size_t shape) const {
    std::vector<glm::dvec3> out;
    out.reserve(shapes[shape].steps.size());
    for (const glm::ivec3& s : shapes[shape].steps) out.push_back(glm::dvec3(s) / kScanDisplacementSteps);
    return out;
}

std::vector<std::pair<int, int>> vertexRanges(std::span<const int> sortedVertices) {
    std::vector<std::pair<int, int>> ranges;
    for (int v : sortedVertices) {
        if (!ranges.empty() && v == ranges.back().second + 1)
            ranges.back().second = v;
        else
            ranges.emplace_back(v, v);
    }
    return ranges;
}

Result<ScanDisplacements> scanDisplacementsFrom(std::span<const glm::dvec3> neutral,
                                                std::span<const ExpressedScan> expressed,
                                                std::vector<std::pair<int, int>> covered) {
    ScanDisplacements out;
    out.vertexCount = static_cast<int>(neutral.size());
    out.covered = std::move(covered);
    for (const ExpressedScan& e : expressed) {
        if (e.vertices.size() != neutral.size())
            return Error{"shape " + e.name + " has " + std::to_string(e.vertices.size()) +
                         " vertices, the neutral scan " + std::to_string(neutral.size())};
        ScanShape shape{e.name, std::vector<glm::ivec3>(neutral.size(), glm::ivec3(0))};
        for (const auto& [first, last] : out.covered)
            for (int v = first; v <= last; ++v) {
                const glm::dvec3 steps =
                    glm::dvec3(e.vertices[static_cast<size_t>(v)] - neutral[static_cast<size_t>(v)]) *
                    kScanDisplacementSteps;
                for (int k = 0; k < 3; ++k) {
                    if (!(std::abs(steps[k]) <= kMaxScanSteps))
                        return Error{"shape " + e.name + ": vertex " + std::to_string(v) +
                                     " moves too far (or not finite)"};
                    shape.steps[static_cast<size_t>(v)][k] = static_cast<int>(std::lround(steps[k]));
                }
            }
        out.shapes.push_back(std::move(shape));
    }
    return out;
}

Result<ScanDisplacements> parseScanDisplacements(std::string_view text, const std::string& fileName) {
    return ScanDisplacementReader(fileName).read(text);
}

Result<ScanDisplacements> readScanDisplacements(const std::string& path) {
    auto text = readTextFile(path);
    if (!text) return text.error();
    return parseScanDisplacements(*text, path);
}

std::string formatScanDisplacements(const ScanDisplacements& d) {
    std::string out = commentLines(d.comments);
    out += "n " + std::to_string(d.vertexCount) + " " + std::to_string(d.shapes.size()) + "\n";
    for (const auto& [first, last] : d.covered) out += "r " + std::to_string(first) + " " + std::to_string(last) + "\n";
    for (const ScanShape& shape : d.shapes) {
        out += "e " + shape.name + "\n";
        for (size_t v = 0; v < shape.steps.size(); ++v) {
            const glm::ivec3 s = shape.steps[v];
            if (s == glm::ivec3(0)) continue;
            out.append("v ").append(std::to_string(v));
            for (int k = 0; k < 3; ++k) out.append(" ").append(std::to_string(s[k]));
            out += '\n';
        }
    }
    return out;
}

Status writeScanDisplacements(const std::string& path, const ScanDisplacements& displacements) {
    return writeFileAtomically(path, formatScanDisplacements(displacements));
}

}  // namespace mf
