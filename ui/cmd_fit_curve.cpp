// mimicface fit-curve: reverse computation of one cubic NURBS curve through data points.

#include "core/io/point_list.h"
#include "core/io/zcm.h"
#include "core/nurbs/interpolate.h"
#include "ui/cli/args.h"
#include "ui/cli/json.h"
#include "ui/commands.h"

#include <cstdio>

namespace mf::cli {
namespace {

void printJson(const CurveFit& fit) {
    JsonWriter json;
    json.beginObject().key("degree").value(fit.curve.degree).key("knots").beginArray();
    for (double k : fit.curve.knots) json.value(k);
    json.endArray().key("control_points").beginArray();
    for (const auto& pw : fit.curve.controlPoints) {
        const auto p = cartesian(pw);
        json.beginArray().value(p.x).value(p.y).value(p.z).value(pw.w).endArray();
    }
    json.endArray().key("parameters").beginArray();
    for (double t : fit.parameters) json.value(t);
    json.endArray().key("max_residual").value(fit.maxResidual).endObject();
    std::puts(json.str().c_str());
}

void printText(const CurveFit& fit) {
    std::printf("cubic curve: %d control points, %zu knots, max residual %.3g\n", fit.curve.numControlPoints(),
                fit.curve.knots.size(), fit.maxResidual);
    std::printf("knots:");
    for (double k : fit.curve.knots) std::printf(" %.9g", k);
    std::printf("\ncontrol points (x y z w):\n");
    for (const auto& pw : fit.curve.controlPoints) {
        const auto p = cartesian(pw);
        std::printf("  %.9g %.9g %.9g %.9g\n", p.x, p.y, p.z, pw.w);
    }
}

}  // namespace

int runFitCurve(CommandArgs args) {
    std::string pointsPath, param = "chord", end = "bessel", t0, t1, zcmPath;
    bool json = false;
    ArgParser parser("fit-curve",
                     "Fits a clamped cubic NURBS curve through every data point (the source document's reverse\n"
                     "computation, section 5.4). FILE has one point per line, \"x y z\"; blank lines and # comments\n"
                     "are allowed. --t0/--t1 are the end derivatives dC/du for --end tangents, u in [0, 1].");
    parser.option("points", "FILE", "data points, one \"x y z\" per line (required)", &pointsPath);
    parser.option("param", "uniform|chord|centripetal", "parameterisation (default chord, the document's)", &param);
    parser.option("end", "thesis|bessel|natural|tangents", "end condition (default bessel)", &end);
    parser.option("t0", "x,y,z", "start derivative, with --end tangents", &t0);
    parser.option("t1", "x,y,z", "end derivative, with --end tangents", &t1);
    parser.flag("json", "print {degree, knots, control_points [[x,y,z,w]...], max_residual} as JSON", &json);
    parser.option("zcm", "OUT", "write the curve as a ZCM curve model file", &zcmPath);
    if (auto exit = parser.parse(args)) return *exit;

    CurveFitOptions options;
    if (pointsPath.empty()) throw UsageError("--points FILE is required");
    static constexpr const char* params[] = {"uniform", "chord", "centripetal"};
    static constexpr const char* ends[] = {"thesis", "bessel", "natural", "tangents"};
    options.parameterisation = *parseParameterisation(parseChoice(param, "--param", params));
    options.end = *parseEndCondition(parseChoice(end, "--end", ends));
    const bool tangents = options.end == EndCondition::Tangents;
    if (tangents != parser.given("t0") || tangents != parser.given("t1"))
        throw UsageError(tangents ? "--end tangents needs both --t0 and --t1" : "--t0 and --t1 need --end tangents");
    if (tangents) {
        options.startDerivative = parseVec3(t0, "--t0");
        options.endDerivative = parseVec3(t1, "--t1");
    }
    if (json && !zcmPath.empty()) throw UsageError("--json and --zcm are alternatives");

    auto points = take(readPointList(pointsPath));
    auto fit = interpolateCurve(points, options);
    if (!fit) throw Failure(pointsPath + ": " + fit.error().message);
    if (!zcmPath.empty()) {
        const CurveModel model{{"MimicFace curve fitted through " + pointsPath},
                               {{CurveFeatureID{0}, "fitted curve", fit->curve}}};
        check(writeZcm(zcmPath, model));
        std::printf("wrote %s (%d control points, max residual %.3g)\n", zcmPath.c_str(), fit->curve.numControlPoints(),
                    fit->maxResidual);
    } else if (json) {
        printJson(*fit);
    } else {
        printText(*fit);
    }
    return 0;
}

}  // namespace mf::cli
