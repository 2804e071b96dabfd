#include "core/io/model_text.h"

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

void reportMissingFeatures(const std::vector<int>& missing, int count, const std::string& kind, char tag,
                           int headerLine, text::ErrorList& errors) {
    if (missing.empty()) return;
    std::string message = "the header declares " + std::to_string(count) + " " + kind + "s, but " + kind + " " +
                          std::to_string(missing.front()) + " has no '" + std::string(1, tag) + " " +
                          std::to_string(missing.front()) + " DESCRIPTION' line";
    if (missing.size() > 1) message += " (" + std::to_string(missing.size()) + " " + kind + "s have none)";
    errors.add(headerLine, message);
}

}  // namespace mf::modeltext
