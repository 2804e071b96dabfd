// mimicface bench shape: shaping a face as the editor does it, headless, at 1280 x 720 on the
// editor's default view (the compute path at its adaptive grid for the front view): a soft drag's
// update and a shape slider's change, each from the edit to the frame that shows it, finished; and
// the two ways the GPU can carry the identity: baked into the base net on change (what the
// editor does: a shaped face is the document) or blended every frame as 100 more morph targets.

#include "core/edit/shape_editor.h"
#include "core/io/expression_file.h"
#include "core/model/expression_pose.h"
#include "core/util/statistics.h"
#include "engine/scene.h"
#include "ui/bench_support.h"
#include "ui/cli/args.h"
#include "ui/cli/json.h"
#include "ui/commands.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace mf::cli {
namespace {

using Clock = std::chrono::steady_clock;

std::string assetsDir() {
    return std::filesystem::path(MIMICFACE_GENERIC_FACE_ZSM).parent_path().string();
}

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The document's changed control points into the scene, as the editor's changed() does.
void upload(Scene& scene, const FaceDocument& document, const ChangedRanges& changes) {
    for (const IndexRange& r : changes.surfaces()) {
        const Surface<double>& s = document.surfaces()->features[size_t(r.feature)].surface;
        (void)scene.updateControlPoints(r.feature, r.first, std::span(s.controlPoints).subspan(size_t(r.first), size_t(r.count)));
    }
}

// Times `edit` (which returns the changes) through to the finished frame that shows it.
template <class Edit>
double editToFrame(Scene& scene, const SceneView& view, const FaceDocument& document, Edit edit) {
    const auto start = Clock::now();
    upload(scene, document, take(edit()));
    (void)take(scene.renderFrame(view));
    scene.finish();
    return msSince(start);
}

double frameMs(Scene& scene, const SceneView& view) {
    const auto start = Clock::now();
    (void)take(scene.renderFrame(view));
    scene.finish();
    return msSince(start);
}

// The logical point of the left cheek's middle and the soft radius (cm) that moves about `points`.
std::pair<int, double> softTarget(EditHistory& history, int points) {
    const FaceDocument& document = history.document();
    const Surface<double>& cheek = document.surfaces()->features[10].surface;
    const int target = document.logicalPoint({ControlPointRef::Kind::Surface, 10, cheek.rows / 2, cheek.cols / 2});
    double lo = 0.1, hi = 10.0;
    for (int k = 0; k < 30; ++k) {
        const double r = (lo + hi) / 2;
        (void)history.setSoftSelection({true, r, Falloff::Smooth, false});
        (history.movedPoints(std::vector<int>{target}).size() < size_t(points) ? lo : hi) = r;
    }
    return {target, hi};
}

}  // namespace

int benchShape(CommandArgs args) {
    bool json = false;
    std::string device, framesText = "20";
    ArgParser parser("bench shape",
                     "Shaping a face as the editor does, headless at 1280 x 720 on its default view (the compute\n"
                     "path at its adaptive grid): a soft drag's update of about 500 control points and a shape\n"
                     "slider's change (a proportion held, so all 100 identity weights change), each from the edit\n"
                     "to the finished frame that shows it; and the identity on the GPU baked into the base net on\n"
                     "change against blended every frame as 100 more morph targets (frame times with every\n"
                     "expression unit at 0.5). Medians over --frames (default 20).");
    parser.flag("json", "print one JSON object", &json);
    parser.option("frames", "N", "timed edits or frames per figure, 5 to 1000 (default 20)", &framesText);
    parser.option("device", "NAME|INDEX", "Vulkan device (default: MIMICFACE_DEVICE, else the best GPU)", &device);
    if (auto exit = parser.parse(args)) return *exit;
    const int frames = static_cast<int>(parseInteger(framesText, "--frames", 5, 1000));

    const ShapeSpace space = take(loadShapeSpace(assetsDir()));
    FaceDocument document = take(FaceDocument::open(MIMICFACE_GENERIC_FACE_ZSM));
    EditHistory history(document);
    ShapeEditor shaper = take(ShapeEditor::create(space, document));
    const ExpressionSet expressions = take(readExpressions(assetsDir() + "/expressions.zex", *document.surfaces()));

    auto context = take(Context::create({false, device, true}));
    auto scene = take(Scene::createOffscreen(*context, 1280, 720, 1));
    const std::vector<Surface<double>> surfaces = surfacesOf(*document.surfaces());
    check(scene->setSurfaces(surfaces));
    SceneView view;
    view.camera = scene->framing(View::Front);
    const auto [lo, hi] = controlPointBounds(std::span<const Surface<double>>(surfaces));
    const float pixels = pixelsPerUnit(view.camera, glm::vec3((lo + hi) * 0.5), 720.0f);
    check(scene->setComputeGrid(scene->adaptiveComputeGrid(pixels, kDefaultComputeEdgePixels)));
    (void)frameMs(*scene, view);  // warm-up: pipelines, the first evaluation

    // A soft drag: the neighbourhood found once at its start, each update moves it.
    const auto [target, radius] = softTarget(history, 500);
    const size_t softPoints = history.movedPoints(std::vector<int>{target}).size();
    check(history.beginDrag(std::vector<int>{target}));
    std::vector<double> soft;
    for (int k = 0; k < frames; ++k)
        soft.push_back(editToFrame(*scene, view, document, [&] { return history.updateDrag({0, 0.01 * (k + 1), 0}); }));
    history.endDrag();
    (void)history.setSoftSelection({false, radius, Falloff::Smooth, false});

    // A shape slider: nose width in steps of 0.02 cm, the other measurements held.
    check(shaper.beginDrag(history));
    std::vector<double> slider;
    for (int k = 0; k < frames; ++k)
        slider.push_back(editToFrame(*scene, view, document, [&, k] {
            return shaper.dragProportion(history, space.proportions.findMeasurement("nose_width"), 0.02 * (k + 1), true);
        }));
    upload(*scene, document, shaper.endDrag(history));

    // The identity on the GPU: baked (53 expression morph targets over the shaped base) against
    // blended (153 targets, the identity weights set every frame as playback would).
    std::vector<DeltaNet> targets = concatenatedDeltas(expressions);
    check(scene->setMorphTargets(targets));
    std::vector<double> weights(targets.size(), 0.5);
    std::vector<double> baked, blended;
    for (int k = 0; k < frames; ++k) {
        weights[0] = k % 2 ? 0.5 : 0.55;  // a new pose every frame
        check(scene->setWeights(weights));
        baked.push_back(frameMs(*scene, view));
    }
    const std::vector<DeltaNet> identity = concatenatedDeltas(space.identity.units());
    targets.insert(targets.end(), identity.begin(), identity.end());
    check(scene->setMorphTargets(targets));
    weights.resize(targets.size(), 0.0);
    const std::vector<double> w = randomIdentityWeights(1, 1.0, space.identity.modes());
    std::copy(w.begin(), w.end(), weights.end() - static_cast<long>(w.size()));
    for (int k = 0; k < frames; ++k) {
        weights[0] = k % 2 ? 0.5 : 0.55;
        check(scene->setWeights(weights));
        blended.push_back(frameMs(*scene, view));
    }

    const double softMs = median(soft), sliderMs = median(slider), bakedMs = median(baked), blendedMs = median(blended);
    if (json) {
        JsonWriter out;
        out.beginObject().key("benchmark").value("shape").key("device").value(context->deviceName());
        out.key("grid").value(scene->computeGrid()).key("frames").value(frames);
        out.key("soft_drag_points").value(static_cast<long long>(softPoints)).key("soft_radius_cm").value(radius);
        out.key("soft_drag_edit_to_frame_ms").value(softMs);
        out.key("slider_edit_to_frame_ms").value(sliderMs);
        out.key("identity_baked_frame_ms").value(bakedMs).key("identity_blended_frame_ms").value(blendedMs);
        writeMachine(out);
        std::puts(out.endObject().str().c_str());
        return 0;
    }
    std::printf("bench shape on %s, grid %d, medians of %d\n", context->deviceName().c_str(), scene->computeGrid(),
                frames);
    std::printf("  soft drag, %zu points (radius %.2f cm): %.2f ms edit to finished frame\n", softPoints, radius,
                softMs);
    std::printf("  shape slider (nose width, others held): %.2f ms edit to finished frame\n", sliderMs);
    std::printf("  identity baked: %.2f ms per frame (53 morph targets); blended: %.2f ms (153)\n", bakedMs, blendedMs);
    return 0;
}

}  // namespace mf::cli
