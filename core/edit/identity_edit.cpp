#include "core/edit/identity_edit.h"

#include "core/nurbs/closest_point.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace mf {
namespace {

// The closest point of q on any of the model's surfaces: (surface, u, v).
struct Foot {
    int surface = -1;
    double u = 0, v = 0;
};

Foot closestOnModel(const SurfaceModel& model, const glm::dvec3& q) {
    constexpr int kGrid = 24;
    Foot best;
    double bestDistance = INFINITY;
    for (size_t s = 0; s < model.features.size(); ++s) {
        const Surface<double>& surface = model.features[s].surface;
        double u0 = surface.uStart(), v0 = surface.vStart(), d0 = INFINITY;
        for (int i = 0; i <= kGrid; ++i)
            for (int j = 0; j <= kGrid; ++j) {
                const double u = surface.uStart() + (surface.uEnd() - surface.uStart()) * i / kGrid;
                const double v = surface.vStart() + (surface.vEnd() - surface.vStart()) * j / kGrid;
                const double d = glm::distance(surfacePoint(surface, u, v), q);
                if (d < d0) d0 = d, u0 = u, v0 = v;
            }
        const SurfaceFoot f = refineClosestPoint(surface, q, u0, v0);
        if (f.distance < bestDistance) bestDistance = f.distance, best = {static_cast<int>(s), f.u, f.v};
    }
    return best;
}

// The delta net's displacement at (u, v) of the surface (its basis over the deltas).
glm::dvec3 deltaAt(const Surface<double>& s, const DeltaNet& deltas, double u, double v) {
    Surface<double> d = s;
    for (size_t k = 0; k < d.controlPoints.size(); ++k)
        d.controlPoints[k] = homogeneous(Vec3<double>(deltas[k].x, deltas[k].y, deltas[k].z), 1.0);
    return surfacePoint(d, u, v);
}

}  // namespace

Result<IdentityDisplacer> IdentityDisplacer::create(const FaceDocument& document, const ExpressionSet& units) {
    const SurfaceModel* surfaces = document.surfaces();
    if (!surfaces) return Error{"the document has no surface model to shape"};
    for (const ExpressionUnit& unit : units.units) {
        if (unit.surfaceDeltas.size() != surfaces->features.size())
            return Error{"identity unit '" + unit.name + "' is for a model of " +
                         std::to_string(unit.surfaceDeltas.size()) + " surfaces, the face has " +
                         std::to_string(surfaces->features.size())};
        for (size_t s = 0; s < surfaces->features.size(); ++s)
            if (unit.surfaceDeltas[s].size() != surfaces->features[s].surface.controlPoints.size())
                return Error{"identity unit '" + unit.name + "' does not fit surface " + std::to_string(s) + "'s net"};
    }
    IdentityDisplacer out;
    out.modes_ = static_cast<int>(units.units.size());
    out.perMode_.assign(static_cast<size_t>(document.logicalCount()) * units.units.size(), glm::dvec3(0.0));
    for (int logical = 0; logical < document.logicalCount(); ++logical) {
        glm::dvec3* row = &out.perMode_[static_cast<size_t>(logical) * units.units.size()];
        const ControlPointRef* onSurface = nullptr;
        for (const ControlPointRef& ref : document.copies(logical))
            if (ref.kind == ControlPointRef::Kind::Surface) {
                onSurface = &ref;
                break;
            }
        if (onSurface) {
            const Surface<double>& s = surfaces->features[static_cast<size_t>(onSurface->feature)].surface;
            const size_t index = static_cast<size_t>(onSurface->row) * static_cast<size_t>(s.cols) +
                                 static_cast<size_t>(onSurface->col);
            for (size_t m = 0; m < units.units.size(); ++m)
                row[m] = glm::dvec3(units.units[m].surfaceDeltas[static_cast<size_t>(onSurface->feature)][index]);
            continue;
        }
        const Foot foot = closestOnModel(*surfaces, document.position(logical));
        const Surface<double>& s = surfaces->features[static_cast<size_t>(foot.surface)].surface;
        for (size_t m = 0; m < units.units.size(); ++m)
            row[m] = deltaAt(s, units.units[m].surfaceDeltas[static_cast<size_t>(foot.surface)], foot.u, foot.v);
    }
    return out;
}

std::vector<glm::dvec3> IdentityDisplacer::displacements(std::span<const double> dw) const {
    const size_t logicals = modes_ ? perMode_.size() / static_cast<size_t>(modes_) : 0;
    const size_t modes = std::min(dw.size(), static_cast<size_t>(modes_));
    std::vector<glm::dvec3> out(logicals, glm::dvec3(0.0));
    for (size_t p = 0; p < logicals; ++p) {  // a point's modes lie side by side
        const glm::dvec3* row = &perMode_[p * static_cast<size_t>(modes_)];
        glm::dvec3 sum(0.0);
        for (size_t m = 0; m < modes; ++m) sum += dw[m] * row[m];
        out[p] = sum;
    }
    return out;
}

}  // namespace mf
