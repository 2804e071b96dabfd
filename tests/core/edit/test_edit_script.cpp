#include "core/edit/edit_script.h"

#include <catch2/catch.hpp>

using namespace mf;
using Kind = ControlPointRef::Kind;

TEST_CASE("every command parses with its arguments and line number", "[edit][script]") {
    const char* text = R"(# a demo script
select surface 16 2 3
select curve cfNoseCentre 4   # by name
select-add surface sfLeftCheek 0 1

select-add curve 6 0
select-add pixel 10.5 20
select-add box 1 2 3 4
select-pixel 640 360
select-box 0 0 100.5 50
drag 20 -5
drag 1 2 axis z
move 0.5 -1 2e-1
set-weight 1.5
set-position -1 2 3
mirror on
mirror off
undo
redo
save
save out/face#2.zsm
screenshot shots/one.png
view 3q
resize 1280 720
wait-frames 3
quit
)";
    Result<EditScript> parsed = parseEditScript(text, "demo.txt");
    REQUIRE(parsed.ok());
    const std::vector<ScriptCommand>& c = parsed->commands;
    REQUIRE(c.size() == 24);
    CHECK(parsed->fileName == "demo.txt");
    CHECK(c[0].op == ScriptOp::Select);
    CHECK(c[0].line == 2);
    CHECK(c[0].point == ControlPointRef{Kind::Surface, 16, 2, 3});
    CHECK(c[1].point == ControlPointRef{Kind::Curve, cfNoseCentre, 0, 4});
    CHECK(c[2].op == ScriptOp::SelectAdd);
    CHECK(c[2].point == ControlPointRef{Kind::Surface, sfLeftCheek, 0, 1});
    CHECK(c[3].line == 6);  // the blank line counts
    CHECK(c[4].op == ScriptOp::SelectPixel);
    CHECK(c[4].addToSelection);
    CHECK(c[4].pixel == glm::dvec2(10.5, 20));
    CHECK(c[5].op == ScriptOp::SelectBox);
    CHECK(c[5].addToSelection);
    CHECK(c[5].pixel2 == glm::dvec2(3, 4));
    CHECK(c[6].op == ScriptOp::SelectPixel);
    CHECK_FALSE(c[6].addToSelection);
    CHECK(c[7].pixel2 == glm::dvec2(100.5, 50));
    CHECK(c[8].op == ScriptOp::Drag);
    CHECK(c[8].pixel == glm::dvec2(20, -5));
    CHECK(c[8].axis == AxisConstraint::None);
    CHECK(c[9].axis == AxisConstraint::Z);
    CHECK(c[10].vector == glm::dvec3(0.5, -1, 0.2));
    CHECK(c[11].number == 1.5);
    CHECK(c[12].op == ScriptOp::SetPosition);
    CHECK(c[12].vector == glm::dvec3(-1, 2, 3));
    CHECK(c[13].flag);
    CHECK_FALSE(c[14].flag);
    CHECK(c[15].op == ScriptOp::Undo);
    CHECK(c[16].op == ScriptOp::Redo);
    CHECK(c[17].op == ScriptOp::Save);
    CHECK(c[17].path.empty());
    CHECK(c[18].path == "out/face#2.zsm");  // '#' inside a word is no comment
    CHECK(c[19].path == "shots/one.png");
    CHECK(c[20].view == StandardView::ThreeQuarter);
    CHECK(c[21].width == 1280);
    CHECK(c[21].height == 720);
    CHECK(c[22].count == 3);
    CHECK(c[23].op == ScriptOp::Quit);
    CHECK(c[23].line == 26);
    CHECK(scriptOpName(ScriptOp::SelectAdd) == "select-add");
    CHECK(standardViewName(StandardView::ThreeQuarter) == "3q");
}

TEST_CASE("script errors name the file, the line and what is wrong, all are reported", "[edit][script]") {
    const char* text =
        "select surface 16 2\n"          // 1: too few
        "drag 10\n"                      // 2
        "\n"                             // 3
        "set-weight 0\n"                 // 4
        "set-weight nan\n"               // 5
        "fly 1 2\n"                      // 6
        "drag 1 2 axis w\n"              // 7
        "move 1 two 3\n"                 // 8
        "resize 0 10\n"                  // 9
        "mirror maybe\n"                 // 10
        "view side\n"                    // 11
        "select surface sfNoSuch 0 0\n"  // 12
        "screenshot\n"                   // 13
        "undo now\n"                     // 14
        "select pixel 1 2\n"             // 15: only select-add takes pixel
        "wait-frames -1\n";              // 16
    Result<EditScript> parsed = parseEditScript(text, "bad.txt");
    REQUIRE_FALSE(parsed.ok());
    const std::string& m = parsed.error().message;
    INFO(m);
    CHECK(m.find("bad.txt:1: select takes surface ID ROW COL, got 3 arguments") != std::string::npos);
    CHECK(m.find("bad.txt:2: drag takes DX DY [axis x|y|z], got 1 argument") != std::string::npos);
    CHECK(m.find("bad.txt:4: set-weight: weight '0' refused: weights must be finite and > 0") != std::string::npos);
    CHECK(m.find("bad.txt:5: set-weight: weight 'nan' refused") != std::string::npos);
    CHECK(m.find("bad.txt:6: unknown command 'fly'") != std::string::npos);
    CHECK(m.find("bad.txt:7: drag: axis 'w' is not x, y or z") != std::string::npos);
    CHECK(m.find("bad.txt:8: DY 'two' is not a finite number") != std::string::npos);
    CHECK(m.find("bad.txt:9: width 0 is out of range (1 .. 16384)") != std::string::npos);
    CHECK(m.find("bad.txt:10: mirror: 'maybe' is not on or off") != std::string::npos);
    CHECK(m.find("bad.txt:11: view: 'side' is not front, left, right, top or 3q") != std::string::npos);
    CHECK(m.find("bad.txt:12: surface ID 'sfNoSuch' is neither a number nor a feature name") != std::string::npos);
    CHECK(m.find("bad.txt:13: screenshot takes PATH") != std::string::npos);
    CHECK(m.find("bad.txt:14: undo takes no arguments, got 1 argument") != std::string::npos);
    CHECK(m.find("bad.txt:15: select: 'pixel' is not one of surface ID ROW COL or curve ID INDEX") !=
          std::string::npos);
    CHECK(m.find("bad.txt:16: frame count -1 is out of range") != std::string::npos);
    CHECK(std::count(m.begin(), m.end(), '\n') == 14);  // 15 errors, one per line
    CHECK(m.find("bad.txt:3:") == std::string::npos);
}

TEST_CASE("comments, blanks and CRLF line ends are ignored, a missing file is named", "[edit][script]") {
    Result<EditScript> parsed = parseEditScript("  # only a comment\r\n\t\r\nundo\t# trailing\r\nquit", "crlf.txt");
    REQUIRE(parsed.ok());
    REQUIRE(parsed->commands.size() == 2);
    CHECK(parsed->commands[0].line == 3);
    CHECK(parsed->commands[1].op == ScriptOp::Quit);
    CHECK(parseEditScript("", "empty.txt")->commands.empty());
    Result<EditScript> missing = readEditScript("/nonexistent/script.txt");
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.error().message.find("/nonexistent/script.txt") != std::string::npos);
}

TEST_CASE("the soft selection commands parse, and refuse a radius <= 0 and unknown falloffs", "[edit][script][soft]") {
    Result<EditScript> good =
        parseEditScript("soft on\nsoft-radius 1.5\nsoft-falloff sharp\nsoft-crosses-creases off\n", "soft.txt");
    REQUIRE(good.ok());
    REQUIRE(good->commands.size() == 4);
    CHECK(good->commands[0].op == ScriptOp::Soft);
    CHECK(good->commands[0].flag);
    CHECK(good->commands[1].number == 1.5);
    CHECK(good->commands[2].path == "sharp");
    CHECK_FALSE(good->commands[3].flag);
    Result<EditScript> bad = parseEditScript(
        "soft-radius 0\nsoft-radius -2\nsoft-radius nan\nsoft-falloff gaussian\nsoft maybe\nsoft-crosses-creases\n",
        "soft.txt");
    REQUIRE_FALSE(bad.ok());
    const std::string& m = bad.error().message;
    INFO(m);
    CHECK(m.find("soft.txt:1: soft-radius: radius '0' refused: it must be finite and > 0 cm") != std::string::npos);
    CHECK(m.find("soft.txt:2: soft-radius: radius '-2' refused") != std::string::npos);
    CHECK(m.find("soft.txt:3: soft-radius: radius 'nan' refused") != std::string::npos);
    CHECK(m.find("soft.txt:4: soft-falloff: 'gaussian' is not smooth, sphere, root, linear, sharp or constant") !=
          std::string::npos);
    CHECK(m.find("soft.txt:5: soft: 'maybe' is not on or off") != std::string::npos);
    CHECK(m.find("soft.txt:6: soft-crosses-creases takes on or off, got 0 arguments") != std::string::npos);
}
