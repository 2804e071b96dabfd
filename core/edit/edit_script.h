#pragma once
// Edit scripts for `mimicface edit --script FILE`: one command per line, words separated by
// blanks; blank lines and `#` comments (whole lines or after a command) are ignored.
//
//   select surface ID ROW COL       select one control point (ID: number or name, e.g. 16 or sfNose)
//   select curve ID INDEX           (ID: e.g. 6 or cfNoseCentre)
//   select-add surface ID ROW COL   add to the selection; also `select-add curve ID INDEX`,
//   select-add pixel X Y            `select-add pixel X Y`, `select-add box X0 Y0 X1 Y1`
//   select-pixel X Y                the control point nearest the window pixel (picking)
//   select-box X0 Y0 X1 Y1          every control point in the pixel rectangle
//   drag DX DY [axis x|y|z]         drag the selection by DX, DY screen pixels (view plane)
//   move DX DY DZ                   move the selection by a world displacement
//   set-weight W                    W finite and > 0
//   set-position X Y Z              the active point to a world position
//   mirror on|off
//   soft on|off                     soft selection (core/edit/soft_selection.h)
//   soft-radius CM                  its radius, finite and > 0
//   soft-falloff smooth|sphere|root|linear|sharp|constant
//   soft-crosses-creases on|off     whether the falloff crosses the mouth line and eye openings
//   identity MODE W                 an identity weight (core/edit/shape_editor.h), modes 0 .. 999
//   proportion NAME DELTA_CM [follow]   a named measurement changed, the others held (or following)
//   random-face SEED [SIGMA]        identity weights from N(0, SIGMA^2), SIGMA 0 .. 3 (default 1)
//   undo | redo
//   save [PATH]                     no PATH: both models to their paths; PATH.zsm / PATH.zcm: that
//                                   model, whose path becomes PATH (save as)
//   screenshot PATH
//   view front|left|right|top|3q
//   resize W H                      window size in pixels, 1 .. 16384
//   wait-frames N                   render N frames (0 .. 100000) before the next command
//   quit
//
// Parsing only checks the syntax and ranges that need no document (a feature name must be one of
// the tables' names; indices are checked when the script runs). Errors name "FILE:LINE: what is
// wrong"; all of them are reported, one per line of the Error's message.

#include "core/edit/view_math.h"
#include "core/model/shared_points.h"
#include "core/util/result.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace mf {

// The standard views of engine/camera.h's View, named here because core may not include engine.
enum class StandardView { Front, Left, Right, Top, ThreeQuarter };

enum class ScriptOp {
    Select,       // point
    SelectAdd,    // point
    SelectPixel,  // pixel; addToSelection
    SelectBox,    // pixel, pixel2; addToSelection
    Drag,         // pixel (the delta), axis
    Move,         // vector
    SetWeight,    // number
    SetPosition,  // vector
    Mirror,       // flag
    Soft,         // flag
    SoftRadius,   // number
    SoftFalloff,  // path (the falloff's name)
    SoftCrossesCreases,  // flag
    Identity,     // count (the mode), number (the weight)
    Proportion,   // path (the measurement's name), number (the change in cm), flag (follow)
    RandomFace,   // count (the seed), number (sigma)
    Undo,
    Redo,
    Save,        // path (may be empty)
    Screenshot,  // path
    View,        // view
    Zoom,        // number (the factor: > 1 moves closer)
    Resize,      // width, height
    WaitFrames,  // count
    Expression,  // path (the unit's name), number (its weight)
    Play,        // path (a Live Link CSV to import first; may be empty)
    Quit,
};

struct ScriptCommand {
    ScriptOp op = ScriptOp::Quit;
    int line = 0;  // 1-based line in the script file
    ControlPointRef point;
    bool addToSelection = false;
    glm::dvec2 pixel{0.0}, pixel2{0.0};
    AxisConstraint axis = AxisConstraint::None;
    glm::dvec3 vector{0.0};
    double number = 0.0;
    bool flag = false;
    std::string path;
    StandardView view = StandardView::Front;
    int width = 0, height = 0;
    int count = 0;
};

struct EditScript {
    std::string fileName;  // as given, for messages
    std::vector<ScriptCommand> commands;
};

Result<EditScript> parseEditScript(std::string_view text, const std::string& fileName);
Result<EditScript> readEditScript(const std::string& path);  // refuses files over 16 MiB

// The script's spelling of a command and a view ("select-add", "3q"), for messages.
std::string_view scriptOpName(ScriptOp op);
std::string_view standardViewName(StandardView view);

}  // namespace mf
