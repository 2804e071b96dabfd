#include "core/io/obj_nurbs_writer.h"

#include "core/util/atomic_file.h"
#include "core/util/format.h"

namespace mf {
namespace {

void appendVertex(std::string& out, const Vec4<double>& homogeneous) {
    const Vec3<double> p = cartesian(homogeneous);
    out += "v " + formatNumber(p.x) + " " + formatNumber(p.y) + " " + formatNumber(p.z) + " " +
           formatNumber(homogeneous.w) + "\n";
}

// out += ' ' then the word (not out += " " + word: GCC 12 warns falsely, -Wrestrict, on that form).
void appendWord(std::string& out, const std::string& word) {
    out += ' ';
    out += word;
}

void appendParameters(std::string& out, char direction, const std::vector<double>& knots) {
    out += "parm ";
    out += direction;
    for (double k : knots) appendWord(out, formatNumber(k));
    out += "\n";
}

}  // namespace

Result<std::string> formatObjNurbs(const CadExport& cad) {
    if (Status s = checkCadExport(cad); !s) return s.error();
    std::string out = "# MimicFace NURBS face: " + std::to_string(cad.surfaces.size()) +
                      " rational B-spline surfaces, " + std::to_string(cad.curves.size()) + " curves, centimetres\n";
    long next = 1;  // OBJ vertex numbers start at 1
    for (const SurfaceFeature* f : cad.surfaces) {
        const Surface<double>& s = f->surface;
        out += "o " + f->description + "\n";
        for (int j = 0; j < s.cols; ++j)
            for (int i = 0; i < s.rows; ++i) appendVertex(out, s.at(i, j));
        out += "cstype rat bspline\ndeg " + std::to_string(s.degreeU) + " " + std::to_string(s.degreeV) + "\n";
        out += "surf " + formatNumber(s.uStart()) + " " + formatNumber(s.uEnd()) + " " + formatNumber(s.vStart()) +
               " " + formatNumber(s.vEnd());
        for (long k = 0; k < static_cast<long>(s.rows) * s.cols; ++k) appendWord(out, std::to_string(next + k));
        out += "\n";
        next += static_cast<long>(s.rows) * s.cols;
        appendParameters(out, 'u', s.knotsU);
        appendParameters(out, 'v', s.knotsV);
        out += "end\n";
    }
    for (const CurveFeature* f : cad.curves) {
        const Curve<double>& c = f->curve;
        out += "o " + f->description + "\n";
        for (const auto& p : c.controlPoints) appendVertex(out, p);
        out += "cstype rat bspline\ndeg " + std::to_string(c.degree) + "\n";
        out += "curv " + formatNumber(c.domainStart()) + " " + formatNumber(c.domainEnd());
        for (int k = 0; k < c.numControlPoints(); ++k) appendWord(out, std::to_string(next + k));
        out += "\n";
        next += c.numControlPoints();
        appendParameters(out, 'u', c.knots);
        out += "end\n";
    }
    return out;
}

Status writeObjNurbs(const std::string& path, const CadExport& cad) {
    auto text = formatObjNurbs(cad);
    if (!text) return Error{path + ": " + text.error().message + " (nothing written)"};
    return writeFileAtomically(path, *text);
}

}  // namespace mf
