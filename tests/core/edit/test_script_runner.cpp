#include "core/edit/script_runner.h"

#include "core/io/zsm.h"
#include "tests/core/edit/edit_test_support.h"

#include <catch2/catch.hpp>

using namespace mf;
using Kind = ControlPointRef::Kind;

namespace {

// The window's part, headless: a camera framing the face from a standard view (as frameBox does),
// a viewport, and a record of what the script asked for.
class FakeView : public ScriptView {
public:
    explicit FakeView(const FaceDocument& doc) : doc_(doc) { frame(); }

    ViewTransform viewTransform() const override {
        return ViewTransform(viewProjection_, Viewport{0, 0, width_, height_});
    }
    Status setView(StandardView view) override {
        view_ = view;
        frame();
        return {};
    }
    Status resize(int width, int height) override {
        width_ = width, height_ = height;
        frame();
        return {};
    }
    Status screenshot(const std::string& path) override {
        screenshots.push_back(path);
        return {};
    }
    Status renderFrames(int count) override {
        framesRendered += count;
        return {};
    }
    void modelChanged(const ChangedRanges& changes) override {
        uploads.merge(changes);
        ++uploadCalls;
    }
    void log(const std::string& line) override { lines.push_back(line); }

    std::vector<std::string> screenshots, lines;
    int framesRendered = 0, uploadCalls = 0;
    ChangedRanges uploads;
    StandardView view_ = StandardView::Front;

private:
    void frame() {
        glm::dvec3 lo(1e300), hi(-1e300);
        for (const glm::dvec3& p : doc_.logicalPositions()) lo = glm::min(lo, p), hi = glm::max(hi, p);
        const glm::dvec3 centre = (lo + hi) * 0.5;
        const double radius = glm::length(hi - lo) * 0.5, aspect = width_ / height_;
        glm::dvec3 direction(0, 0, 1), up(0, 1, 0);
        if (view_ == StandardView::Left) direction = {-1, 0, 0};
        if (view_ == StandardView::Right) direction = {1, 0, 0};
        if (view_ == StandardView::Top) direction = {0, 1, 0}, up = {0, 0, -1};
        if (view_ == StandardView::ThreeQuarter)
            direction = glm::normalize(glm::dvec3(std::sin(0.61), std::sin(0.26), std::cos(0.61)));
        const double halfFov = std::min(glm::radians(30.0), 2 * std::atan(std::tan(glm::radians(15.0)) * aspect)) / 2;
        const double distance = radius / std::sin(halfFov) / 0.9;
        viewProjection_ =
            test::vulkanViewProjection(centre + direction * distance, centre, aspect,
                                       std::max(distance - 2 * radius, distance * 0.01), distance + 2 * radius, up);
    }
    const FaceDocument& doc_;
    double width_ = 1280, height_ = 720;
    glm::dmat4 viewProjection_{1.0};
};

int sharedWithCurve(const FaceDocument& doc) {
    for (int l = 0; l < doc.logicalCount(); ++l) {
        int surfaces = 0, curves = 0;
        for (const ControlPointRef& ref : doc.copies(l)) ++(ref.kind == Kind::Surface ? surfaces : curves);
        if (surfaces >= 2 && curves >= 1 && doc.position(l).z > 0) return l;
    }
    return -1;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    size_t start = 0;
    while (start < text.size()) {
        const size_t end = text.find('\n', start);
        out.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

EditScript parse(const std::string& text, const std::string& name = "script.txt") {
    Result<EditScript> script = parseEditScript(text, name);
    INFO((script.ok() ? std::string() : script.error().message));
    REQUIRE(script.ok());
    return std::move(script).value();
}

}  // namespace

TEST_CASE("a whole script runs headless: select, drag, save, screenshot, undo, save", "[edit][runner]") {
    test::ScratchDir dir;
    FaceDocument doc = test::openGenericCopy(dir);
    const std::string originalZsm = test::readFile(dir.file("face.zsm"));
    const std::string originalZcm = test::readFile(dir.file("face.zcm"));
    EditHistory history(doc);
    Selection selection;
    FakeView view(doc);
    const int l = sharedWithCurve(doc);
    REQUIRE(l >= 0);
    const ControlPointRef grabbed = doc.copies(l)[0];
    const glm::dvec3 start = doc.position(l);
    const ScreenPoint startPixel = *view.viewTransform().project(start);

    ScriptRunner runner(
        parse("# drag one shared control point\n"
              "select surface " +
              std::to_string(grabbed.feature) + " " + std::to_string(grabbed.row) + " " + std::to_string(grabbed.col) +
              "\n"
              "drag 25 -10\n"
              "save\n"
              "screenshot " +
              dir.file("shot.png") +
              "\n"
              "wait-frames 2\n"
              "undo\n"
              "save\n"
              "quit\n"
              "redo\n"),
        history, selection, view);
    Result<ScriptStep> first = runner.step();
    REQUIRE(first.ok());
    CHECK(first->state == ScriptState::WaitFrames);
    CHECK(first->frames == 2);
    CHECK(runner.nextCommand() == 5);
    CHECK(view.screenshots == std::vector<std::string>{dir.file("shot.png")});
    CHECK(history.undoDepth() == 1);  // the drag's four cursor events are one step
    CHECK(view.uploadCalls == 4);
    CHECK(view.uploads.pointCount() == static_cast<int>(doc.copies(l).size()));

    // The dragged point is 25 pixels right and 10 up on screen, at the same depth.
    const ScreenPoint moved = *view.viewTransform().project(doc.position(l));
    CHECK(glm::length(moved.pixel - (startPixel.pixel + glm::dvec2(25, -10))) <= 1e-9);
    CHECK(std::abs(moved.depth - startPixel.depth) <= 1e-12);

    // The saved files differ from the originals exactly at the copies of that point.
    const std::string savedZsm = test::readFile(dir.file("face.zsm"));
    const std::string savedZcm = test::readFile(dir.file("face.zcm"));
    std::vector<std::string> expectedZsm, expectedZcm, gotZsm, gotZcm;
    for (const ControlPointRef& ref : doc.copies(l))
        if (ref.kind == Kind::Surface)
            expectedZsm.push_back(test::zsmPointPrefix(ref.feature, ref.row, ref.col));
        else
            expectedZcm.push_back(test::zcmPointPrefix(ref.feature, ref.col));
    const auto zsmLines = lines(savedZsm), zcmLines = lines(savedZcm);
    // Each differing line as the expected prefix it starts with (or whole, failing the comparison).
    auto asPrefix = [](const std::string& line, const std::vector<std::string>& prefixes) {
        for (const std::string& p : prefixes)
            if (line.rfind(p, 0) == 0) return p;
        return line;
    };
    for (size_t i : test::differingLines(originalZsm, savedZsm)) gotZsm.push_back(asPrefix(zsmLines[i], expectedZsm));
    for (size_t i : test::differingLines(originalZcm, savedZcm)) gotZcm.push_back(asPrefix(zcmLines[i], expectedZcm));
    std::sort(expectedZsm.begin(), expectedZsm.end());
    std::sort(gotZsm.begin(), gotZsm.end());
    std::sort(expectedZcm.begin(), expectedZcm.end());
    std::sort(gotZcm.begin(), gotZcm.end());
    CHECK(gotZsm == expectedZsm);
    CHECK(gotZcm == expectedZcm);
    // ... and hold the dragged position (the writer's numbers read back exactly).
    Result<SurfaceModel> reread = readZsm(dir.file("face.zsm"));
    REQUIRE(reread.ok());
    CHECK(cartesian(reread->features[static_cast<size_t>(grabbed.feature)].surface.at(grabbed.row, grabbed.col)) ==
          doc.position(l));

    // Then undo and save: the original bytes; quit stops before the redo.
    Result<ScriptStep> second = runner.step();
    REQUIRE(second.ok());
    CHECK(second->state == ScriptState::Quit);
    CHECK(test::readFile(dir.file("face.zsm")) == originalZsm);
    CHECK(test::readFile(dir.file("face.zcm")) == originalZcm);
    CHECK(doc.position(l) == start);
    CHECK(history.canRedo());
    CHECK(view.lines.size() == 6);  // wait-frames and quit log nothing
    CHECK(view.lines[1].rfind("script.txt:3: drag: moved 1 control point by (", 0) == 0);
}

TEST_CASE("with mirror on, a scripted drag moves both sides", "[edit][runner]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    Selection selection;
    FakeView view(doc);
    const int l = doc.logicalPoint({Kind::Surface, sfLeftCheek, 12, 8});
    const int m = doc.mirrorMap().mirrorOf(l);
    REQUIRE(m >= 0);
    const glm::dvec3 pl = doc.position(l), pm = doc.position(m);
    ScriptRunner runner(parse("mirror on\nselect surface sfLeftCheek 12 8\ndrag 30 12\nmirror off\n"), history,
                        selection, view);
    Result<ScriptState> done = runner.runAll();
    REQUIRE(done.ok());
    CHECK(*done == ScriptState::Finished);
    const glm::dvec3 dl = doc.position(l) - pl, dm = doc.position(m) - pm;
    CHECK(glm::length(dl) > 0.1);
    CHECK(dm.x == Approx(-dl.x).epsilon(1e-12));
    CHECK(dm.y == Approx(dl.y).epsilon(1e-12));
    CHECK(dm.z == Approx(dl.z).margin(1e-12));
    CHECK_FALSE(history.mirrorEnabled());
    CHECK(history.undoDescription() == "drag 2 points");
}

TEST_CASE("a scripted soft drag moves the neighbourhood, one undo step", "[edit][runner][soft]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    Selection selection;
    FakeView view(doc);
    const int l = doc.logicalPoint({Kind::Surface, sfLeftCheek, 12, 8});
    const std::vector<glm::dvec3> before = doc.logicalPositions();
    ScriptRunner runner(
        parse("soft on\nsoft-radius 2\nsoft-falloff linear\nselect surface sfLeftCheek 12 8\ndrag 30 12\n"), history,
        selection, view);
    Result<ScriptState> done = runner.runAll();
    REQUIRE(done.ok());
    int moved = 0;
    for (int p = 0; p < doc.logicalCount(); ++p)
        if (doc.position(p) != before[static_cast<size_t>(p)]) ++moved;
    CHECK(moved > 20);
    CHECK(glm::length(doc.position(l) - before[static_cast<size_t>(l)]) > 0.1);
    CHECK(history.undoDepth() == 1);
    CHECK(history.softSelection().radius == 2.0);
    CHECK(history.softSelection().falloff == Falloff::Linear);
    ScriptRunner zero(parse("soft-radius 1\n", "r.txt"), history, selection, view);
    REQUIRE(zero.runAll().ok());
}

TEST_CASE("select-pixel and select-box pick through the view's camera", "[edit][runner]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    Selection selection;
    FakeView view(doc);
    const ViewTransform camera = view.viewTransform();
    const std::vector<glm::dvec3> positions = doc.logicalPositions();
    // A point that is the front-most near its own pixel (the nose tip region is in front of all).
    int target = -1;
    for (int l = 0; l < doc.logicalCount() && target < 0; ++l)
        if (pickNearestPoint(camera, camera.project(positions[static_cast<size_t>(l)])->pixel, positions, 8.0) == l)
            target = l;
    REQUIRE(target >= 0);
    const glm::dvec2 pixel = camera.project(positions[static_cast<size_t>(target)])->pixel;
    const std::string pick = "select-pixel " + std::to_string(pixel.x) + " " + std::to_string(pixel.y) + "\n";
    ScriptRunner runner(parse(pick + "select-add box 0 0 1280 720\nselect-box 0 0 1 1\n"), history, selection, view);
    Result<ScriptStep> step = runner.execute(runner.script().commands[0]);
    REQUIRE(step.ok());
    REQUIRE(selection.size() == 1);
    CHECK(selection.active()->logical == target);
    REQUIRE(runner.execute(runner.script().commands[1]).ok());
    CHECK(selection.size() == static_cast<int>(pointsInRectangle(camera, {0, 0}, {1280, 720}, positions).size()));
    CHECK(selection.size() > doc.logicalCount() / 2);  // the framed face is on screen
    REQUIRE(runner.execute(runner.script().commands[2]).ok());
    CHECK(selection.empty());  // nothing in the corner pixel: a box may select nothing

    ScriptRunner miss(parse("select-pixel 1 1\n"), history, selection, view);
    CHECK(miss.runAll().error().message == "script.txt:1: select-pixel: no control point within 8 pixels of (1, 1)");
}

TEST_CASE("a failing command stops the script and names its line", "[edit][runner]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    Selection selection;
    FakeView view(doc);
    ScriptRunner runner(parse("select surface 16 0 0\n\nselect surface 99 0 0\nundo\n", "s.txt"), history, selection,
                        view);
    Result<ScriptState> result = runner.runAll();
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().message == "s.txt:3: select: no control point surface 99 (0,0) in this face");
    CHECK(runner.nextCommand() == 1);  // stays at the failed command

    Selection empty;
    ScriptRunner noSelection(parse("drag 1 1\n", "d.txt"), history, empty, view);
    CHECK(noSelection.runAll().error().message == "d.txt:1: drag: nothing is selected (select control points first)");
    ScriptRunner nothing(parse("undo\n", "u.txt"), history, selection, view);
    CHECK(nothing.runAll().error().message == "u.txt:1: undo: nothing to undo");
    ScriptRunner badSave(parse("save out.obj\n", "v.txt"), history, selection, view);
    CHECK(badSave.runAll().error().message.find("v.txt:1: save: out.obj: save a surface model as .zsm") == 0);

    // The window commands reach the view.
    ScriptRunner window(
        parse("view top\nresize 640 480\nwait-frames 5\nset-weight 2\nset-position 1 2 3\nmove 1 0 0\n"), history,
        selection, view);
    REQUIRE(window.runAll().ok());
    CHECK(view.view_ == StandardView::Top);
    CHECK(view.viewTransform().viewport().width == 640);
    CHECK(view.framesRendered == 5);
    const int active = selection.active()->logical;
    CHECK(doc.weight(active) == 2.0);
    CHECK(glm::length(doc.position(active) - glm::dvec3(2, 2, 3)) <= 1e-14);
}
