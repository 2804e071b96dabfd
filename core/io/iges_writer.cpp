#include "core/io/iges_writer.h"

#include "core/util/atomic_file.h"
#include "core/io/iges_sections.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mf {
namespace {

using iges::hollerith;
using iges::real;

struct Entity {
    int type = 0;
    int form = 0;
    std::string status = "00000000";  // visible, independent, geometry, top-down
    std::string label;                // up to 8 characters
    int subscript = 0;
    std::vector<std::string> parameters;  // after the type number; pointers as DE sequence numbers
};

void appendKnots(std::vector<std::string>& out, const std::vector<double>& knots) {
    for (double k : knots) out.push_back(real(k));
}

bool sameCartesian(const Vec4<double>& a, const Vec4<double>& b) {
    return cartesian(a) == cartesian(b);
}

// Whether the control points lie in one plane, and its unit normal (IGES 126 PROP1 and the
// normal it carries). Collinear or coincident points give no plane.
bool planeOf(const std::vector<Vec4<double>>& points, Vec3<double>& normal) {
    const Vec3<double> origin = cartesian(points.front());
    Vec3<double> sum(0);
    double size = 0;
    for (size_t i = 1; i + 1 < points.size(); ++i)
        sum += glm::cross(cartesian(points[i]) - origin, cartesian(points[i + 1]) - origin);
    for (const auto& p : points) size = std::max(size, glm::length(cartesian(p) - origin));
    const double length = glm::length(sum);
    if (!(length > 1e-12 * size * size)) return false;
    normal = sum / length;
    for (const auto& p : points)
        if (std::abs(glm::dot(cartesian(p) - origin, normal)) > kIgesResolutionCm) return false;
    return true;
}

Entity curveEntity(const CurveFeature& f) {
    const Curve<double>& c = f.curve;
    Entity e;
    e.type = 126;
    Vec3<double> normal(0);
    const bool planar = planeOf(c.controlPoints, normal);
    auto& p = e.parameters;
    p = {std::to_string(c.numControlPoints() - 1),
         std::to_string(c.degree),
         planar ? "1" : "0",
         sameCartesian(c.controlPoints.front(), c.controlPoints.back()) ? "1" : "0",
         isRational(c.controlPoints) ? "0" : "1",
         "0"};
    appendKnots(p, c.knots);
    for (const auto& cp : c.controlPoints) p.push_back(real(cp.w));
    for (const auto& cp : c.controlPoints) {
        const Vec3<double> x = cartesian(cp);
        p.insert(p.end(), {real(x.x), real(x.y), real(x.z)});
    }
    p.insert(p.end(), {real(c.domainStart()), real(c.domainEnd()), real(normal.x), real(normal.y), real(normal.z)});
    return e;
}

Entity surfaceEntity(const SurfaceFeature& f) {
    const Surface<double>& s = f.surface;
    bool uClosed = true, vClosed = true;
    for (int j = 0; j < s.cols; ++j) uClosed = uClosed && sameCartesian(s.at(0, j), s.at(s.rows - 1, j));
    for (int i = 0; i < s.rows; ++i) vClosed = vClosed && sameCartesian(s.at(i, 0), s.at(i, s.cols - 1));
    Entity e;
    e.type = 128;
    auto& p = e.parameters;
    p = {std::to_string(s.rows - 1),
         std::to_string(s.cols - 1),
         std::to_string(s.degreeU),
         std::to_string(s.degreeV),
         uClosed ? "1" : "0",
         vClosed ? "1" : "0",
         isRational(s.controlPoints) ? "0" : "1",
         "0",
         "0"};
    appendKnots(p, s.knotsU);
    appendKnots(p, s.knotsV);
    // W(i, j) and X(i, j), Y, Z with the first (u) index varying fastest.
    for (int j = 0; j < s.cols; ++j)
        for (int i = 0; i < s.rows; ++i) p.push_back(real(s.at(i, j).w));
    for (int j = 0; j < s.cols; ++j)
        for (int i = 0; i < s.rows; ++i) {
            const Vec3<double> x = cartesian(s.at(i, j));
            p.insert(p.end(), {real(x.x), real(x.y), real(x.z)});
        }
    p.insert(p.end(), {real(s.uStart()), real(s.uEnd()), real(s.vStart()), real(s.vEnd())});
    return e;
}

std::string shortLabel(const std::string& description) {
    std::string label = description.substr(0, 8);
    for (char& c : label)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E) c = '?';
    return label;
}

// IGES wants YYYYMMDD.HHNNSS; the CadExport carries ISO 8601 (YYYY-MM-DDTHH:MM:SS).
std::string igesDate(const std::string& iso) {
    std::string digits;
    for (char c : iso)
        if (c >= '0' && c <= '9') digits += c;
    digits.resize(14, '0');
    return digits.substr(0, 8) + "." + digits.substr(8, 6);
}

double maxCoordinate(const CadExport& cad) {
    double m = 0;
    const auto grow = [&m](const Vec4<double>& p) {
        const Vec3<double> x = cartesian(p);
        m = std::max({m, std::abs(x.x), std::abs(x.y), std::abs(x.z)});
    };
    for (const SurfaceFeature* f : cad.surfaces)
        std::for_each(f->surface.controlPoints.begin(), f->surface.controlPoints.end(), grow);
    for (const CurveFeature* f : cad.curves)
        std::for_each(f->curve.controlPoints.begin(), f->curve.controlPoints.end(), grow);
    return m;
}

std::string baseName(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::vector<std::string> globalParameters(const CadExport& cad) {
    const std::string date = igesDate(cad.timestamp);
    const std::string name = baseName(cad.fileName);
    return {hollerith(","),
            hollerith(";"),
            hollerith(name.empty() ? "MimicFace face" : name),
            hollerith(name),
            hollerith("MimicFace"),
            hollerith("MimicFace IGES writer"),
            "32",
            "38",
            "6",
            "308",
            "15",  // integer bits, single and double precision range and digits
            hollerith(name.empty() ? "MimicFace face" : name),
            real(1.0),
            "10",
            hollerith("CM"),  // units: centimetres
            "1",
            real(0.01),
            hollerith(date),
            real(kIgesResolutionCm),
            real(maxCoordinate(cad)),
            hollerith(cad.author),
            hollerith(""),
            "11",
            "0",
            hollerith(date)};  // 11: IGES 5.3
}

}  // namespace

Result<std::string> formatIges(const CadExport& cad) {
    if (Status s = checkCadExport(cad); !s) return s.error();
    // Each named entity is followed by its Name property; entity k's DE starts on line 2k + 1.
    std::vector<Entity> entities;
    const auto addNamed = [&entities](Entity e, const std::string& description, int id) {
        e.label = shortLabel(description);
        e.subscript = id;
        const long nameDe = 2 * static_cast<long>(entities.size() + 1) + 1;
        e.parameters.insert(e.parameters.end(), {"0", "1", std::to_string(nameDe)});  // no associativities, 1 property
        entities.push_back(std::move(e));
        Entity name;
        name.type = 406;
        name.form = 15;
        name.status = "00010000";  // physically dependent on the entity it names
        name.parameters = {"1", hollerith(description)};
        entities.push_back(std::move(name));
    };
    for (const SurfaceFeature* f : cad.surfaces) addNamed(surfaceEntity(*f), f->description, f->id);
    for (const CurveFeature* f : cad.curves) addNamed(curveEntity(*f), f->description, f->id);

    std::string start, global, directory, parameters;
    long sLines = 0, gLines = 0, dLines = 0, pLines = 0;
    const std::string summary = "MimicFace NURBS face: " + std::to_string(cad.surfaces.size()) +
                                " B-spline surfaces (128), " + std::to_string(cad.curves.size()) +
                                " B-spline curves (126), centimetres";
    for (size_t at = 0; at < summary.size(); at += iges::kDataColumns)
        start += iges::line(summary.substr(at, iges::kDataColumns), 'S', ++sLines);
    for (const std::string& l : iges::packParameters(globalParameters(cad), iges::kDataColumns))
        global += iges::line(l, 'G', ++gLines);
    for (const Entity& e : entities) {
        std::vector<std::string> all = {std::to_string(e.type)};
        all.insert(all.end(), e.parameters.begin(), e.parameters.end());
        const std::vector<std::string> lines = iges::packParameters(all, iges::kParameterColumns);
        const long de = dLines + 1, firstP = pLines + 1;
        char field[512];
        for (const std::string& l : lines) {
            std::snprintf(field, sizeof field, "%-64s%8ld", l.c_str(), de);
            parameters += iges::line(field, 'P', ++pLines);
        }
        std::snprintf(field, sizeof field, "%8d%8ld%8d%8d%8d%8d%8d%8d%8s", e.type, firstP, 0, 0, 0, 0, 0, 0,
                      e.status.c_str());
        directory += iges::line(field, 'D', ++dLines);
        std::snprintf(field, sizeof field, "%8d%8d%8d%8zu%8d%8s%8s%8s%8d", e.type, 0, 0, lines.size(), e.form, "", "",
                      e.label.c_str(), e.subscript);
        directory += iges::line(field, 'D', ++dLines);
    }
    char terminate[128];
    std::snprintf(terminate, sizeof terminate, "S%7ldG%7ldD%7ldP%7ld", sLines, gLines, dLines, pLines);
    return start + global + directory + parameters + iges::line(terminate, 'T', 1);
}

Status writeIges(const std::string& path, const CadExport& cad) {
    auto text = formatIges(cad);
    if (!text) return Error{path + ": " + text.error().message + " (nothing written)"};
    return writeFileAtomically(path, *text);
}

}  // namespace mf
