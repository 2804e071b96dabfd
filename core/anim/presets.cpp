#include "core/anim/presets.h"

#include "core/util/atomic_file.h"
#include "core/io/expression_file.h"
#include "core/util/text_reader.h"
#include "core/model/arkit_names.h"
#include "core/model/expression_pose.h"
#include "core/util/format.h"

#include <charconv>
#include <cmath>
#include <map>
#include <optional>

namespace mf {
namespace {

constexpr std::string_view kBlanks = " \t\f\v";

std::string_view trim(std::string_view s) {
    const size_t start = s.find_first_not_of(kBlanks);
    if (start == std::string_view::npos) return {};
    const size_t end = s.find_last_not_of(kBlanks);
    return s.substr(start, end - start + 1);
}

std::optional<double> parseWeight(std::string_view text) {
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

// One preset line (comments and blank lines already dropped); problems go to `errors`.
std::optional<Preset> parsePresetLine(std::string_view line, int number, text::ErrorList& errors) {
    const size_t colon = line.find(':');
    if (colon == std::string_view::npos) {
        errors.add(number, "expected NAME: UNIT=WEIGHT ..., found no ':'");
        return std::nullopt;
    }
    Preset preset;
    preset.line = number;
    preset.name = std::string(trim(line.substr(0, colon)));
    if (!text::isName(preset.name)) {
        errors.add(number, "preset name '" + preset.name + "' " + text::kNameRule);
        return std::nullopt;
    }
    std::string_view rest = line.substr(colon + 1);
    std::map<std::string, bool> seen;
    bool ok = true;
    while (true) {
        const size_t start = rest.find_first_not_of(kBlanks);
        if (start == std::string_view::npos) break;
        rest.remove_prefix(start);
        const size_t end = std::min(rest.find_first_of(kBlanks), rest.size());
        const std::string_view item = rest.substr(0, end);
        rest.remove_prefix(end);
        const size_t eq = item.find('=');
        if (eq == std::string_view::npos) {
            errors.add(number, "preset '" + preset.name + "': expected UNIT=WEIGHT, found '" + std::string(item) + "'");
            ok = false;
            continue;
        }
        PresetWeight w{std::string(item.substr(0, eq)), 0};
        if (!text::isName(w.unit)) {
            errors.add(number, "preset '" + preset.name + "': unit name '" + w.unit + "' " + text::kNameRule);
            ok = false;
            continue;
        }
        const std::optional<double> value = parseWeight(item.substr(eq + 1));
        if (!value || !std::isfinite(*value) || *value < 0 || *value > 1) {
            errors.add(number, "preset '" + preset.name + "': the weight of " + w.unit + ", '" +
                                   std::string(item.substr(eq + 1)) + "', is not a number in [0, 1]");
            ok = false;
            continue;
        }
        w.weight = *value;
        if (seen[w.unit]) {
            errors.add(number, "preset '" + preset.name + "': unit " + w.unit + " is given twice");
            ok = false;
            continue;
        }
        seen[w.unit] = true;
        if (preset.weights.size() >= static_cast<size_t>(kMaxPresetUnits)) {
            errors.add(number,
                       "preset '" + preset.name + "' has more than " + std::to_string(kMaxPresetUnits) + " units");
            return std::nullopt;
        }
        preset.weights.push_back(std::move(w));
    }
    if (ok && preset.weights.empty()) {
        errors.add(number, "preset '" + preset.name + "' names no unit (expected NAME: UNIT=WEIGHT ...)");
        return std::nullopt;
    }
    if (!ok) return std::nullopt;
    return preset;
}

}  // namespace

const Preset* PresetLibrary::find(std::string_view name) const {
    for (const Preset& p : presets)
        if (p.name == name) return &p;
    return nullptr;
}

Result<PresetLibrary> parsePresets(std::string_view text, const std::string& fileName) {
    text::ErrorList errors(fileName);
    PresetLibrary library;
    std::map<std::string, int> names;
    int number = 0;
    bool tooMany = false;
    while (!text.empty() && !tooMany) {
        ++number;
        const size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        line = trim(line);
        if (line.empty()) continue;
        if (line[0] == '#') {
            line.remove_prefix(1);
            if (!line.empty() && line[0] == ' ') line.remove_prefix(1);
            if (library.presets.empty() && errors.empty()) library.comments.emplace_back(line);
            continue;
        }
        std::optional<Preset> preset = parsePresetLine(line, number, errors);
        if (!preset) continue;
        if (const auto [it, added] = names.emplace(preset->name, number); !added) {
            errors.add(number, "preset '" + preset->name + "' is defined twice (first on line " +
                                   std::to_string(it->second) + ")");
            continue;
        }
        if (library.presets.size() >= static_cast<size_t>(kMaxPresets)) {
            errors.add(number, "more than " + std::to_string(kMaxPresets) + " presets");
            tooMany = true;
            continue;
        }
        library.presets.push_back(std::move(*preset));
    }
    if (!errors.empty()) return errors.error();
    return library;
}

Result<PresetLibrary> readPresets(const std::string& path) {
    auto text = readTextFile(path, kMaxPresetFileBytes);
    if (!text) return text.error();
    return parsePresets(*text, path);
}

Result<std::string> formatPresets(const PresetLibrary& library) {
    std::string out = text::commentLines(library.comments);
    for (const Preset& p : library.presets) {
        std::string line = p.name + ":";
        for (const PresetWeight& w : p.weights) line += " " + w.unit + "=" + formatNumber(w.weight);
        out += line + "\n";
    }
    // The text must read back as the same library (names, weights, no duplicates).
    auto check = parsePresets(out, "presets");
    if (!check) return check.error();
    return out;
}

Status writePresets(const std::string& path, const PresetLibrary& library) {
    auto text = formatPresets(library);
    if (!text) return text.error();
    return writeFileAtomically(path, *text);
}

Status checkPresets(const PresetLibrary& library, const ExpressionSet& set, const std::string& fileName) {
    text::ErrorList errors(fileName);
    for (const Preset& p : library.presets)
        for (const PresetWeight& w : p.weights)
            if (resolveExpression(set, w.unit).empty())
                errors.add(p.line, "preset '" + p.name + "': no expression unit '" + w.unit + "'");
    if (!errors.empty()) return errors.error();
    return {};
}

Result<std::vector<double>> presetWeights(const Preset& preset, const ExpressionSet& set) {
    std::vector<double> weights(set.units.size(), 0.0);
    for (const PresetWeight& w : preset.weights) {
        const std::vector<int> units = resolveExpression(set, w.unit);
        if (units.empty()) return Error{"preset '" + preset.name + "': no expression unit '" + w.unit + "'"};
        for (int u : units) weights[static_cast<size_t>(u)] = std::min(1.0, weights[static_cast<size_t>(u)] + w.weight);
    }
    return weights;
}

Status keyPreset(Timeline& timeline, const Preset& preset, double time, bool zeroOthers) {
    // Units by name: an ARKit name keys the units it drives, so the tracks match the set's units.
    std::vector<std::pair<std::string, double>> keys;
    for (const PresetWeight& w : preset.weights) {
        std::vector<std::string> units = unitsForArkitName(w.unit);
        if (units.empty() || timeline.findTrack(w.unit) >= 0) units = {w.unit};
        for (std::string& u : units) keys.emplace_back(std::move(u), w.weight);
    }
    if (zeroOthers)
        for (const Track& t : timeline.tracks()) {
            bool named = false;
            for (const auto& k : keys) named = named || k.first == t.unit();
            if (!named) keys.emplace_back(t.unit(), 0.0);
        }
    for (const auto& [unit, weight] : keys)
        if (auto key = timeline.track(unit).setKey(time, weight); !key) return key.error();
    return {};
}

}  // namespace mf
