#include "core/io/proportions_file.h"

#include "core/util/atomic_file.h"
#include "core/util/format.h"
#include "core/util/text_reader.h"

#include <charconv>
#include <map>

namespace mf {
namespace {

using namespace text;

// A point of a term, "37+38": landmark indices, or nullopt when the text is not one.
std::optional<std::vector<int>> parsePoint(std::string_view text) {
    std::vector<int> indices;
    while (true) {
        const size_t plus = text.find('+');
        const std::string_view word = text.substr(0, plus);
        int index = 0;
        const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), index);
        if (word.empty() || ec != std::errc() || end != word.data() + word.size()) return std::nullopt;
        indices.push_back(index);
        if (plus == std::string_view::npos) return indices;
        text.remove_prefix(plus + 1);
    }
}

class ProportionReader {
public:
    explicit ProportionReader(const std::string& fileName) : errors_(fileName) {}

    Result<Proportions> read(std::string_view text) {
        scanLines(
            text, [this](const TextLine& line) { readLine(line); },
            [this](int, std::string_view comment) {
                if (out_.measurements.empty() && out_.ratios.empty()) out_.comments.emplace_back(comment);
            });
        if (out_.measurements.empty() && errors_.empty()) errors_.add(0, "no 'm NAME TERM ...' line: no measurements");
        for (size_t k = 0; k < out_.ratios.size(); ++k)
            for (const std::string& name : {out_.ratios[k].numerator, out_.ratios[k].denominator})
                if (out_.findMeasurement(name) < 0)
                    errors_.add(ratioLines_[k], "ratio '" + out_.ratios[k].name + "': no measurement '" + name + "'");
        if (!errors_.empty()) return errors_.error();
        return std::move(out_);
    }

private:
    void readLine(const TextLine& line) {
        if (line.tag != 'm' && line.tag != 'r')
            return errors_.add(line.number, "unknown line type '" + std::string(1, line.tag) +
                                                "' (a proportion file has #, m and r lines)");
        std::string_view rest = line.fields;
        const auto word = [&rest]() {
            const size_t start = rest.find_first_not_of(" \t\f\v");
            if (start == std::string_view::npos) return (rest = {}, std::string_view());
            rest.remove_prefix(start);
            const size_t end = std::min(rest.size(), rest.find_first_of(" \t\f\v"));
            const std::string_view w = rest.substr(0, end);
            rest.remove_prefix(end);
            return w;
        };
        const auto description = [&rest]() {
            const size_t start = rest.find_first_not_of(" \t\f\v");
            return start == std::string_view::npos ? std::string() : std::string(rest.substr(start));
        };
        const std::string name(word());
        if (!isName(name)) return errors_.add(line.number, "name '" + name + "' " + kNameRule);
        if (const auto [it, added] = names_.emplace(name, line.number); !added)
            return errors_.add(line.number,
                               "'" + name + "' is given twice (first on line " + std::to_string(it->second) + ")");
        if (line.tag == 'm') return readMeasurement(line, name, word, description);
        ProportionRatio ratio{name, std::string(word()), std::string(word()), std::nullopt, {}};
        const std::string_view ideal = word();
        if (ratio.numerator.empty() || ratio.denominator.empty() || ideal.empty())
            return errors_.add(line.number, "ratio '" + name + "': expected NUMERATOR DENOMINATOR IDEAL (IDEAL - for none)");
        if (ideal != "-") {
            double value = 0;
            const auto [end, ec] = std::from_chars(ideal.data(), ideal.data() + ideal.size(), value);
            if (ec != std::errc() || end != ideal.data() + ideal.size() || !(value > 0))
                return errors_.add(line.number, "ratio '" + name + "': the ideal '" + std::string(ideal) +
                                                    "' is not a positive number or -");
            ratio.ideal = value;
        }
        ratio.description = description();
        out_.ratios.push_back(std::move(ratio));
        ratioLines_.push_back(line.number);
    }

    template <class Word, class Description>
    void readMeasurement(const TextLine& line, const std::string& name, Word& word, Description& description) {
        Measurement m{name, {}, {}};
        while (true) {
            const std::string_view w = word();
            const size_t colon = w.find(':');
            if (w.empty() || colon == std::string_view::npos) {
                m.description = std::string(w) + (w.empty() ? "" : " ") + description();
                if (!m.description.empty() && m.description.back() == ' ') m.description.pop_back();
                break;
            }
            const auto from = parsePoint(w.substr(0, colon)), to = parsePoint(w.substr(colon + 1));
            if (!from || !to)
                return errors_.add(line.number, "measurement '" + name + "': term '" + std::string(w) +
                                                    "' is not A:B with landmark indices (e.g. 31:35 or 19:37+38)");
            for (const std::vector<int>* point : {&*from, &*to})
                for (int index : *point)
                    if (index < 0 || index >= kProportionLandmarks)
                        return errors_.add(line.number, "measurement '" + name + "': landmark " +
                                                            std::to_string(index) + " is outside 0.." +
                                                            std::to_string(kProportionLandmarks - 1));
            m.distances.push_back({*from, *to});
        }
        if (m.distances.empty())
            return errors_.add(line.number, "measurement '" + name + "' has no term A:B (e.g. 31:35)");
        out_.measurements.push_back(std::move(m));
    }

    ErrorList errors_;
    Proportions out_;
    std::map<std::string, int> names_;  // name -> its line
    std::vector<int> ratioLines_;       // per ratio
};

}  // namespace

Result<Proportions> parseProportions(std::string_view text, const std::string& fileName) {
    return ProportionReader(fileName).read(text);
}

Result<Proportions> readProportions(const std::string& path) {
    auto text = readTextFile(path);
    if (!text) return text.error();
    return parseProportions(*text, path);
}

}  // namespace mf
