// mimicface render: a headless render of a surface model to PNG (no display needed), optionally
// posed with expression units (blended on the CPU for this one frame: core/model/expression_pose.h,
// the formula the GPU's MorphBlender uses for playback).

#include "core/io/expression_file.h"
#include "core/edit/face_document.h"
#include "core/io/png_writer.h"
#include "core/io/zcm.h"
#include "core/io/zsm.h"
#include "core/model/expression_pose.h"
#include "engine/scene.h"
#include "ui/cli/args.h"
#include "ui/commands.h"
#include "ui/expression_args.h"
#include "ui/editor/scene_overlay.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <vector>

namespace mf::cli {
namespace {

struct Size {
    int width, height;
};

// What the options ask for.
struct RenderRequest {
    int width = 1280, height = 720;
    View view = View::Front;
    Tessellation tessellation;
    float wireframePixels = 0.0f;
    bool drawSurfaces = true;
    bool computePath = false;  // the compute evaluator's grids instead of tessellation
    int computeGrid = 65;
    std::vector<LineVertex> lines, points;  // curves, nets, control points, axes
    LineStyle lineStyle;
};

// One frame of the surfaces as asked, MSAA 4x, read back.
Result<RenderedImage> renderImage(Context& context, std::span<const Surface<double>> surfaces,
                                  const RenderRequest& request) {
    auto scene = Scene::createOffscreen(context, request.width, request.height, 4);
    if (!scene) return scene.error();
    if (Status s = (*scene)->setSurfaces(surfaces); !s) return s.error();
    SceneView view;
    view.camera = (*scene)->framing(request.view);
    view.path = request.computePath ? SurfacePath::Compute : SurfacePath::Tessellation;
    if (request.computePath)
        if (Status s = (*scene)->setComputeGrid(request.computeGrid); !s) return s.error();
    view.tessellation = request.tessellation;
    view.wireframePixels = request.wireframePixels;
    view.drawSurfaces = request.drawSurfaces;
    view.lines = request.lines;
    view.points = request.points;
    view.lineStyle = request.lineStyle;
    FrameRequest frame;
    frame.readPixels = true;
    auto drawn = (*scene)->renderFrame(view, frame);
    if (!drawn) return drawn.error();
    return std::move(drawn->image);
}

Size parseSize(const std::string& text) {
    const size_t x = text.find('x');
    if (x == std::string::npos) throw UsageError("--size: expected WxH, got '" + text + "'");
    return {static_cast<int>(parseInteger(text.substr(0, x), "--size width", 16, 8192)),
            static_cast<int>(parseInteger(text.substr(x + 1), "--size height", 16, 8192))};
}

// "surfaces,curves,net": what the image shows, as the editor's view options.
ViewSettings parseShowList(const std::string& text) {
    ViewSettings v;
    v.showSurfaces = v.showCurves = v.showControlNet = v.showControlPoints = v.showAxes = v.wireframe = false;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t end = std::min(text.find(',', start), text.size());
        const std::string item = text.substr(start, end - start);
        bool* flag = item == "surfaces" ? &v.showSurfaces
                     : item == "curves" ? &v.showCurves
                     : item == "net"    ? &v.showControlNet
                     : item == "points" ? &v.showControlPoints
                     : item == "axes"   ? &v.showAxes
                     : item == "wire"   ? &v.wireframe
                                        : nullptr;
        if (!flag) throw UsageError("--show: '" + item + "' is not surfaces, curves, net, points, axes or wire");
        *flag = true;
        start = end + 1;
    }
    return v;
}

}  // namespace

int runRender(CommandArgs args) {
    std::string modelPath, out, size = "1280x720", view = "3q", tess = "16", device, wire, expression,
                                expressionsPath = MIMICFACE_EXPRESSIONS, show = "surfaces", path = "tess", grid = "65";
    bool validate = false;
    ArgParser parser("render",
                     "Renders a ZSM surface model headless (no display needed) with the Vulkan tessellation\n"
                     "pipeline to a PNG, and prints its path. MODEL defaults to the generic face,\n" +
                         std::string(MIMICFACE_GENERIC_FACE_ZSM) + ".");
    parser.positional("MODEL", "a .zsm surface model (default: the generic face)", &modelPath, false);
    parser.option("out", "FILE.png", "the image to write (required)", &out);
    parser.option("size", "WxH", "image size in pixels (default 1280x720)", &size);
    parser.option("view", "front|left|right|top|3q", "camera (default 3q)", &view);
    parser.option("tess", "N|adaptive", "tessellation: fixed level 1..64 (default 16) or adaptive", &tess);
    parser.option("wire", "PIXELS", "overlay the tessellation wireframe, lines this wide", &wire);
    parser.option("show", "LIST",
                  "what to draw, comma-separated: surfaces, curves (the .zcm beside MODEL), net, points, axes, wire\n"
                  "(default surfaces)",
                  &show);
    parser.option("path", "tess|compute", "tessellation shaders (default) or the compute evaluator's grids", &path);
    parser.option("grid", "N", "compute path: about N x N vertices per surface, even in arc length, 2..257 (default 65)", &grid);
    parser.option("device", "NAME|INDEX", "Vulkan device (default: MIMICFACE_DEVICE, else the best GPU)", &device);
    parser.flag("validate", "enable the Vulkan validation layers and report their messages", &validate);
    parser.option("expression", "NAME=W,...",
                  "pose the face: expression units (or ARKit names) with weights, e.g. jawOpen=0.8,mouthSmile_L=0.5",
                  &expression);
    parser.option("expressions", "FILE",
                  "the model's expression units (default " + std::string(MIMICFACE_EXPRESSIONS) + ")",
                  &expressionsPath);
    if (auto exit = parser.parse(args)) return *exit;

    RenderRequest request;
    ViewSettings overlay;
    std::vector<ExpressionWeight> weights;
    if (out.empty()) throw UsageError("--out FILE.png is required");
    const Size s = parseSize(size);
    request.width = s.width;
    request.height = s.height;
    auto v = parseView(view);
    if (!v) throw UsageError("--view: " + v.error().message);
    request.view = *v;
    request.tessellation.fixedLevel =
        tess == "adaptive" ? 0 : static_cast<int>(parseInteger(tess, "--tess", 1, 64));
    if (!wire.empty()) request.wireframePixels = static_cast<float>(parseDouble(wire, "--wire"));
    overlay = parseShowList(show);
    request.drawSurfaces = overlay.showSurfaces;
    if (overlay.wireframe && wire.empty()) request.wireframePixels = 1.0f;
    if (path != "tess" && path != "compute") throw UsageError("--path: '" + path + "' is not tess or compute");
    request.computePath = path == "compute";
    request.computeGrid = static_cast<int>(parseInteger(grid, "--grid", 2, 257));
    if (parser.given("expression")) weights = parseExpressionWeights(expression);
    if (parser.given("expressions") && !parser.given("expression"))
        throw UsageError("--expressions needs --expression");
    if (modelPath.empty()) {
        modelPath = MIMICFACE_GENERIC_FACE_ZSM;
        if (!std::filesystem::exists(modelPath))
            throw Failure("the generic face " + modelPath + " does not exist yet; give a MODEL.zsm");
    }
    auto model = readZsm(modelPath);
    if (!model) throw Failure(model.error().message);
    if (!weights.empty()) {
        auto posed = poseWithExpressions(*model, expressionsPath, weights);
        if (!posed) throw Failure(posed.error().message);
        model = std::move(*posed);
        std::printf("posed with %zu expression weights (CPU blend)\n", weights.size());
    }
    const std::vector<Surface<double>> surfaces = surfacesOf(*model);
    if (overlay.showCurves || overlay.showControlNet || overlay.showControlPoints || overlay.showAxes) {
        // The curve model beside the surface model, as the editor opens it.
        std::optional<CurveModel> curves;
        if (overlay.showCurves) {
            const std::filesystem::path zcm = std::filesystem::path(modelPath).replace_extension(".zcm");
            auto read = readZcm(zcm.string());
            if (!read) throw Failure("--show curves: " + read.error().message);
            curves = std::move(*read);
        }
        auto document = FaceDocument::fromModels(*model, curves);
        if (!document) throw Failure(document.error().message);
        const std::vector<char> all(size_t(document->logicalCount()), 1);
        OverlayGeometry g = buildOverlay(*document, Selection{}, overlay, all, -1, -1, -1);
        request.lines = std::move(g.lines);
        request.points = std::move(g.points);
        request.lineStyle.lineWidth = 1.5f;
        request.lineStyle.pointSize = 4.0f;
    }

    auto context = Context::create({validate, device, true});
    if (!context) throw Failure(context.error().message);
    std::printf("device: %s\n", (*context)->deviceName().c_str());
    auto image = renderImage(**context, surfaces, request);
    if (!image) throw Failure(image.error().message);
    check(writePng(out, image->width, image->height, image->rgba));
    if (validate) {
        const ValidationReport& report = (*context)->validation();
        for (const std::string& m : report.messages) std::fprintf(stderr, "validation: %s\n", m.c_str());
        std::printf("validation: %d errors, %d warnings\n", report.errors, report.warnings);
        if (report.errors > 0) return 1;
    }
    std::printf("%s\n", out.c_str());
    return 0;
}

}  // namespace mf::cli
