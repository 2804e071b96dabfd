#include "core/model/generic_expressions.h"

#include "core/model/expression_pose.h"
#include "core/nurbs/knot_ops.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <optional>

namespace mf {

const std::vector<std::string> kExpressionShapeComments = {
    "ICT-FaceKit expression shapes (ICT Face Model Light, MIT License, Copyright (c) 2020 USC Institute for",
    "Creative Technologies; see LICENSE beside this file) as displacements of neutral_face.obj's vertices,",
    "written by mimicface build-expressions --write-displacements from the 53 expression OBJ files.",
    "v VERTEX DX DY DZ: in steps of 1e-4 cm, covered vertices only (the face region, r ranges).",
};

ExpressionFitOptions genericExpressionFitOptions() {
    ExpressionFitOptions options;
    options.smoothness = 0.01;
    options.ridge = 1e-6;
    options.seamPenalty = 1e8;
    options.zeroBelow = 1e-3;
    options.decimals = 10;
    options.partingLines = kGenericPartingLines;
    return options;
}

std::vector<std::pair<int, int>> genericDisplacementCoverage(const SurfaceModel& model, const ObjMesh& neutralScan) {
    ScanMappingOptions wide = genericExpressionFitOptions().mapping;
    wide.maxDistance *= 2;
    std::vector<int> vertices;
    for (const ScanFoot& f : mapScanToSurfaces(model, neutralScan.vertices, vertexNormals(neutralScan), wide))
        vertices.push_back(f.vertex);
    return vertexRanges(vertices);
}

namespace {

// The built surface refined to the model's knots, if the model's knot vectors contain its own
// (knot insertion, The NURBS Book A5.4, leaves the surface and its boundary unchanged); else none.
std::optional<Surface<double>> refinedTo(const Surface<double>& built, const Surface<double>& model) {
    if (built.degreeU != model.degreeU || built.degreeV != model.degreeV) return std::nullopt;
    Surface<double> out = built;
    for (const Direction d : {Direction::U, Direction::V}) {
        const std::vector<double>& have = d == Direction::U ? out.knotsU : out.knotsV;
        const std::vector<double>& want = d == Direction::U ? model.knotsU : model.knotsV;
        if (have == want) continue;
        // The model's knots that the built surface lacks; if it has one the model lacks, the
        // refined knots are not the model's (checked below).
        const std::vector<double> extra = missingKnots<double>(have, want);
        auto refined = refineSurfaceKnots<double>(out, d, extra);
        if (!refined) return std::nullopt;
        out = std::move(*refined);
    }
    if (out.knotsU != model.knotsU || out.knotsV != model.knotsV || out.rows != model.rows || out.cols != model.cols)
        return std::nullopt;
    return out;
}

// The built surfaces' seams hold for the model if its boundaries are theirs: the same degrees, the
// same knots or a refinement of them (e.g. knots inserted across the lips after the neutral fit,
// so that the expression deltas can change faster next to the mouth line), and the same boundary
// control points (the line between the halves of a split patch is fitted with the patch: it is not
// compared).
Status sameBoundaries(const SurfaceModel& model, const GenericSurfaces& built) {
    if (model.features.size() != built.model.features.size())
        return Error{"the model has " + std::to_string(model.features.size()) + " surfaces, the topology builds " +
                     std::to_string(built.model.features.size())};
    for (size_t k = 0; k < model.features.size(); ++k) {
        const Surface<double>& a = model.features[k].surface;
        const std::optional<Surface<double>> b = refinedTo(built.model.features[k].surface, a);
        const PatchPart part = built.parts[k].part;
        bool same = b.has_value();
        for (int i = 0; same && i < a.rows; ++i)
            for (int j = 0; same && j < a.cols; ++j) {
                const bool splitLine =
                    (part == PatchPart::Lower && j == a.cols - 1) || (part == PatchPart::Upper && j == 0);
                if ((i == 0 || j == 0 || i == a.rows - 1 || j == a.cols - 1) && !splitLine)
                    same = glm::distance(cartesian(a.at(i, j)), cartesian(b->at(i, j))) <= kGenericJoinTolerance;
            }
        if (!same)
            return Error{"surface " + std::to_string(k) +
                         " is not the one the curves and topology build (its net, knots "
                         "or boundary differ)"};
    }
    return {};
}

}  // namespace

Result<GenericExpressions> fitGenericExpressions(const SurfaceModel& model, const GenericSurfaces& built,
                                                 const ObjMesh& neutralScan, const ScanDisplacements& shapes) {
    if (Status s = sameBoundaries(model, built); !s) return s.error();
    if (shapes.vertexCount != static_cast<int>(neutralScan.vertices.size()))
        return Error{"the shapes are for a scan of " + std::to_string(shapes.vertexCount) +
                     " vertices, the neutral scan has " + std::to_string(neutralScan.vertices.size())};
    const std::vector<SurfaceSeam> seams = surfaceSeams(built.boundaries);
    auto fitter = ExpressionFitter::create(model, seams, neutralScan, genericExpressionFitOptions());
    if (!fitter) return fitter.error();
    for (const ScanFoot& f : fitter->feet())
        if (!shapes.covers(f.vertex))
            return Error{"scan vertex " + std::to_string(f.vertex) +
                         " lies on the face, but the shapes do not cover it "
                         "(rebuild them from the OBJ files)"};
    GenericExpressions out;
    out.vertices = fitter->feet().size();
    out.neutralRms = fitter->neutralRms();
    out.neutralMax = fitter->neutralMax();
    out.set.comments = {
        "MimicFace expression units: the ICT-FaceKit's ARKit-named shapes (MIT License, USC ICT) as control-net",
        "deltas of the generic face (assets/generic_face.zsm), written by mimicface build-expressions.",
        "d SURFACE ROW COL DX DY DZ: cm; deltas under 1e-3 cm are zero, the others rounded to 1e-10 cm.",
    };
    for (size_t k = 0; k < shapes.shapes.size(); ++k) {
        auto fit = fitter->fit(shapes.shapes[k].name, shapes.displacements(k));
        if (!fit) return fit.error();
        out.set.units.push_back(std::move(fit->unit));
        out.stats.push_back(fit->stats);
    }
    return out;
}

Result<ExpressedGap> largestExpressedGap(const GenericSurfaces& built, const SurfaceModel& model,
                                         const ExpressionSet& set) {
    ExpressedGap out;
    GenericSurfaces posed = built;
    for (size_t u = 0; u < set.units.size(); ++u) {
        const ExpressionWeight weight{set.units[u].name, 1.0};
        auto face = poseFace(model, set, std::span(&weight, 1));
        if (!face) return face.error();
        posed.model = std::move(*face);
        for (const SharedEdge& e : sharedEdges(posed))
            if (e.gap > out.gap) out = {e.gap, static_cast<int>(u)};
    }
    return out;
}

}  // namespace mf
