// mimicface shape and mimicface random-face: a face moved through the identity space
// (core/model/identity_space.h): identity weights set, proportions changed at the least prior cost,
// or weights drawn at random; written as ZSM (and the ZCM beside it).

#include "core/edit/shape_editor.h"
#include "ui/cli/args.h"
#include "ui/cli/json.h"
#include "ui/commands.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace mf::cli {
namespace {

std::string assetsDir() {
    return std::filesystem::path(MIMICFACE_GENERIC_FACE_ZSM).parent_path().string();
}

// "0=1,5=-0.5": identity modes (0 .. modes-1) and their weights.
std::vector<std::pair<int, double>> parseIdentityWeights(const std::string& text, int modes) {
    std::vector<std::pair<int, double>> out;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = std::min(text.find(',', start), text.size());
        const std::string item = text.substr(start, comma - start);
        const size_t eq = item.find('=');
        if (eq == std::string::npos) throw UsageError("--identity: expected MODE=WEIGHT, got '" + item + "'");
        const int mode = static_cast<int>(parseInteger(item.substr(0, eq), "--identity mode", 0, modes - 1));
        out.emplace_back(mode, parseDouble(item.substr(eq + 1), "--identity weight of mode " + std::to_string(mode)));
        start = comma + 1;
    }
    return out;
}

// "nose_width=0.5,jaw_width=-0.3": measurements of the proportion file and their changes in cm.
std::vector<std::pair<int, double>> parseProportionChanges(const std::string& text, const Proportions& proportions) {
    std::vector<std::pair<int, double>> out;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = std::min(text.find(',', start), text.size());
        const std::string item = text.substr(start, comma - start);
        const size_t eq = item.find('=');
        if (eq == std::string::npos) throw UsageError("--proportion: expected NAME=DELTA_CM, got '" + item + "'");
        const std::string name = item.substr(0, eq);
        const int m = proportions.findMeasurement(name);
        if (m < 0) {
            std::string names;
            for (const Measurement& known : proportions.measurements) names += (names.empty() ? "" : ", ") + known.name;
            throw UsageError("--proportion: unknown measurement '" + name + "' (known: " + names + ")");
        }
        out.emplace_back(m, parseDouble(item.substr(eq + 1), "--proportion " + name));
        start = comma + 1;
    }
    return out;
}

// Writes the document's surfaces to `out` and its curves beside it (FACE.zsm -> FACE.zcm); the
// paths written.
std::vector<std::string> saveFace(FaceDocument& document, const std::string& out) {
    check(document.save(ModelKind::Surfaces, out));
    std::vector<std::string> written = {out};
    if (document.has(ModelKind::Curves)) {
        written.push_back(std::filesystem::path(out).replace_extension(".zcm").string());
        check(document.save(ModelKind::Curves, written.back()));
    }
    return written;
}

void writePaths(JsonWriter& json, const std::vector<std::string>& paths) {
    json.key("written").beginArray();
    for (const std::string& p : paths) json.value(p);
    json.endArray();
}

void printPaths(const std::vector<std::string>& paths) {
    for (const std::string& p : paths) std::printf("wrote %s\n", p.c_str());
}

// The plausibility of weights w for a face that lies `outside` from the space (free edits).
IdentitySpace::Projection withWeights(std::vector<double> w, const IdentitySpace::Projection& outside) {
    IdentitySpace::Projection p = outside;
    double w2 = 0;
    for (double x : w) w2 += x * x;
    p.mahalanobis = std::sqrt(w2);
    p.weights = std::move(w);
    return p;
}

void writeWeights(JsonWriter& json, std::span<const double> w) {
    json.key("identity").beginArray();
    for (double x : w) json.value(x);
    json.endArray();
}

void writePlausibility(JsonWriter& json, const IdentitySpace::Projection& p, int modes) {
    json.key("plausibility").beginObject();
    json.key("mahalanobis").value(p.mahalanobis).key("threshold").value(implausibleMahalanobis(modes));
    json.key("outside_space_rms_cm").value(p.residualRms).key("outside_space_max_cm").value(p.residualMax);
    json.key("plausible").value(p.mahalanobis <= implausibleMahalanobis(modes)).endObject();
}

}  // namespace

int runShape(CommandArgs args) {
    std::string modelPath, identityText, proportionText, out;
    bool json = false, follow = false;
    ArgParser parser("shape",
                     "Shapes a face in the identity space of the ICT Face Model (100 modes, weights ~ N(0, 1)):\n"
                     "MODEL's identity weights (its projection on the space) are set by --identity, then each\n"
                     "--proportion changes a named measurement (assets/proportions.txt) by DELTA cm at the least\n"
                     "prior cost (the smallest change of the weights that does it) while the file's other\n"
                     "measurements stay as they are (--follow: they change as the space correlates them). Edits of\n"
                     "MODEL outside the space are kept. Writes FACE.zsm and, when MODEL has one beside it, FACE.zcm.");
    parser.positional("MODEL", "the face to shape, a .zsm (e.g. assets/generic_face.zsm)", &modelPath);
    parser.option("identity", "MODE=W,...", "set identity weights, modes 0 to 99", &identityText);
    parser.option("proportion", "NAME=DELTA_CM,...", "change measurements by DELTA cm, in the order given",
                  &proportionText);
    parser.option("out", "FACE.zsm", "the shaped face (required)", &out);
    parser.flag("follow", "let the other measurements follow a changed one instead of holding them", &follow);
    parser.flag("json", "print the identity weights and every measurement before and after", &json);
    if (auto exit = parser.parse(args)) return *exit;
    if (out.empty()) throw UsageError("--out FACE.zsm is required");

    const ShapeSpace shape = take(loadShapeSpace(assetsDir()));
    const IdentitySpace& space = shape.identity;
    const auto identity = parser.given("identity") ? parseIdentityWeights(identityText, space.modes())
                                                   : std::vector<std::pair<int, double>>{};
    const auto proportions = parser.given("proportion") ? parseProportionChanges(proportionText, shape.proportions)
                                                        : std::vector<std::pair<int, double>>{};
    FaceDocument document = take(FaceDocument::open(modelPath));
    EditHistory history(document);
    ShapeEditor editor = take(ShapeEditor::create(shape, document));

    const IdentitySpace::Projection before = editor.projection(document);
    const FaceProportions measuredBefore = editor.measure(document);
    std::vector<double> w = before.weights;
    for (const auto& [mode, weight] : identity) w[static_cast<size_t>(mode)] = weight;
    if (!identity.empty()) take(editor.setWeights(history, w));
    for (const auto& [m, delta] : proportions) take(editor.changeProportion(history, m, delta, !follow));
    w = editor.projection(document).weights;
    const std::vector<std::string> written = saveFace(document, out);

    const FaceProportions measuredAfter = editor.measure(document);
    const IdentitySpace::Projection after = withWeights(w, before);
    if (json) {
        JsonWriter j;
        j.beginObject();
        writePaths(j, written);
        writeWeights(j, after.weights);
        j.key("measurements").beginObject();
        for (size_t m = 0; m < shape.proportions.measurements.size(); ++m)
            j.key(shape.proportions.measurements[m].name)
                .beginObject()
                .key("before_cm")
                .value(measuredBefore.measurements[m])
                .key("after_cm")
                .value(measuredAfter.measurements[m])
                .endObject();
        j.endObject();
        j.key("ratios").beginObject();
        for (size_t r = 0; r < shape.proportions.ratios.size(); ++r)
            j.key(shape.proportions.ratios[r].name).value(measuredAfter.ratios[r]);
        j.endObject();
        writePlausibility(j, after, space.modes());
        std::puts(j.endObject().str().c_str());
        return 0;
    }
    printPaths(written);
    for (size_t m = 0; m < shape.proportions.measurements.size(); ++m)
        std::printf("  %-18s %7.3f cm -> %7.3f cm\n", shape.proportions.measurements[m].name.c_str(),
                    measuredBefore.measurements[m], measuredAfter.measurements[m]);
    std::printf("identity: Mahalanobis distance %.2f (implausible past %.2f), %.4f cm RMS outside the space\n",
                after.mahalanobis, implausibleMahalanobis(space.modes()), after.residualRms);
    return 0;
}

int runRandomFace(CommandArgs args) {
    std::string seedText, sigmaText = "1", out;
    bool json = false;
    ArgParser parser("random-face",
                     "A face that looks like no particular person: the generic face with the ICT Face Model's 100\n"
                     "identity weights drawn from N(0, S^2), the same for the same seed. Writes FACE.zsm and FACE.zcm.");
    parser.option("seed", "N", "the random seed, 0 or more (required)", &seedText);
    parser.option("sigma", "S", "the weights' standard deviation, 0 to 3 (default 1: as the ICT faces vary)", &sigmaText);
    parser.option("out", "FACE.zsm", "the face to write (required)", &out);
    parser.flag("json", "print the seed, sigma, the 100 identity weights and the plausibility", &json);
    if (auto exit = parser.parse(args)) return *exit;
    if (!parser.given("seed")) throw UsageError("--seed N is required");
    if (out.empty()) throw UsageError("--out FACE.zsm is required");
    const long long seed = parseInteger(seedText, "--seed", 0, std::numeric_limits<long>::max());
    const double sigma = parseDouble(sigmaText, "--sigma");
    if (!(sigma >= 0 && sigma <= 3)) throw UsageError("--sigma: " + sigmaText + " is outside [0, 3]");

    const ShapeSpace shape = take(loadShapeSpace(assetsDir()));
    const IdentitySpace& space = shape.identity;
    const std::vector<double> w = randomIdentityWeights(static_cast<unsigned long long>(seed), sigma, space.modes());
    FaceDocument document = take(FaceDocument::open(MIMICFACE_GENERIC_FACE_ZSM));
    EditHistory history(document);
    take(take(ShapeEditor::create(shape, document)).setWeights(history, w));
    const std::vector<std::string> written = saveFace(document, out);
    const IdentitySpace::Projection p = withWeights(w, {});
    if (json) {
        JsonWriter j;
        j.beginObject();
        writePaths(j, written);
        j.key("seed").value(seed).key("sigma").value(sigma);
        writeWeights(j, w);
        writePlausibility(j, p, space.modes());
        std::puts(j.endObject().str().c_str());
    } else {
        printPaths(written);
        std::printf("random face: seed %lld, sigma %g, Mahalanobis distance %.2f (implausible past %.2f)\n", seed, sigma,
                    p.mahalanobis, implausibleMahalanobis(space.modes()));
    }
    return 0;
}

}  // namespace mf::cli
