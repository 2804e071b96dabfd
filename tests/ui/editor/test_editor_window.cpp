// The editor window under Xvfb: drag, save, undo, mirror, screenshot, shaping, soft drags.

#include "core/edit/face_document.h"
#include "core/util/atomic_file.h"
#include "core/io/zsm.h"
#include "tests/ui/editor/editor_run.h"

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include <glm/geometric.hpp>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>

using namespace mf;
using namespace mf::test;
using Kind = ControlPointRef::Kind;

namespace {

// Every stored surface control point that differs between two models with the same nets.
std::set<std::tuple<int, int, int>> changedPoints(const SurfaceModel& a, const SurfaceModel& b) {
    std::set<std::tuple<int, int, int>> out;
    REQUIRE(a.features.size() == b.features.size());
    for (size_t s = 0; s < a.features.size(); ++s) {
        const Surface<double>& x = a.features[s].surface;
        const Surface<double>& y = b.features[s].surface;
        REQUIRE(x.controlPoints.size() == y.controlPoints.size());
        for (int i = 0; i < x.rows; ++i)
            for (int j = 0; j < x.cols; ++j)
                if (x.at(i, j) != y.at(i, j)) out.insert({int(s), i, j});
    }
    return out;
}

std::set<std::tuple<int, int, int>> surfaceCopies(const FaceDocument& document, int logical) {
    std::set<std::tuple<int, int, int>> out;
    for (const ControlPointRef& c : document.copies(logical))
        if (c.kind == Kind::Surface) out.insert({c.feature, c.row, c.col});
    return out;
}

}  // namespace

TEST_CASE("a drag in the editor changes the saved file exactly at the dragged point, and undo restores it",
          "[editor][xvfb]") {
    const auto dir = editorScratch("drag");
    const auto original = readTextFile((dir / "face.zsm").string());
    REQUIRE(original.ok());
    auto document = FaceDocument::open((dir / "face.zsm").string());
    REQUIRE(document.ok());
    // A point of the nose on a boundary it shares with another surface.
    int logical = -1;
    for (int l : document->logicalPointsOf(ModelKind::Surfaces, 16))
        if (surfaceCopies(*document, l).size() > 1 && logical < 0) logical = l;
    REQUIRE(logical >= 0);
    const auto copies = surfaceCopies(*document, logical);
    const auto [feature, row, col] = *copies.begin();
    const EditorRun run =
        runEditorScript(dir / "face.zsm",
                        "wait-frames 2\n"
                        "select surface " +
                            std::to_string(feature) + " " + std::to_string(row) + " " + std::to_string(col) +
                            "\n"
                            "drag 40 -25\n"
                            "save " +
                            (dir / "dragged.zsm").string() +
                            "\n"
                            "undo\n"
                            "save " +
                            (dir / "undone.zsm").string() +
                            "\n"
                            "quit\n");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    auto dragged = readZsm((dir / "dragged.zsm").string());
    REQUIRE(dragged.ok());
    CHECK(changedPoints(*document->surfaces(), *dragged) == copies);
    auto undone = readTextFile((dir / "undone.zsm").string());
    REQUIRE(undone.ok());
    CHECK(*undone == *original);
}

TEST_CASE("a mirrored drag moves the point and its mirror image", "[editor][xvfb]") {
    const auto dir = editorScratch("mirror");
    auto document = FaceDocument::open((dir / "face.zsm").string());
    REQUIRE(document.ok());
    // A point of the left eye region with a partner on the right.
    const int logical = document->logicalPoint({Kind::Surface, 8, 2, 2});
    const int partner = document->mirrorMap().mirrorOf(logical);
    REQUIRE(partner >= 0);
    REQUIRE(partner != logical);
    const EditorRun run = runEditorScript(dir / "face.zsm",
                                          "mirror on\n"
                                          "select surface 8 2 2\n"
                                          "drag 30 10\n"
                                          "save\n"
                                          "quit\n");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    auto saved = readZsm((dir / "face.zsm").string());
    REQUIRE(saved.ok());
    auto expected = surfaceCopies(*document, logical);
    expected.merge(surfaceCopies(*document, partner));
    CHECK(changedPoints(*document->surfaces(), *saved) == expected);
    // The partner moved by the mirror image of the point's displacement: x negated.
    const ControlPointRef p = document->copies(logical).front(), q = document->copies(partner).front();
    const glm::dvec3 d =
        cartesian(saved->features[size_t(p.feature)].surface.at(p.row, p.col)) - document->position(logical);
    const glm::dvec3 e =
        cartesian(saved->features[size_t(q.feature)].surface.at(q.row, q.col)) - document->position(partner);
    CHECK(glm::length(d) > 0.1);
    CHECK(e.x == Approx(-d.x).margin(1e-9));
    CHECK(e.y == Approx(d.y).margin(1e-9));
    CHECK(e.z == Approx(d.z).margin(1e-9));
}

TEST_CASE("an editor screenshot shows the face and the panels", "[editor][xvfb]") {
    const auto dir = editorScratch("screenshot");
    const std::string shot = (dir / "shot.png").string();
    const std::string resized = (dir / "resized.png").string();
    const EditorRun run =
        runEditorScript(dir / "face.zsm", "wait-frames 2\nscreenshot " + shot +
                                              "\nresize 960 600\nwait-frames 2\nscreenshot " + resized + "\nquit\n");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    const cv::Mat image = cv::imread(shot, cv::IMREAD_COLOR);  // BGR
    REQUIRE(image.cols == 1280);
    REQUIRE(image.rows == 720);
    // The face: skin-coloured pixels (R > G > B, bright) fill much of the centre.
    int skin = 0, centre = 0;
    for (int y = 200; y < 520; ++y)
        for (int x = 500; x < 780; ++x, ++centre) {
            const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
            skin += c[2] > 150 && c[2] > c[1] + 15 && c[1] > c[0];
        }
    CHECK(skin > centre / 3);
    // The panels: the features list on the left holds light text on a dark panel.
    int text = 0;
    for (int y = 40; y < 400; ++y)
        for (int x = 0; x < 290; ++x) {
            const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
            text += c[0] > 180 && c[1] > 180 && c[2] > 180;
        }
    CHECK(text > 500);
    // After a resize the swapchain is recreated at the new size.
    const cv::Mat small = cv::imread(resized, cv::IMREAD_COLOR);
    CHECK(small.cols == 960);
    CHECK(small.rows == 600);
}

TEST_CASE("expressions pose the face on the GPU in the editor, and a Live Link capture plays", "[editor][xvfb]") {
    const auto dir = editorScratch("expressions");
    // Control points hide while the face is posed; hidden from the start, both images show surfaces only.
    std::ofstream(dir / "editor.ini") << "show_control_points = false\n";
    const std::string neutral = (dir / "neutral.png").string(), open = (dir / "open.png").string();
    const std::string capture = std::string(MIMICFACE_ASSETS_DIR) + "/samples/livelink_all_blendshapes_sweep.csv";
    const EditorRun run = runEditorScript(dir / "face.zsm", "wait-frames 1\nscreenshot " + neutral +
                                                                "\nexpression jawOpen 1\nwait-frames 1\nscreenshot " +
                                                                open + "\nplay " + capture + "\nwait-frames 5\nquit\n");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    const cv::Mat a = cv::imread(neutral, cv::IMREAD_COLOR), b = cv::imread(open, cv::IMREAD_COLOR);
    REQUIRE(a.size() == b.size());
    // The chin moves down: pixels change below the mouth, not on the forehead.
    cv::Mat difference;
    cv::absdiff(a, b, difference);
    const double chin = cv::sum(difference(cv::Rect(560, 480, 160, 110)))[0];
    const double forehead = cv::sum(difference(cv::Rect(560, 150, 160, 60)))[0];
    CHECK(chin > 100 * 255);
    CHECK(forehead < chin / 20);
    CHECK(run.output.find("3660 frames") != std::string::npos);
}

TEST_CASE("the compute path's adaptive grid is re-planned finer when the camera zooms in", "[editor][xvfb]") {
    const auto dir = editorScratch("zoom");
    const EditorRun run = runEditorScript(dir / "face.zsm", "wait-frames 1\nzoom 3\nwait-frames 2\nquit\n");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    std::vector<int> grids;
    const std::regex planned("compute grid ([0-9]+) \\(");
    for (auto it = std::sregex_iterator(run.output.begin(), run.output.end(), planned); it != std::sregex_iterator(); ++it)
        grids.push_back(std::stoi((*it)[1]));
    REQUIRE(grids.size() == 2);
    CHECK(grids[0] == 17);  // about 10 px between samples at the framed default view (1280 x 720)
    // Three times closer: the samples must be about three times denser (engine/compute_grid.h's ladder).
    CHECK(grids[1] >= 41);
    CHECK(grids[1] <= 65);
}

TEST_CASE("the editor shapes the face as mimicface shape does, and a soft drag moves a neighbourhood",
          "[editor][xvfb][shape]") {
    const auto dir = editorScratch("shape");
    const EditorRun run = runEditorScript(dir / "face.zsm",
                                          "wait-frames 2\n"
                                          "identity 0 1\n"
                                          "proportion nose_width 0.5\n"
                                          "save " + (dir / "shaped.zsm").string() +
                                          "\n"
                                          "undo\nundo\n"
                                          "soft on\nsoft-radius 2\n"
                                          "select surface 16 6 4\n"
                                          "drag 0 40\n"
                                          "save " + (dir / "soft.zsm").string() + "\nquit\n");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    auto shaped = readZsm((dir / "shaped.zsm").string());
    REQUIRE(shaped.ok());
    // The same face through the command line.
    const std::string cli = "'" + std::string(MIMICFACE_EXE) + "' shape '" + (dir / "face.zsm").string() +
                            "' --identity 0=1 --proportion nose_width=0.5 --out '" + (dir / "cli.zsm").string() +
                            "' > /dev/null";
    REQUIRE(std::system(cli.c_str()) == 0);
    auto expected = readZsm((dir / "cli.zsm").string());
    REQUIRE(expected.ok());
    double largest = 0;
    for (size_t s = 0; s < shaped->features.size(); ++s)
        for (size_t k = 0; k < shaped->features[s].surface.controlPoints.size(); ++k)
            largest = std::max(largest, glm::distance(glm::dvec3(cartesian(shaped->features[s].surface.controlPoints[k])),
                                                      glm::dvec3(cartesian(expected->features[s].surface.controlPoints[k]))));
    CHECK(largest < 1e-9);
    // The soft drag moved the nose's neighbourhood, not one point.
    auto document = FaceDocument::open((dir / "face.zsm").string());
    auto soft = readZsm((dir / "soft.zsm").string());
    REQUIRE(document.ok());
    REQUIRE(soft.ok());
    CHECK(changedPoints(*document->surfaces(), *soft).size() > 10);
}
