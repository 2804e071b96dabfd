#include "tests/interop/occt_readback.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <GeomLib.hxx>
#include <Geom_Curve.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESEntity.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Check.hxx>
#include <Interface_CheckIterator.hxx>
#include <Interface_InterfaceModel.hxx>
#include <Interface_Static.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Reader.hxx>
#include <StepGeom_BSplineCurveWithKnots.hxx>
#include <StepRepr_RepresentationItem.hxx>
#include <StepShape_AdvancedFace.hxx>
#include <StepShape_GeometricCurveSet.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TransferBRep.hxx>
#include <Transfer_TransientProcess.hxx>
#include <XSControl_TransferReader.hxx>
#include <XSControl_WorkSession.hxx>
#include <gp_Pnt2d.hxx>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace mf::interop {
namespace {

void collectFails(const Interface_CheckIterator& checks, std::string& messages, int& fails, int* warnings) {
    for (checks.Start(); checks.More(); checks.Next()) {
        const Handle(Interface_Check)& check = checks.Value();
        fails += check->NbFails();
        for (int i = 1; i <= check->NbFails(); ++i) messages += std::string(check->CFail(i)) + "\n";
        if (warnings) *warnings += check->NbWarnings();
    }
}

std::string nameOf(const Handle(TCollection_HAsciiString) & name) {
    return name.IsNull() ? "" : name->ToCString();
}

template <class Reader>
void transfer(Reader& reader, const std::string& path, ReadBack& out) {
    out.loaded = reader.ReadFile(path.c_str()) == IFSelect_RetDone;
    if (!out.loaded) return;
    collectFails(reader.WS()->ModelCheckList(), out.loadFails, out.loadFailCount, nullptr);
    out.transferredRoots = reader.TransferRoots();
    out.shape = reader.OneShape();
    collectFails(reader.WS()->TransferReader()->TransientProcess()->CheckList(Standard_False), out.transferFails,
                 out.transferFailCount, &out.transferWarningCount);
}

Vec3<double> toVec(const gp_XYZ& p) {
    return Vec3<double>(p.X(), p.Y(), p.Z());
}

}  // namespace

ReadBack readStep(const std::string& path, const char* cascadeUnit) {
    ReadBack out;
    STEPControl_Reader reader;  // initialises the STEP statics before they are set
    Interface_Static::SetCVal("xstep.cascade.unit", cascadeUnit);
    transfer(reader, path, out);
    if (!out.loaded) return out;
    TColStd_SequenceOfAsciiString lengths, angles, solids;
    reader.FileUnits(lengths, angles, solids);
    for (int i = 1; i <= lengths.Length(); ++i) out.lengthUnits.push_back(lengths.Value(i).ToCString());
    // The names are on the STEP entities; the reader binds each entity to the shape it made.
    const Handle(Transfer_TransientProcess) process = reader.WS()->TransferReader()->TransientProcess();
    const Handle(Interface_InterfaceModel) model = reader.Model();
    for (int i = 1; i <= model->NbEntities(); ++i) {
        const Handle(Standard_Transient) entity = model->Value(i);
        if (entity->IsKind(STANDARD_TYPE(StepShape_AdvancedFace))) {
            const TopoDS_Shape shape = TransferBRep::ShapeResult(process, entity);
            const auto item = Handle(StepRepr_RepresentationItem)::DownCast(entity);
            if (!shape.IsNull() && shape.ShapeType() == TopAbs_FACE)
                out.faces.push_back({nameOf(item->Name()), TopoDS::Face(shape)});
        } else if (entity->IsKind(STANDARD_TYPE(StepShape_GeometricCurveSet))) {
            const auto set = Handle(StepShape_GeometricCurveSet)::DownCast(entity);
            for (int k = 1; k <= set->NbElements(); ++k) {
                const Handle(Standard_Transient) element = set->ElementsValue(k).Value();
                const auto item = Handle(StepRepr_RepresentationItem)::DownCast(element);
                const TopoDS_Shape shape = TransferBRep::ShapeResult(process, element);
                if (!item.IsNull() && !shape.IsNull() && shape.ShapeType() == TopAbs_EDGE)
                    out.curves.push_back({nameOf(item->Name()), TopoDS::Edge(shape)});
            }
        }
    }
    return out;
}

ReadBack readIges(const std::string& path, const char* cascadeUnit) {
    ReadBack out;
    IGESControl_Reader reader;
    Interface_Static::SetCVal("xstep.cascade.unit", cascadeUnit);
    // By default OCCT splits a B-spline curve at knots where it is only C0 (the generic face's
    // curves carry full-multiplicity knots where the surfaces' corners meet them) into a wire of
    // pieces; keep each curve one edge, as it is in the file.
    Interface_Static::SetIVal("read.iges.bspline.continuity", 0);
    transfer(reader, path, out);
    if (!out.loaded) return out;
    const Handle(Transfer_TransientProcess) process = reader.WS()->TransferReader()->TransientProcess();
    const auto model = Handle(IGESData_IGESModel)::DownCast(reader.Model());
    if (!model->GlobalSection().UnitName().IsNull())
        out.lengthUnits.push_back(model->GlobalSection().UnitName()->ToCString());
    for (int i = 1; i <= model->NbEntities(); ++i) {
        const auto entity = Handle(IGESData_IGESEntity)::DownCast(model->Value(i));
        const TopoDS_Shape shape = TransferBRep::ShapeResult(process, entity);
        if (shape.IsNull()) continue;
        // NameValue: the Name property (406 form 15) if there is one, else the DE label.
        if (entity->TypeNumber() == 128 && shape.ShapeType() == TopAbs_FACE)
            out.faces.push_back({nameOf(entity->NameValue()), TopoDS::Face(shape)});
        if (entity->TypeNumber() == 126 && shape.ShapeType() == TopAbs_EDGE)
            out.curves.push_back({nameOf(entity->NameValue()), TopoDS::Edge(shape)});
    }
    return out;
}

// A parameter on an interior knot of full multiplicity (a C0 joint of the representation) has
// two one-sided derivatives, and each library may pick either: a sample there moves off the joint
// by 1e-7 of the domain, to the same side for both.
static double offJoint(const std::vector<double>& knots, int degree, double t) {
    const double start = knots[static_cast<size_t>(degree)],
                 end = knots[knots.size() - 1 - static_cast<size_t>(degree)];
    // Near, not only on: OCCT finds spans with a tolerance (a joint at 0.5000000000000001 is at 0.5 to it).
    int multiplicity = 0;
    for (double k : knots) multiplicity += std::abs(k - t) <= 1e-12 * (end - start) ? 1 : 0;
    if (t <= start || t >= end || multiplicity < degree) return t;
    return t + 1e-7 * (end - start);
}

Deviation compareSurface(const Surface<double>& s, const TopoDS_Face& face, int grid) {
    Deviation d;
    BRepAdaptor_Surface adaptor(face, Standard_False);  // the surface itself, not the face's UV box
    for (int a = 0; a < grid; ++a)
        for (int b = 0; b < grid; ++b) {
            const double u = offJoint(s.knotsU, s.degreeU, s.uStart() + (s.uEnd() - s.uStart()) * a / (grid - 1));
            const double v = offJoint(s.knotsV, s.degreeV, s.vStart() + (s.vEnd() - s.vStart()) * b / (grid - 1));
            const auto ours = surfaceDerivatives(s, u, v, 1);
            const Vec3<double> normal = surfaceNormal(s, u, v);
            gp_Pnt p;
            gp_Vec du, dv;
            adaptor.D1(u, v, p, du, dv);
            d.point = std::max(d.point, glm::distance(toVec(p.XYZ()), ours[0][0]));
            d.derivative = std::max(
                {d.derivative, glm::distance(toVec(du.XYZ()), ours[1][0]) / std::max(1.0, glm::length(ours[1][0])),
                 glm::distance(toVec(dv.XYZ()), ours[0][1]) / std::max(1.0, glm::length(ours[0][1]))});
            // surface.h's rule for a collapsed edge: the normal at the parameter nudged towards the
            // domain centre by 1e-7 of the range. The same test tells the singular points apart.
            double nu = u, nv = v;
            const Vec3<double> cross = glm::cross(ours[1][0], ours[0][1]);
            const double uRange = s.uEnd() - s.uStart(), vRange = s.vEnd() - s.vStart(),
                         diagonal = controlNetDiagonal(s);
            if (normalIsDegenerate(glm::dot(cross, cross), glm::dot(ours[1][0], ours[1][0]),
                                   glm::dot(ours[0][1], ours[0][1]), uRange * uRange, vRange * vRange,
                                   diagonal * diagonal)) {
                nu += ((s.uStart() + s.uEnd()) / 2 - nu) * 1e-7 * 2;
                nv += ((s.vStart() + s.vEnd()) / 2 - nv) * 1e-7 * 2;
            }
            const bool singular = nu != u || nv != v;
            gp_Dir n;
            bool defined = false;
            if (!singular) {
                BRepLProp_SLProps props(adaptor, u, v, 1, 1e-14);
                defined = props.IsNormalDefined();
                if (defined) n = props.Normal();  // OCCT: D1U ^ D1V normalised, the surface's own sense
            } else {
                // The same question: OCCT's D1U ^ D1V at our nudged parameter ...
                BRepLProp_SLProps props(adaptor, nu, nv, 1, 1e-14);
                defined = props.IsNormalDefined();
                if (defined) n = props.Normal();
                // ... and OCCT's own limit normal on the edge, from second derivatives (CSLib).
                gp_Dir limit;
                const bool estimated = GeomLib::NormEstim(BRep_Tool::Surface(face), gp_Pnt2d(u, v), 1e-9, limit) <= 1;
                if (estimated && face.Orientation() == TopAbs_REVERSED) limit.Reverse();
                d.limitNormal = std::max(d.limitNormal, estimated ? glm::distance(toVec(limit.XYZ()), normal) : 2.0);
            }
            if (defined && face.Orientation() == TopAbs_REVERSED) n.Reverse();
            double& worst = singular ? d.singularNormal : d.normal;
            worst = std::max(worst, defined ? glm::distance(toVec(n.XYZ()), normal) : 2.0);  // 2: no normal
            ++d.samples;
            d.singularSamples += singular;
        }
    return d;
}

Deviation compareCurve(const Curve<double>& c, const TopoDS_Edge& edge, int samples) {
    Deviation d;
    double first = 0, last = 0;
    const Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, first, last);
    if (curve.IsNull()) {
        d.point = HUGE_VAL;
        return d;
    }
    for (int k = 0; k < samples; ++k) {
        const double u =
            offJoint(c.knots, c.degree, c.domainStart() + (c.domainEnd() - c.domainStart()) * k / (samples - 1));
        const auto ours = curveDerivatives(c, u, 1);
        gp_Pnt p;
        gp_Vec du;
        curve->D1(u, p, du);
        d.point = std::max(d.point, glm::distance(toVec(p.XYZ()), ours[0]));
        d.derivative =
            std::max(d.derivative, glm::distance(toVec(du.XYZ()), ours[1]) / std::max(1.0, glm::length(ours[1])));
        ++d.samples;
    }
    return d;
}

int writeTriangulationObj(const TopoDS_Shape& shape, const std::string& path, double deflection) {
    BRepMesh_IncrementalMesh mesher(shape, deflection, Standard_False, 0.2, Standard_True);
    std::ofstream out(path);
    out.precision(9);
    int base = 1, triangles = 0;
    for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
        const TopoDS_Face face = TopoDS::Face(e.Current());
        TopLoc_Location location;
        const Handle(Poly_Triangulation) mesh = BRep_Tool::Triangulation(face, location);
        if (mesh.IsNull()) continue;
        for (int i = 1; i <= mesh->NbNodes(); ++i) {
            const gp_Pnt p = mesh->Node(i).Transformed(location.Transformation());
            out << "v " << p.X() << " " << p.Y() << " " << p.Z() << "\n";
        }
        const bool reversed = face.Orientation() == TopAbs_REVERSED;
        for (int i = 1; i <= mesh->NbTriangles(); ++i) {
            int a = 0, b = 0, c = 0;
            mesh->Triangle(i).Get(a, b, c);
            if (reversed) std::swap(b, c);
            out << "f " << base + a - 1 << " " << base + b - 1 << " " << base + c - 1 << "\n";
            ++triangles;
        }
        base += mesh->NbNodes();
    }
    return triangles;
}

}  // namespace mf::interop
