// mimicface eval: a surface's point, first derivatives and unit normal at (u, v), or a curve's
// point and first derivative at u, from the CPU reference (core/nurbs): for users checking a
// model and for cross-checks against other kernels (e.g. the CAD export's readers).

#include "core/io/feature_selection.h"
#include "core/io/zcm.h"
#include "core/io/zsm.h"
#include "core/util/format.h"
#include "ui/cli/args.h"
#include "ui/cli/json.h"
#include "ui/commands.h"

#include <cstdio>

namespace mf::cli {
namespace {

std::string vectorText(const Vec3<double>& v) {
    return formatNumber(v.x) + " " + formatNumber(v.y) + " " + formatNumber(v.z);
}

void jsonVector(JsonWriter& json, const char* name, const Vec3<double>& v) {
    json.key(name).beginArray().value(v.x).value(v.y).value(v.z).endArray();
}

// u inside [start, end], else a failure that names the domain.
void checkInDomain(double u, double start, double end, const char* what, const std::string& owner) {
    if (u >= start && u <= end) return;
    throw Failure(std::string(what) + " = " + formatNumber(u) + " is outside " + owner + "'s domain [" +
                  formatNumber(start) + ", " + formatNumber(end) + "]");
}

int evalSurface(const std::string& modelPath, const std::string& name, double u, double v, bool json) {
    auto model = take(readZsm(modelPath));
    auto id = findSurfaceFeature(model, name);
    if (!id) throw UsageError("--surface: " + id.error().message);
    const SurfaceFeature& f = model.features[static_cast<size_t>(*id)];
    const Surface<double>& s = f.surface;
    const std::string owner = "surface " + std::to_string(*id);
    checkInDomain(u, s.uStart(), s.uEnd(), "u", owner);
    checkInDomain(v, s.vStart(), s.vEnd(), "v", owner);
    const auto d = surfaceDerivatives(s, u, v, 1);
    const Vec3<double> normal = surfaceNormal(s, u, v);
    if (json) {
        JsonWriter out;
        out.beginObject()
            .key("surface")
            .value(*id)
            .key("name")
            .value(f.description)
            .key("u")
            .value(u)
            .key("v")
            .value(v);
        jsonVector(out, "point", d[0][0]);
        jsonVector(out, "du", d[1][0]);
        jsonVector(out, "dv", d[0][1]);
        jsonVector(out, "normal", normal);
        std::puts(out.endObject().str().c_str());
        return 0;
    }
    std::printf("surface %d \"%s\" at (u, v) = (%s, %s):\n", *id, f.description.c_str(), formatNumber(u).c_str(),
                formatNumber(v).c_str());
    std::printf("  point   %s\n  du      %s\n  dv      %s\n  normal  %s\n", vectorText(d[0][0]).c_str(),
                vectorText(d[1][0]).c_str(), vectorText(d[0][1]).c_str(), vectorText(normal).c_str());
    return 0;
}

int evalCurve(const std::string& modelPath, const std::string& name, double u, bool json) {
    auto model = take(readZcm(modelPath));
    auto id = findCurveFeature(model, name);
    if (!id) throw UsageError("--curve: " + id.error().message);
    const CurveFeature& f = model.features[static_cast<size_t>(*id)];
    const Curve<double>& c = f.curve;
    checkInDomain(u, c.domainStart(), c.domainEnd(), "u", "curve " + std::to_string(*id));
    const auto d = curveDerivatives(c, u, 1);
    if (json) {
        JsonWriter out;
        out.beginObject().key("curve").value(*id).key("name").value(f.description).key("u").value(u);
        jsonVector(out, "point", d[0]);
        jsonVector(out, "du", d[1]);
        std::puts(out.endObject().str().c_str());
        return 0;
    }
    std::printf("curve %d \"%s\" at u = %s:\n", *id, f.description.c_str(), formatNumber(u).c_str());
    std::printf("  point   %s\n  du      %s\n", vectorText(d[0]).c_str(), vectorText(d[1]).c_str());
    return 0;
}

}  // namespace

int runEval(CommandArgs args) {
    std::string modelPath, surface, curve, uv, u;
    bool json = false;
    ArgParser parser(
        "eval",
        "Evaluates one surface of a ZSM model at (u, v): point, first derivatives du and dv, and the unit\n"
        "normal N = du x dv / |du x dv|; or one curve of a ZCM model at u: point and derivative du.\n"
        "Computed by the CPU reference in double precision; numbers printed in full (shortest exact).");
    parser.positional("MODEL", "a .zsm surface model (with --surface) or .zcm curve model (with --curve)", &modelPath);
    parser.option("surface", "ID|NAME", "the surface: id, enumerator name (sfNose) or description", &surface);
    parser.option("uv", "u,v", "with --surface: the parameters, inside the surface's domain", &uv);
    parser.option("curve", "ID|NAME", "the curve: id, enumerator name (cfNoseCentre) or description", &curve);
    parser.option("u", "u", "with --curve: the parameter, inside the curve's domain", &u);
    parser.flag("json", "print {point, du, dv, normal} (surfaces) or {point, du} (curves) as JSON", &json);
    if (auto exit = parser.parse(args)) return *exit;
    double pu = 0, pv = 0;
    const bool isSurface = parser.given("surface"), isCurve = parser.given("curve");
    if (isSurface == isCurve) throw UsageError("give one of --surface ID|NAME --uv u,v or --curve ID|NAME --u u");
    if (isSurface) {
        if (!parser.given("uv")) throw UsageError("--surface needs --uv u,v");
        if (parser.given("u")) throw UsageError("--u is for curves; surfaces take --uv u,v");
        const size_t comma = uv.find(',');
        if (comma == std::string::npos || uv.find(',', comma + 1) != std::string::npos)
            throw UsageError("--uv: expected u,v, got '" + uv + "'");
        pu = parseDouble(uv.substr(0, comma), "--uv");
        pv = parseDouble(uv.substr(comma + 1), "--uv");
    } else {
        if (!parser.given("u")) throw UsageError("--curve needs --u u");
        if (parser.given("uv")) throw UsageError("--uv is for surfaces; curves take --u u");
        pu = parseDouble(u, "--u");
    }
    return parser.given("surface") ? evalSurface(modelPath, surface, pu, pv, json)
                                   : evalCurve(modelPath, curve, pu, json);
}

}  // namespace mf::cli
