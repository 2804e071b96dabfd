#include "core/io/step_writer.h"

#include "core/util/atomic_file.h"
#include "core/io/step_text.h"
#include "core/nurbs/iso_curve.h"

#include <array>

namespace mf {
namespace {

using step::boolean;
using step::real;
using step::ref;

bool sameCartesian(const Vec4<double>& a, const Vec4<double>& b) {
    return cartesian(a) == cartesian(b);
}

// Builds the DATA section: geometry, topology, representations, product.
class StepModel {
public:
    StepModel() { context_ = addContext(); }

    long point(const Vec3<double>& p) {
        return in_.add("CARTESIAN_POINT(''," + step::list(std::array{p.x, p.y, p.z}, real) + ")");
    }

    long curve(const Curve<double>& c, const std::string& name) {
        std::vector<long> points;
        for (const auto& p : c.controlPoints) points.push_back(point(cartesian(p)));
        const KnotMultiplicities k = knotMultiplicities(c.knots);
        const std::string closed = boolean(sameCartesian(c.controlPoints.front(), c.controlPoints.back()));
        const std::string knots = step::list(k.multiplicities, [](int m) { return std::to_string(m); }) + "," +
                                  step::list(k.values, real) + ",.UNSPECIFIED.";
        const std::string net =
            std::to_string(c.degree) + "," + step::list(points, ref) + ",.UNSPECIFIED.," + closed + ",.F.";
        if (!isRational(c.controlPoints))
            return in_.add("B_SPLINE_CURVE_WITH_KNOTS(" + step::string(name) + "," + net + "," + knots + ")");
        // A complex instance lists its partial entities in alphabetical order (Part 21, 11.2.5.3).
        return in_.add("(BOUNDED_CURVE() B_SPLINE_CURVE(" + net + ") B_SPLINE_CURVE_WITH_KNOTS(" + knots +
                       ") CURVE() GEOMETRIC_REPRESENTATION_ITEM() RATIONAL_B_SPLINE_CURVE(" +
                       step::list(c.controlPoints, [](const Vec4<double>& p) { return real(p.w); }) +
                       ") REPRESENTATION_ITEM(" + step::string(name) + "))");
    }

    long surface(const Surface<double>& s, const std::string& name) {
        std::string net = "(", weights = "(";
        bool uClosed = true, vClosed = true;
        for (int i = 0; i < s.rows; ++i) {
            std::vector<long> row;
            std::vector<double> rowWeights;
            for (int j = 0; j < s.cols; ++j) {
                row.push_back(point(cartesian(s.at(i, j))));
                rowWeights.push_back(s.at(i, j).w);
                uClosed = uClosed && sameCartesian(s.at(0, j), s.at(s.rows - 1, j));
                vClosed = vClosed && sameCartesian(s.at(i, 0), s.at(i, s.cols - 1));
            }
            net += (i ? "," : "") + step::list(row, ref);
            weights += (i ? "," : "") + step::list(rowWeights, real);
        }
        net += ")";
        weights += ")";
        const KnotMultiplicities ku = knotMultiplicities(s.knotsU), kv = knotMultiplicities(s.knotsV);
        const auto count = [](int m) { return std::to_string(m); };
        const std::string knots = step::list(ku.multiplicities, count) + "," + step::list(kv.multiplicities, count) +
                                  "," + step::list(ku.values, real) + "," + step::list(kv.values, real) +
                                  ",.UNSPECIFIED.";
        const std::string head = std::to_string(s.degreeU) + "," + std::to_string(s.degreeV) + "," + net +
                                 ",.UNSPECIFIED.," + boolean(uClosed) + "," + boolean(vClosed) + ",.F.";
        if (!isRational(s.controlPoints))
            return in_.add("B_SPLINE_SURFACE_WITH_KNOTS(" + step::string(name) + "," + head + "," + knots + ")");
        return in_.add("(BOUNDED_SURFACE() B_SPLINE_SURFACE(" + head + ") B_SPLINE_SURFACE_WITH_KNOTS(" + knots +
                       ") GEOMETRIC_REPRESENTATION_ITEM() RATIONAL_B_SPLINE_SURFACE(" + weights +
                       ") REPRESENTATION_ITEM(" + step::string(name) + ") SURFACE())");
    }

    // The surface bounded by its boundary iso-curves, counter-clockwise in (u, v) seen from N:
    // v = v0 forwards, u = u1 forwards, v = v1 backwards, u = u0 backwards.
    Result<long> face(const SurfaceFeature& f) {
        const Surface<double>& s = f.surface;
        const long surfaceId = surface(s, f.description);
        struct Side {
            Curve<double> curve;
            int from, to;  // corner indices: 0 (u0,v0), 1 (u1,v0), 2 (u1,v1), 3 (u0,v1)
            bool forward;
        };
        const std::array<Side, 4> sides = {{{isoCurveAtV(s, s.vStart()), 0, 1, true},
                                            {isoCurveAtU(s, s.uEnd()), 1, 2, true},
                                            {isoCurveAtV(s, s.vEnd()), 3, 2, false},
                                            {isoCurveAtU(s, s.uStart()), 0, 3, false}}};
        const std::array<Vec3<double>, 4> corners = {
            surfacePoint(s, s.uStart(), s.vStart()), surfacePoint(s, s.uEnd(), s.vStart()),
            surfacePoint(s, s.uEnd(), s.vEnd()), surfacePoint(s, s.uStart(), s.vEnd())};
        // Corners closer than the uncertainty are one vertex (a collapsed side's two ends).
        std::array<long, 4> vertex{};
        for (int c = 0; c < 4; ++c) {
            vertex[static_cast<size_t>(c)] = 0;
            for (int d = 0; d < c; ++d)
                if (glm::distance(corners[static_cast<size_t>(c)], corners[static_cast<size_t>(d)]) <=
                    kStepUncertaintyCm)
                    vertex[static_cast<size_t>(c)] = vertex[static_cast<size_t>(d)];
            if (!vertex[static_cast<size_t>(c)])
                vertex[static_cast<size_t>(c)] =
                    in_.add("VERTEX_POINT(''," + ref(point(corners[static_cast<size_t>(c)])) + ")");
        }
        std::vector<long> edges;
        for (const Side& side : sides) {
            if (collapsed(side.curve)) continue;
            const long curveId = curve(side.curve, "");
            const long edge = in_.add("EDGE_CURVE(''," + ref(vertex[static_cast<size_t>(side.from)]) + "," +
                                      ref(vertex[static_cast<size_t>(side.to)]) + "," + ref(curveId) + ",.T.)");
            edges.push_back(in_.add("ORIENTED_EDGE('',*,*," + ref(edge) + "," + boolean(side.forward) + ")"));
        }
        if (edges.empty()) return Error{"surface " + std::to_string(f.id) + " collapses to a point: it has no edge"};
        const long loop = in_.add("EDGE_LOOP(''," + step::list(edges, ref) + ")");
        const long bound = in_.add("FACE_OUTER_BOUND(''," + ref(loop) + ",.T.)");
        return in_.add("ADVANCED_FACE(" + step::string(f.description) + ",(" + ref(bound) + ")," + ref(surfaceId) +
                       ",.T.)");
    }

    // The product, its shape representation, and the representations related to it.
    void product(const std::string& name, const std::vector<long>& faces, const std::vector<long>& curves) {
        const long origin = point(Vec3<double>(0));
        const long axis =
            in_.add("AXIS2_PLACEMENT_3D(''," + ref(origin) + "," + ref(in_.add("DIRECTION('',(0.,0.,1.))")) + "," +
                    ref(in_.add("DIRECTION('',(1.,0.,0.))")) + ")");
        const long application = in_.add("APPLICATION_CONTEXT('core data for automotive mechanical design processes')");
        in_.add("APPLICATION_PROTOCOL_DEFINITION('international standard','automotive_design',2000," +
                ref(application) + ")");
        const long productContext = in_.add("PRODUCT_CONTEXT(''," + ref(application) + ",'mechanical')");
        const long productId =
            in_.add("PRODUCT(" + step::string(name) + "," + step::string(name) + ",'',(" + ref(productContext) + "))");
        in_.add("PRODUCT_RELATED_PRODUCT_CATEGORY('part',$,(" + ref(productId) + "))");
        const long formation = in_.add("PRODUCT_DEFINITION_FORMATION('',''," + ref(productId) + ")");
        const long definitionContext =
            in_.add("PRODUCT_DEFINITION_CONTEXT('part definition'," + ref(application) + ",'design')");
        const long definition =
            in_.add("PRODUCT_DEFINITION('design',''," + ref(formation) + "," + ref(definitionContext) + ")");
        const long shape =
            in_.add("PRODUCT_DEFINITION_SHAPE(''," + step::string("shape of " + name) + "," + ref(definition) + ")");
        const long main =
            in_.add("SHAPE_REPRESENTATION(" + step::string(name) + ",(" + ref(axis) + ")," + ref(context_) + ")");
        in_.add("SHAPE_DEFINITION_REPRESENTATION(" + ref(shape) + "," + ref(main) + ")");

        const long shell = in_.add("OPEN_SHELL('surfaces'," + step::list(faces, ref) + ")");
        const long model = in_.add("SHELL_BASED_SURFACE_MODEL('surfaces',(" + ref(shell) + "))");
        const long surfaces = in_.add("MANIFOLD_SURFACE_SHAPE_REPRESENTATION('surfaces',(" + ref(axis) + "," +
                                      ref(model) + ")," + ref(context_) + ")");
        in_.add("SHAPE_REPRESENTATION_RELATIONSHIP('surfaces',''," + ref(main) + "," + ref(surfaces) + ")");
        if (curves.empty()) return;
        const long set = in_.add("GEOMETRIC_CURVE_SET('curves'," + step::list(curves, ref) + ")");
        const long wireframe = in_.add("GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION('curves',(" + ref(axis) +
                                       "," + ref(set) + ")," + ref(context_) + ")");
        in_.add("SHAPE_REPRESENTATION_RELATIONSHIP('curves',''," + ref(main) + "," + ref(wireframe) + ")");
    }

    const step::Instances& instances() const { return in_; }

private:
    // Centimetres, radians, steradians, and the length uncertainty.
    long addContext() {
        const long length = in_.add("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.CENTI.,.METRE.))");
        const long angle = in_.add("(NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.))");
        const long solid = in_.add("(NAMED_UNIT(*) SI_UNIT($,.STERADIAN.) SOLID_ANGLE_UNIT())");
        const long uncertainty = in_.add("UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(" + real(kStepUncertaintyCm) +
                                         ")," + ref(length) + ",'distance_accuracy_value','confusion accuracy')");
        return in_.add("(GEOMETRIC_REPRESENTATION_CONTEXT(3) GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((" + ref(uncertainty) +
                       ")) GLOBAL_UNIT_ASSIGNED_CONTEXT((" + ref(length) + "," + ref(angle) + "," + ref(solid) +
                       ")) REPRESENTATION_CONTEXT('3D','centimetres'))");
    }

    // A side whose control points all lie within the uncertainty of the first: a point.
    static bool collapsed(const Curve<double>& c) {
        const Vec3<double> first = cartesian(c.controlPoints.front());
        for (const auto& p : c.controlPoints)
            if (glm::distance(cartesian(p), first) > kStepUncertaintyCm) return false;
        return true;
    }

    step::Instances in_;
    long context_ = 0;
};

std::string productName(const CadExport& cad) {
    std::string name = cad.fileName;
    const size_t slash = name.find_last_of('/');
    if (slash != std::string::npos) name = name.substr(slash + 1);
    const size_t dot = name.find_last_of('.');
    if (dot != std::string::npos && dot > 0) name = name.substr(0, dot);
    return name.empty() ? "MimicFace face" : name;
}

}  // namespace

Result<std::string> formatStep(const CadExport& cad) {
    if (Status s = checkCadExport(cad); !s) return s.error();
    StepModel model;
    std::vector<long> faces, curves;
    for (const SurfaceFeature* f : cad.surfaces) {
        auto face = model.face(*f);
        if (!face) return face.error();
        faces.push_back(*face);
    }
    for (const CurveFeature* f : cad.curves) curves.push_back(model.curve(f->curve, f->description));
    model.product(productName(cad), faces, curves);

    std::string out = "ISO-10303-21;\nHEADER;\n";
    out += "FILE_DESCRIPTION((" +
           step::string("MimicFace NURBS face: " + std::to_string(cad.surfaces.size()) + " B-spline surfaces, " +
                        std::to_string(cad.curves.size()) + " B-spline curves, centimetres") +
           "),'2;1');\n";
    out += "FILE_NAME(" + step::string(cad.fileName) + "," + step::string(cad.timestamp) + ",(" +
           step::string(cad.author) + "),(''),'MimicFace','MimicFace','');\n";
    out += "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n";
    out += model.instances().text();
    out += "ENDSEC;\nEND-ISO-10303-21;\n";
    return out;
}

Status writeStep(const std::string& path, const CadExport& cad) {
    auto text = formatStep(cad);
    if (!text) return Error{path + ": " + text.error().message + " (nothing written)"};
    return writeFileAtomically(path, *text);
}

}  // namespace mf
