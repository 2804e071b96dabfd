#include "core/anim/livelink_csv.h"

#include "core/util/atomic_file.h"
#include "core/util/text_reader.h"
#include "core/model/arkit_names.h"
#include "core/util/format.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>

namespace mf {
namespace {

// In Live Link Face's column order.
// clang-format off
constexpr const char* kBlendshapes[] = {
    "EyeBlinkLeft", "EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft", "EyeLookUpLeft",
    "EyeSquintLeft", "EyeWideLeft", "EyeBlinkRight", "EyeLookDownRight", "EyeLookInRight",
    "EyeLookOutRight", "EyeLookUpRight", "EyeSquintRight", "EyeWideRight", "JawForward",
    "JawRight", "JawLeft", "JawOpen", "MouthClose", "MouthFunnel",
    "MouthPucker", "MouthRight", "MouthLeft", "MouthSmileLeft", "MouthSmileRight",
    "MouthFrownLeft", "MouthFrownRight", "MouthDimpleLeft", "MouthDimpleRight", "MouthStretchLeft",
    "MouthStretchRight", "MouthRollLower", "MouthRollUpper", "MouthShrugLower", "MouthShrugUpper",
    "MouthPressLeft", "MouthPressRight", "MouthLowerDownLeft", "MouthLowerDownRight", "MouthUpperUpLeft",
    "MouthUpperUpRight", "BrowDownLeft", "BrowDownRight", "BrowInnerUp", "BrowOuterUpLeft",
    "BrowOuterUpRight", "CheekPuff", "CheekSquintLeft", "CheekSquintRight", "NoseSneerLeft",
    "NoseSneerRight", "TongueOut",
};
constexpr const char* kRotations[] = {
    "HeadYaw", "HeadPitch", "HeadRoll", "LeftEyeYaw", "LeftEyePitch",
    "LeftEyeRoll", "RightEyeYaw", "RightEyePitch", "RightEyeRoll",
};
// clang-format on
constexpr std::array<int, 8> kCommonRates = {24, 25, 30, 48, 50, 60, 120, 240};
constexpr const char* kHeaderStart = "Timecode,BlendShapeCount";

// Column names compare with the first letter in either case (ARKit writes eyeBlinkLeft, Live Link
// Face EyeBlinkLeft).
std::string normalName(std::string_view name) {
    std::string s(name);
    if (!s.empty()) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
    return s;
}

int indexIn(std::span<const char* const> names, std::string_view column) {
    const std::string n = normalName(column);
    for (size_t i = 0; i < names.size(); ++i)
        if (normalName(names[i]) == n) return static_cast<int>(i);
    return -1;
}

std::string_view trimField(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

// Splits at commas into `out` (views into line); false if there are more than `max` fields.
bool splitFields(std::string_view line, std::vector<std::string_view>& out, size_t max) {
    out.clear();
    while (true) {
        const size_t comma = line.find(',');
        out.push_back(trimField(line.substr(0, comma)));
        if (out.size() > max) return false;
        if (comma == std::string_view::npos) return true;
        line.remove_prefix(comma + 1);
    }
}

std::optional<double> parseNumber(std::string_view text) {
    double value = 0;
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

struct RawTimecode {
    long long seconds = 0;  // HH*3600 + MM*60 + SS
    int frame = 0;          // FF
    double subframe = 0;    // .sss, in frames
    std::string text;       // as written, for errors
};

std::optional<int> digits(std::string_view text, int max) {
    if (text.empty() || text.size() > 4) return std::nullopt;
    int value = 0;
    for (char c : text) {
        if (c < '0' || c > '9') return std::nullopt;
        value = value * 10 + (c - '0');
    }
    if (value > max) return std::nullopt;
    return value;
}

// HH:MM:SS:FF[.sss]; the message says what is wrong.
Result<RawTimecode> parseRawTimecode(std::string_view text) {
    const std::string bad = "timecode '" + std::string(text) + "' is not HH:MM:SS:FF.sss";
    std::array<std::string_view, 4> parts;
    std::string_view rest = text;
    for (int i = 0; i < 4; ++i) {
        const size_t colon = rest.find(':');
        if ((i < 3) == (colon == std::string_view::npos)) return Error{bad};
        parts[static_cast<size_t>(i)] = rest.substr(0, colon);
        rest = i < 3 ? rest.substr(colon + 1) : std::string_view();
    }
    std::string_view frame = parts[3], fraction;
    if (const size_t dot = frame.find('.'); dot != std::string_view::npos) {
        fraction = frame.substr(dot + 1);
        frame = frame.substr(0, dot);
        if (fraction.empty() || fraction.size() > 9 ||
            !std::all_of(fraction.begin(), fraction.end(), [](char c) { return c >= '0' && c <= '9'; }))
            return Error{bad};
    }
    const auto h = digits(parts[0], 9999), m = digits(parts[1], 59), s = digits(parts[2], 59), f = digits(frame, 999);
    if (!h || !m || !s || !f) return Error{bad + " (hours, minutes 0-59, seconds 0-59, frames)"};
    RawTimecode t;
    t.seconds = static_cast<long long>(*h) * 3600 + *m * 60 + *s;
    t.frame = *f;
    t.text = std::string(text);
    if (!fraction.empty()) t.subframe = *parseNumber("0." + std::string(fraction));
    return t;
}

struct Column {
    enum class Kind { Blendshape, Rotation, Unknown } kind = Kind::Unknown;
    int channel = -1;  // index into the capture's blendshapes or rotations
};

}  // namespace

std::span<const char* const> liveLinkBlendshapeNames() {
    return kBlendshapes;
}
std::span<const char* const> liveLinkRotationNames() {
    return kRotations;
}

Result<double> parseLiveLinkTimecode(std::string_view text, double fps) {
    if (!(std::isfinite(fps) && fps > 0)) return Error{"frame rate " + formatNumber(fps) + " is not > 0"};
    auto t = parseRawTimecode(text);
    if (!t) return t.error();
    if (t->frame >= fps)
        return Error{"timecode '" + std::string(text) + "': frame " + std::to_string(t->frame) +
                     " is not below the frame rate " + formatNumber(fps)};
    return static_cast<double>(t->seconds) + (t->frame + t->subframe) / fps;
}

Result<LiveLinkCapture> parseLiveLinkCsv(std::string_view text, const std::string& fileName,
                                         const LiveLinkOptions& options) {
    text::ErrorList errors(fileName);
    const auto fail = [&](int line, const std::string& message) {
        errors.add(line, message);
        return errors.error();
    };
    if (options.frameRate != 0 &&
        !(std::isfinite(options.frameRate) && options.frameRate > 0 && options.frameRate <= 1000))
        return Error{"frame rate " + formatNumber(options.frameRate) + " is not in (0, 1000]"};
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 BOM

    // Lines, with their numbers; blank lines are skipped.
    size_t pos = 0;
    int number = 0;
    const auto nextLine = [&](std::string_view& line) {
        while (pos < text.size()) {
            ++number;
            const size_t end = std::min(text.find('\n', pos), text.size());
            line = text.substr(pos, end - pos);
            pos = end + 1;
            if (!trimField(line).empty()) return true;
        }
        return false;
    };

    std::string_view line;
    if (!nextLine(line)) return fail(1, std::string("empty file; expected the header ") + kHeaderStart + ",...");
    if (line.size() > kMaxLiveLinkLineLength)
        return fail(number, "the header is longer than " + std::to_string(kMaxLiveLinkLineLength) + " bytes");
    std::vector<std::string_view> fields;
    if (!splitFields(line, fields, kMaxLiveLinkColumns))
        return fail(number, "the header has more than " + std::to_string(kMaxLiveLinkColumns) + " columns");
    if (fields.size() < 2 || fields[0] != "Timecode" || fields[1] != "BlendShapeCount")
        return fail(number, std::string("not a Live Link Face CSV: the header must start with ") + kHeaderStart +
                                ", found '" + std::string(line.substr(0, 40)) + (line.size() > 40 ? "...'" : "'"));
    const int headerLine = number;

    LiveLinkCapture capture;
    std::vector<Column> columns(fields.size());
    std::map<std::string, size_t> seen;
    for (size_t c = 2; c < fields.size(); ++c) {
        const std::string name(fields[c]);
        if (name.empty()) {
            errors.add(headerLine, "column " + std::to_string(c + 1) + " has no name");
            continue;
        }
        if (const auto [it, added] = seen.emplace(normalName(name), c); !added) {
            errors.add(headerLine, "column '" + name + "' appears twice (columns " + std::to_string(it->second + 1) +
                                       " and " + std::to_string(c + 1) + ")");
            continue;
        }
        if (indexIn(kBlendshapes, name) >= 0) {
            columns[c] = {Column::Kind::Blendshape, static_cast<int>(capture.blendshapes.size())};
            capture.blendshapes.push_back({name, HUGE_VAL, -HUGE_VAL, 0});
        } else if (indexIn(kRotations, name) >= 0) {
            columns[c] = {Column::Kind::Rotation, static_cast<int>(capture.rotations.size())};
            capture.rotations.push_back({name, HUGE_VAL, -HUGE_VAL, 0});
        } else {
            capture.unknownColumns.push_back(name);
        }
    }
    if (!errors.empty()) return errors.error();
    for (const char* name : kBlendshapes)
        if (!seen.count(normalName(name))) capture.missingBlendshapes.emplace_back(name);

    // Rows: raw timecodes and the blendshape values (rotations only summarised).
    const size_t columnCount = fields.size();
    std::vector<RawTimecode> timecodes;
    std::vector<std::vector<double>> values(capture.blendshapes.size());
    std::vector<int> lines;
    bool countWarned = false;
    while (nextLine(line)) {
        if (line.size() > kMaxLiveLinkLineLength) {
            errors.add(number, "line longer than " + std::to_string(kMaxLiveLinkLineLength) + " bytes");
            break;
        }
        if (static_cast<int>(timecodes.size()) >= kMaxLiveLinkFrames) {
            errors.add(number, "more than " + std::to_string(kMaxLiveLinkFrames) + " frames (an hour at 60 fps)");
            break;
        }
        if (!splitFields(line, fields, columnCount)) {
            errors.add(number, "more fields than the header's " + std::to_string(columnCount) + " columns");
            continue;
        }
        if (fields.size() != columnCount) {
            errors.add(number, std::to_string(fields.size()) + " fields, the header has " +
                                   std::to_string(columnCount) + " columns");
            continue;
        }
        auto timecode = parseRawTimecode(fields[0]);
        if (!timecode) {
            errors.add(number, timecode.error().message);
            continue;
        }
        const std::optional<double> count = parseNumber(fields[1]);
        if (!count || *count != std::floor(*count) || *count < 0) {
            errors.add(number, "BlendShapeCount '" + std::string(fields[1]) + "' is not a whole number >= 0");
            continue;
        }
        if (*count != static_cast<double>(columnCount - 2) && !countWarned) {
            capture.warnings.push_back(fileName + ":" + std::to_string(number) + ": BlendShapeCount " +
                                       formatNumber(*count) + " differs from the header's " +
                                       std::to_string(columnCount - 2) + " channels");
            countWarned = true;
        }
        bool rowOk = true;
        for (size_t c = 2; c < columnCount; ++c) {
            if (columns[c].kind == Column::Kind::Unknown) continue;
            const std::optional<double> v = parseNumber(fields[c]);
            if (!v || !std::isfinite(*v)) {
                const bool isBlend = columns[c].kind == Column::Kind::Blendshape;
                const std::string& name =
                    (isBlend ? capture.blendshapes : capture.rotations)[static_cast<size_t>(columns[c].channel)].column;
                errors.add(number, name + " (column " + std::to_string(c + 1) + "): '" + std::string(fields[c]) +
                                       "' is not " + (v ? "finite" : "a number"));
                rowOk = false;
                continue;
            }
            LiveLinkChannel& ch = (columns[c].kind == Column::Kind::Blendshape
                                       ? capture.blendshapes
                                       : capture.rotations)[static_cast<size_t>(columns[c].channel)];
            ch.min = std::min(ch.min, *v);
            ch.max = std::max(ch.max, *v);
            if (columns[c].kind == Column::Kind::Blendshape && errors.empty()) {
                double w = *v;
                if (w < 0 || w > 1) {
                    w = std::clamp(w, 0.0, 1.0);
                    ++ch.clamped;
                    ++capture.clampedValues;
                }
                values[static_cast<size_t>(columns[c].channel)].push_back(w);
            }
        }
        if (!rowOk) continue;
        timecodes.push_back(*timecode);
        lines.push_back(number);
    }
    if (!errors.empty()) return errors.error();
    if (timecodes.empty()) return fail(headerLine, "no frames after the header");

    // The frame rate: the frame field wraps at it.
    int maxFrame = 0;
    bool wrapped = false;
    for (size_t k = 0; k < timecodes.size(); ++k) {
        maxFrame = std::max(maxFrame, timecodes[k].frame);
        if (k > 0 && timecodes[k].seconds > timecodes[k - 1].seconds) wrapped = true;
    }
    double fps = options.frameRate;
    if (fps == 0) {
        fps = maxFrame + 1;
        for (int rate : kCommonRates)
            if (rate >= maxFrame + 1) {
                fps = rate;
                break;
            }
        capture.frameRateGuessed = !wrapped;
    }
    capture.frameRate = fps;
    for (size_t k = 0; k < timecodes.size(); ++k)
        if (timecodes[k].frame >= fps)
            errors.add(lines[k], "frame " + std::to_string(timecodes[k].frame) + " is not below the frame rate " +
                                     formatNumber(fps));
    if (!errors.empty()) return errors.error();

    // Seconds from the first row, in whole frames where possible (exact for integral rates).
    const RawTimecode& first = timecodes[0];
    capture.startTimecode = static_cast<double>(first.seconds) + (first.frame + first.subframe) / fps;
    capture.frameTimes.reserve(timecodes.size());
    const bool integral = fps == std::floor(fps);
    for (size_t k = 0; k < timecodes.size(); ++k) {
        const RawTimecode& t = timecodes[k];
        double time;
        if (integral) {
            const long long frames =
                (t.seconds - first.seconds) * static_cast<long long>(fps) + (t.frame - first.frame);
            time = (static_cast<double>(frames) + (t.subframe - first.subframe)) / fps;
        } else {
            time = static_cast<double>(t.seconds - first.seconds) +
                   (t.frame + t.subframe - first.frame - first.subframe) / fps;
        }
        if (k > 0 && !(time > capture.frameTimes.back()))
            errors.add(lines[k], "timecode " + t.text + " is not after the previous row's " + timecodes[k - 1].text +
                                     " (line " + std::to_string(lines[k - 1]) + ")");
        if (k > 0 && time > capture.frameTimes.back())
            capture.droppedFrames +=
                std::max(0, static_cast<int>(std::lround((time - capture.frameTimes.back()) * fps)) - 1);
        capture.frameTimes.push_back(time);
    }
    if (!errors.empty()) return errors.error();
    capture.frames = static_cast<int>(timecodes.size());

    // Tracks: one per ICT unit, linear keys where the weight changes.
    for (size_t b = 0; b < capture.blendshapes.size(); ++b) {
        const std::vector<std::string> units = unitsForArkitName(capture.blendshapes[b].column);
        if (units.empty()) {
            capture.unmappedBlendshapes.push_back(capture.blendshapes[b].column);
            continue;
        }
        const std::vector<double>& v = values[b];
        for (const std::string& unit : units) {
            Track& track = capture.timeline.track(unit, Interpolation::Linear);
            for (size_t k = 0; k < v.size(); ++k) {
                if (k > 0 && k + 1 < v.size() && v[k] == v[k - 1] && v[k] == v[k + 1]) continue;  // inside a run
                if (Status s = track.appendKey({capture.frameTimes[k], v[k], Interpolation::Linear}); !s)
                    return Error{fileName + ":" + std::to_string(lines[k]) + ": " + s.message()};
            }
        }
    }
    (void)capture.timeline.setFrameRate(fps <= 1000 ? fps : 0);
    (void)capture.timeline.setDuration(capture.frameTimes.back() + 1.0 / fps);
    return capture;
}

Result<LiveLinkCapture> readLiveLinkCsv(const std::string& path, const LiveLinkOptions& options) {
    auto text = readTextFile(path, kMaxLiveLinkFileBytes);
    if (!text) return text.error();
    return parseLiveLinkCsv(*text, path, options);
}

}  // namespace mf
