#include "core/edit/edit_script.h"

#include "core/edit/soft_selection.h"

#include "core/util/atomic_file.h"
#include "core/model/feature_ids.h"

#include <array>
#include <charconv>
#include <cmath>
#include <optional>

namespace mf {
namespace {

using Kind = ControlPointRef::Kind;

constexpr std::array<std::pair<std::string_view, ScriptOp>, 27> kOps = {{
    {"select", ScriptOp::Select},
    {"select-add", ScriptOp::SelectAdd},
    {"select-pixel", ScriptOp::SelectPixel},
    {"select-box", ScriptOp::SelectBox},
    {"drag", ScriptOp::Drag},
    {"move", ScriptOp::Move},
    {"set-weight", ScriptOp::SetWeight},
    {"set-position", ScriptOp::SetPosition},
    {"mirror", ScriptOp::Mirror},
    {"soft", ScriptOp::Soft},
    {"soft-radius", ScriptOp::SoftRadius},
    {"soft-falloff", ScriptOp::SoftFalloff},
    {"soft-crosses-creases", ScriptOp::SoftCrossesCreases},
    {"identity", ScriptOp::Identity},
    {"proportion", ScriptOp::Proportion},
    {"random-face", ScriptOp::RandomFace},
    {"undo", ScriptOp::Undo},
    {"redo", ScriptOp::Redo},
    {"save", ScriptOp::Save},
    {"screenshot", ScriptOp::Screenshot},
    {"view", ScriptOp::View},
    {"zoom", ScriptOp::Zoom},
    {"resize", ScriptOp::Resize},
    {"wait-frames", ScriptOp::WaitFrames},
    {"expression", ScriptOp::Expression},
    {"play", ScriptOp::Play},
    {"quit", ScriptOp::Quit},
}};

constexpr std::array<std::pair<std::string_view, StandardView>, 5> kViews = {{
    {"front", StandardView::Front},
    {"left", StandardView::Left},
    {"right", StandardView::Right},
    {"top", StandardView::Top},
    {"3q", StandardView::ThreeQuarter},
}};

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
    return s;
}

// A line without its comment: `#` at the start or after a blank begins one (so a path may hold '#').
std::string_view stripComment(std::string_view line) {
    for (size_t i = 0; i < line.size(); ++i)
        if (line[i] == '#' && (i == 0 || isBlank(line[i - 1]))) return line.substr(0, i);
    return line;
}

std::vector<std::string_view> words(std::string_view s) {
    std::vector<std::string_view> out;
    size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && isBlank(s[i])) ++i;
        const size_t start = i;
        while (i < s.size() && !isBlank(s[i])) ++i;
        if (i > start) out.push_back(s.substr(start, i - start));
    }
    return out;
}

std::optional<double> parseNumber(std::string_view text) {
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::optional<int> parseInt(std::string_view text) {
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

// One line's parse; throws nothing, reports through `error`.
class LineParser {
public:
    LineParser(std::vector<std::string_view> words, std::string_view rest) : words_(std::move(words)), rest_(rest) {}

    std::string error;
    bool failed() const { return !error.empty(); }

    size_t arguments() const { return words_.size() - 1; }
    std::string_view word(size_t i) const { return words_[i]; }
    std::string_view rest() const { return rest_; }  // everything after the command word, trimmed

    double number(size_t i, std::string_view what) {
        if (failed()) return 0;
        if (const auto v = parseNumber(words_[i])) return *v;
        error = std::string(what) + " '" + std::string(words_[i]) + "' is not a finite number";
        return 0;
    }
    int integer(size_t i, std::string_view what, int lo, int hi) {
        if (failed()) return 0;
        const auto v = parseInt(words_[i]);
        if (!v) {
            error = std::string(what) + " '" + std::string(words_[i]) + "' is not an integer";
            return 0;
        }
        if (*v < lo || *v > hi) {
            error = std::string(what) + " " + std::to_string(*v) + " is out of range (" + std::to_string(lo) + " .. " +
                    std::to_string(hi) + ")";
            return 0;
        }
        return *v;
    }
    // A feature: its number (any >= 0, a model may hold more than the tables) or its table name.
    int feature(size_t i, Kind kind) {
        if (failed()) return 0;
        if (parseInt(words_[i])) return integer(i, kind == Kind::Surface ? "surface ID" : "curve ID", 0, 1 << 20);
        if (kind == Kind::Surface)
            if (const auto id = parseSurfaceFeatureID(words_[i])) return *id;
        if (kind == Kind::Curve)
            if (const auto id = parseCurveFeatureID(words_[i])) return *id;
        error = std::string(kind == Kind::Surface ? "surface" : "curve") + " ID '" + std::string(words_[i]) +
                "' is neither a number nor a feature name (e.g. " +
                (kind == Kind::Surface ? "sfNose" : "cfNoseCentre") + ")";
        return 0;
    }
    bool expectArguments(size_t lo, size_t hi, std::string_view usage) {
        if (failed()) return false;
        if (arguments() >= lo && arguments() <= hi) return true;
        error = std::string(words_[0]) + " takes " + std::string(usage) + ", got " + std::to_string(arguments()) +
                (arguments() == 1 ? " argument" : " arguments");
        return false;
    }

private:
    std::vector<std::string_view> words_;
    std::string_view rest_;
};

// select / select-add targets: `surface ID ROW COL`, `curve ID INDEX`, and for select-add also
// `pixel X Y`, `box X0 Y0 X1 Y1`.
void parseSelection(LineParser& p, ScriptCommand& c) {
    const bool add = c.op == ScriptOp::SelectAdd;
    const std::string_view usage = add ? "surface ID ROW COL, curve ID INDEX, pixel X Y or box X0 Y0 X1 Y1"
                                       : "surface ID ROW COL or curve ID INDEX";
    if (p.arguments() == 0) {
        p.error = std::string(p.word(0)) + " takes " + std::string(usage) + ", got nothing";
        return;
    }
    const std::string_view what = p.word(1);
    if (what == "surface") {
        if (!p.expectArguments(4, 4, "surface ID ROW COL")) return;
        c.point = {Kind::Surface, p.feature(2, Kind::Surface), p.integer(3, "row", 0, 1 << 20),
                   p.integer(4, "column", 0, 1 << 20)};
    } else if (what == "curve") {
        if (!p.expectArguments(3, 3, "curve ID INDEX")) return;
        c.point = {Kind::Curve, p.feature(2, Kind::Curve), 0, p.integer(3, "index", 0, 1 << 20)};
    } else if (add && what == "pixel") {
        if (!p.expectArguments(3, 3, "pixel X Y")) return;
        c.op = ScriptOp::SelectPixel;
        c.addToSelection = true;
        c.pixel = {p.number(2, "X"), p.number(3, "Y")};
    } else if (add && what == "box") {
        if (!p.expectArguments(5, 5, "box X0 Y0 X1 Y1")) return;
        c.op = ScriptOp::SelectBox;
        c.addToSelection = true;
        c.pixel = {p.number(2, "X0"), p.number(3, "Y0")};
        c.pixel2 = {p.number(4, "X1"), p.number(5, "Y1")};
    } else {
        p.error = std::string(p.word(0)) + ": '" + std::string(what) + "' is not one of " + std::string(usage);
    }
}

void parseCommand(LineParser& p, ScriptCommand& c) {
    switch (c.op) {
        case ScriptOp::Select:
        case ScriptOp::SelectAdd:
            parseSelection(p, c);
            break;
        case ScriptOp::SelectPixel:
            if (p.expectArguments(2, 2, "X Y")) c.pixel = {p.number(1, "X"), p.number(2, "Y")};
            break;
        case ScriptOp::SelectBox:
            if (p.expectArguments(4, 4, "X0 Y0 X1 Y1")) {
                c.pixel = {p.number(1, "X0"), p.number(2, "Y0")};
                c.pixel2 = {p.number(3, "X1"), p.number(4, "Y1")};
            }
            break;
        case ScriptOp::Drag:
            if (!p.expectArguments(2, 4, "DX DY [axis x|y|z]")) break;
            c.pixel = {p.number(1, "DX"), p.number(2, "DY")};
            if (p.arguments() == 3) {
                p.error = "drag: 'axis' needs x, y or z";
            } else if (p.arguments() == 4) {
                const std::string_view axis = p.word(4);
                if (p.word(3) != "axis")
                    p.error = "drag: expected 'axis x|y|z' after DX DY, got '" + std::string(p.word(3)) + "'";
                else if (axis == "x")
                    c.axis = AxisConstraint::X;
                else if (axis == "y")
                    c.axis = AxisConstraint::Y;
                else if (axis == "z")
                    c.axis = AxisConstraint::Z;
                else
                    p.error = "drag: axis '" + std::string(axis) + "' is not x, y or z";
            }
            break;
        case ScriptOp::Move:
            if (p.expectArguments(3, 3, "DX DY DZ"))
                c.vector = {p.number(1, "DX"), p.number(2, "DY"), p.number(3, "DZ")};
            break;
        case ScriptOp::SetPosition:
            if (p.expectArguments(3, 3, "X Y Z")) c.vector = {p.number(1, "X"), p.number(2, "Y"), p.number(3, "Z")};
            break;
        case ScriptOp::SetWeight:
            if (!p.expectArguments(1, 1, "W")) break;
            if (const auto w = parseNumber(p.word(1)); !w || !(*w > 0.0))
                p.error = "set-weight: weight '" + std::string(p.word(1)) + "' refused: weights must be finite and > 0";
            else
                c.number = *w;
            break;
        case ScriptOp::Mirror:
        case ScriptOp::Soft:
        case ScriptOp::SoftCrossesCreases:
            if (!p.expectArguments(1, 1, "on or off")) break;
            if (p.word(1) == "on")
                c.flag = true;
            else if (p.word(1) == "off")
                c.flag = false;
            else
                p.error = std::string(scriptOpName(c.op)) + ": '" + std::string(p.word(1)) + "' is not on or off";
            break;
        case ScriptOp::SoftRadius:
            if (!p.expectArguments(1, 1, "CM")) break;
            if (const auto r = parseNumber(p.word(1)); !r || !(*r > 0.0))
                p.error = "soft-radius: radius '" + std::string(p.word(1)) + "' refused: it must be finite and > 0 cm";
            else
                c.number = *r;
            break;
        case ScriptOp::SoftFalloff:
            if (!p.expectArguments(1, 1, "smooth, sphere, root, linear, sharp or constant")) break;
            if (!falloffFromName(p.word(1)))
                p.error = "soft-falloff: '" + std::string(p.word(1)) +
                          "' is not smooth, sphere, root, linear, sharp or constant";
            else
                c.path = std::string(p.word(1));
            break;
        case ScriptOp::Undo:
        case ScriptOp::Redo:
        case ScriptOp::Quit:
            p.expectArguments(0, 0, "no arguments");
            break;
        case ScriptOp::Save:
            c.path = std::string(p.rest());
            break;
        case ScriptOp::Screenshot:
            if (p.rest().empty()) p.error = "screenshot takes PATH, got nothing";
            c.path = std::string(p.rest());
            break;
        case ScriptOp::View: {
            if (!p.expectArguments(1, 1, "front, left, right, top or 3q")) break;
            bool found = false;
            for (const auto& [name, view] : kViews)
                if (p.word(1) == name) c.view = view, found = true;
            if (!found) p.error = "view: '" + std::string(p.word(1)) + "' is not front, left, right, top or 3q";
            break;
        }
        case ScriptOp::Zoom:
            if (!p.expectArguments(1, 1, "FACTOR")) break;
            if (const auto f = parseNumber(p.word(1)); !f || !(*f >= 0.01 && *f <= 100.0))
                p.error = "zoom: factor '" + std::string(p.word(1)) + "' is not a number in [0.01, 100]";
            else
                c.number = *f;
            break;
        case ScriptOp::Resize:
            if (p.expectArguments(2, 2, "W H")) {
                c.width = p.integer(1, "width", 1, 16384);
                c.height = p.integer(2, "height", 1, 16384);
            }
            break;
        case ScriptOp::WaitFrames:
            if (p.expectArguments(1, 1, "N")) c.count = p.integer(1, "frame count", 0, 100000);
            break;
        case ScriptOp::Expression:
            if (p.expectArguments(2, 2, "NAME WEIGHT")) {
                c.path = std::string(p.word(1));
                c.number = p.number(2, "WEIGHT");
            }
            break;
        case ScriptOp::Play:
            c.path = std::string(p.rest());
            break;
        case ScriptOp::Identity:
            if (p.expectArguments(2, 2, "MODE W")) {
                c.count = p.integer(1, "identity mode", 0, 999);
                c.number = p.number(2, "W");
            }
            break;
        case ScriptOp::Proportion:
            if (!p.expectArguments(2, 3, "NAME DELTA_CM [follow]")) break;
            c.path = std::string(p.word(1));
            c.number = p.number(2, "DELTA_CM");
            c.flag = p.arguments() == 3 && p.word(3) == "follow";
            if (p.arguments() == 3 && !c.flag) p.error = "proportion: '" + std::string(p.word(3)) + "' is not follow";
            break;
        case ScriptOp::RandomFace:
            if (!p.expectArguments(1, 2, "SEED [SIGMA]")) break;
            c.count = p.integer(1, "seed", 0, 2147483647);
            c.number = p.arguments() == 2 ? p.number(2, "SIGMA") : 1.0;
            if (!p.failed() && !(c.number >= 0 && c.number <= 3)) p.error = "random-face: sigma is outside 0 .. 3";
            break;
    }
}

}  // namespace

std::string_view scriptOpName(ScriptOp op) {
    for (const auto& [name, value] : kOps)
        if (value == op) return name;
    return "?";
}

std::string_view standardViewName(StandardView view) {
    for (const auto& [name, value] : kViews)
        if (value == view) return name;
    return "?";
}

Result<EditScript> parseEditScript(std::string_view text, const std::string& fileName) {
    EditScript script;
    script.fileName = fileName;
    std::string errors;
    int lineNumber = 0;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = trim(stripComment(text.substr(start, end - start)));
        start = end + 1;
        ++lineNumber;
        if (line.empty()) continue;
        std::vector<std::string_view> w = words(line);
        const std::string_view rest = trim(line.substr(w[0].size()));
        ScriptCommand command;
        command.line = lineNumber;
        bool known = false;
        for (const auto& [name, op] : kOps)
            if (w[0] == name) command.op = op, known = true;
        LineParser parser(std::move(w), rest);
        if (!known) {
            parser.error = "unknown command '" + std::string(parser.word(0)) +
                           "' (select, select-add, select-pixel, select-box, drag, move, set-weight, set-position, "
                           "mirror, undo, redo, save, screenshot, view, resize, wait-frames, expression, play, quit)";
        } else {
            parseCommand(parser, command);
        }
        if (parser.failed()) {
            if (!errors.empty()) errors += '\n';
            errors += fileName + ":" + std::to_string(lineNumber) + ": " + parser.error;
        } else {
            script.commands.push_back(std::move(command));
        }
    }
    if (!errors.empty()) return Error{errors};
    return script;
}

Result<EditScript> readEditScript(const std::string& path) {
    Result<std::string> text = readTextFile(path, 16u << 20);
    if (!text) return text.error();
    return parseEditScript(*text, path);
}

}  // namespace mf
