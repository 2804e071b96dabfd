#include "core/io/model_text.h"

#include "core/util/format.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace mf::modeltext {

std::string supportedOrders() {
    return "orders 2 to " + std::to_string(kMaxOrder) + " (degree 1 to " + std::to_string(kMaxDegree) +
           ") are supported";
}

namespace {
std::string indexText(const EntryNames& names, long long row, long long col) {
    if (!names.grid) return std::to_string(row);
    std::string text = "(";  // appended piecewise: GCC 12 misreports `"(" + std::to_string(...)` (-Wrestrict)
    text.append(std::to_string(row)).append(",").append(std::to_string(col)).append(")");
    return text;
}
}  // namespace

std::optional<std::vector<std::array<double, 4>>> placeEntries(std::vector<Entry> entries, int rows, int cols,
                                                               int declaredLine, const EntryNames& names,
                                                               text::ErrorList& errors) {
    const std::string prefix = names.owner + " " + names.item + " ";
    bool ok = true;
    std::erase_if(entries, [&](const Entry& e) {
        if (e.row < rows && e.col < cols) return false;
        const std::string range = names.grid ? "the " + std::to_string(rows) + " x " + std::to_string(cols) + " net"
                                             : "0.." + std::to_string(rows - 1);
        errors.add(e.line, prefix + indexText(names, e.row, e.col) + " is outside " + range);
        ok = false;
        return true;
    });
    // Sorting by index (then line) puts duplicates side by side and shows the gaps; stable, so
    // the first occurrence is the one kept.
    std::stable_sort(entries.begin(), entries.end(),
                     [](const Entry& a, const Entry& b) { return a.row != b.row ? a.row < b.row : a.col < b.col; });
    const long long size = static_cast<long long>(rows) * cols;
    long long expected = 0, missing = 0, firstMissing = -1;
    for (size_t i = 0; i < entries.size(); ++i) {
        const Entry& e = entries[i];
        const long long index = static_cast<long long>(e.row) * cols + e.col;
        if (index < expected) {
            errors.add(e.line, prefix + indexText(names, e.row, e.col) + " is given twice (first on line " +
                                   std::to_string(entries[i - 1].line) + ")");
            ok = false;
            continue;
        }
        if (index > expected && firstMissing < 0) firstMissing = expected;
        missing += index - expected;
        expected = index + 1;
    }
    if (expected < size && firstMissing < 0) firstMissing = expected;
    missing += size - expected;
    if (missing > 0) {
        std::string message = prefix + indexText(names, firstMissing / cols, firstMissing % cols) + " is missing";
        if (missing > 1) message += " (" + std::to_string(missing) + " of " + std::to_string(size) + " are missing)";
        errors.add(declaredLine, message);
        ok = false;
    }
    if (!ok) return std::nullopt;
    std::vector<std::array<double, 4>> values;
    values.reserve(entries.size());  // == rows * cols here: only entries that were read
    for (const Entry& e : entries) values.push_back(e.value);
    return values;
}

void reportMissingFeatures(const std::vector<Definition>& definitions, const ModelFormat& format,
                           const text::Declared& header, text::ErrorList& errors) {
    std::vector<int> missing;
    for (size_t id = 0; id < definitions.size(); ++id)
        if (!definitions[id].line) missing.push_back(static_cast<int>(id));
    if (missing.empty()) return;
    const std::string kind = format.featureKind, tag(1, format.definitionTag);
    std::string message = "the header declares " + std::to_string(header.value) + " " + kind + "s, but " + kind + " " +
                          std::to_string(missing.front()) + " has no '" + tag + " " + std::to_string(missing.front()) +
                          " DESCRIPTION' line";
    if (missing.size() > 1) message += " (" + std::to_string(missing.size()) + " " + kind + "s have none)";
    errors.add(header.line, message);
}

std::string ownerName(const ModelFormat& format, int id) {
    return std::string(format.featureKind) + " " + std::to_string(id);
}

namespace {

// "#, h, f, -, =, c and u": the tags a format's lines may carry.
std::string tagList(const ModelFormat& format) {
    std::string tags = std::string(1, format.headerTag) + format.definitionTag + std::string(format.dataTags);
    std::string list = "#";
    for (size_t k = 0; k < tags.size(); ++k) list += (k + 1 == tags.size() ? " and " : ", ") + std::string(1, tags[k]);
    return list;
}

}  // namespace

text::Declared readModelLines(std::string_view text, const ModelFormat& format, text::ErrorList& errors,
                              std::vector<std::string>& comments, std::vector<Definition>& definitions,
                              const std::function<std::optional<int>(text::Fields&)>& readHeader,
                              const std::function<void(const text::TextLine&, text::Fields&, int id)>& readData) {
    text::Declared header;
    bool stopped = false;  // the header is wrong: nothing after it can be read
    const std::string headerTag(1, format.headerTag);
    const auto readLine = [&](const text::TextLine& line) {
        if (stopped) return;
        text::Fields fields(line, errors);
        if (!header.given()) {
            const std::optional<int> count = line.tag == format.headerTag ? readHeader(fields) : std::optional<int>();
            if (line.tag != format.headerTag)
                errors.add(line.number, "the first line that is not a comment must be '" +
                                            std::string(format.headerForm) + "' (" + format.headerMeaning + ")");
            if (!count) {
                stopped = true;
                return;
            }
            header = text::Declared{*count, line.number};
            definitions.assign(static_cast<size_t>(*count), {});
            return;
        }
        if (line.tag == format.headerTag)
            return errors.add(line.number, "the " + headerTag + " line is given twice (first on line " +
                                               std::to_string(header.line) + ")");
        if (line.tag != format.definitionTag && format.dataTags.find(line.tag) == std::string_view::npos)
            return errors.add(line.number, "unknown line type '" + std::string(1, line.tag) + "' (a " + format.name +
                                               " file has " + tagList(format) + " lines)");
        const auto id = fields.integer(std::string(format.featureKind) + " ID", 0, header.value - 1);
        if (!id) return;
        if (line.tag != format.definitionTag) return readData(line, fields, *id);
        Definition& definition = definitions[static_cast<size_t>(*id)];
        if (definition.line)
            return errors.add(line.number, ownerName(format, *id) + " is defined twice (first on line " +
                                               std::to_string(definition.line) + ")");
        definition = {line.number, fields.rest()};
    };
    text::scanLines(text, readLine, [&](int, std::string_view comment) {
        if (!header.given() && !stopped) comments.emplace_back(comment);
    });
    if (!stopped && !header.given())
        errors.add(0, "no '" + std::string(format.headerForm) + "' line: this is not a " + format.name + " " +
                          format.modelKind);
    return header;
}

std::optional<double> positiveWeight(double weight, int line, const std::string& what, text::ErrorList& errors) {
    if (weight > 0) return weight;
    errors.add(line, what + " has weight " + formatNumber(weight) + ": weights must be > 0");
    return std::nullopt;
}

void readKnot(const text::TextLine& line, text::Fields& fields, const std::string& what, int maxIndex,
              std::vector<Entry>& knots) {
    const auto index = fields.integer(what + " index", 0, maxIndex - 1);
    if (!index) return;
    const auto t = fields.number(what + " " + std::to_string(*index));
    if (t && fields.finish()) knots.push_back(Entry{line.number, *index, 0, {*t, 0, 0, 0}});
}

}  // namespace mf::modeltext
