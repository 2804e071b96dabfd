#include "core/model/identity_space.h"

#include "core/nurbs/homogeneous.h"
#include "core/util/format.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace mf {
namespace {

// The surface with control points `deltas` (weights 1) in place of its own: S(u, v) of it is the
// displacement the deltas make at (u, v) on a polynomial surface.
Surface<double> deltaSurface(const Surface<double>& s, const DeltaNet& deltas) {
    Surface<double> d = s;
    for (size_t k = 0; k < d.controlPoints.size(); ++k)
        d.controlPoints[k] = homogeneous(Vec3<double>(deltas[k].x, deltas[k].y, deltas[k].z), 1.0);
    return d;
}

// The Cholesky factor L (lower, row-major n x n) of the symmetric positive definite a; false if not.
bool choleskyFactor(std::vector<double>& a, int n) {
    for (int j = 0; j < n; ++j) {
        double d = a[static_cast<size_t>(j * n + j)];
        for (int k = 0; k < j; ++k) d -= a[static_cast<size_t>(j * n + k)] * a[static_cast<size_t>(j * n + k)];
        if (!(d > 0)) return false;
        const double l = std::sqrt(d);
        a[static_cast<size_t>(j * n + j)] = l;
        for (int i = j + 1; i < n; ++i) {
            double s = a[static_cast<size_t>(i * n + j)];
            for (int k = 0; k < j; ++k) s -= a[static_cast<size_t>(i * n + k)] * a[static_cast<size_t>(j * n + k)];
            a[static_cast<size_t>(i * n + j)] = s / l;
        }
    }
    return true;
}

void choleskySolve(const std::vector<double>& l, int n, std::vector<double>& b) {
    for (int i = 0; i < n; ++i) {
        double s = b[static_cast<size_t>(i)];
        for (int k = 0; k < i; ++k) s -= l[static_cast<size_t>(i * n + k)] * b[static_cast<size_t>(k)];
        b[static_cast<size_t>(i)] = s / l[static_cast<size_t>(i * n + i)];
    }
    for (int i = n - 1; i >= 0; --i) {
        double s = b[static_cast<size_t>(i)];
        for (int k = i + 1; k < n; ++k) s -= l[static_cast<size_t>(k * n + i)] * b[static_cast<size_t>(k)];
        b[static_cast<size_t>(i)] = s / l[static_cast<size_t>(i * n + i)];
    }
}

}  // namespace

Result<IdentitySpace> IdentitySpace::create(const SurfaceModel& generic, const ExpressionSet& units,
                                            std::vector<SurfacePoint> landmarks) {
    if (units.units.empty()) return Error{"the identity space has no units"};
    for (const ExpressionUnit& unit : units.units) {
        if (unit.surfaceDeltas.size() != generic.features.size())
            return Error{"identity unit '" + unit.name + "' has " + std::to_string(unit.surfaceDeltas.size()) +
                         " delta nets for the face's " + std::to_string(generic.features.size()) + " surfaces"};
        for (size_t s = 0; s < generic.features.size(); ++s)
            if (unit.surfaceDeltas[s].size() != generic.features[s].surface.controlPoints.size())
                return Error{"identity unit '" + unit.name + "' does not fit surface " + std::to_string(s) + "'s net"};
    }
    for (const SurfacePoint& p : landmarks)
        if (p.surface < 0 || static_cast<size_t>(p.surface) >= generic.features.size())
            return Error{"a landmark lies on surface " + std::to_string(p.surface) + ", which the face lacks"};
    IdentitySpace space;
    space.generic_ = generic;
    space.units_ = units;
    space.landmarks_ = std::move(landmarks);
    for (const SurfacePoint& p : space.landmarks_) space.genericLandmarks_.push_back(pointOn(generic, p));
    for (const ExpressionUnit& unit : units.units) {
        std::vector<glm::dvec3> d;
        for (const SurfacePoint& p : space.landmarks_) {
            const size_t s = static_cast<size_t>(p.surface);
            d.push_back(surfacePoint(deltaSurface(generic.features[s].surface, unit.surfaceDeltas[s]), p.u, p.v));
        }
        space.landmarkDerivatives_.push_back(std::move(d));
    }
    // The Gram matrix of the units over every stored control point, for the projection.
    const int n = space.modes();
    std::vector<double> gram(static_cast<size_t>(n * n), 0.0);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) {
            double sum = 0;
            for (size_t s = 0; s < generic.features.size(); ++s) {
                const DeltaNet& a = units.units[static_cast<size_t>(i)].surfaceDeltas[s];
                const DeltaNet& b = units.units[static_cast<size_t>(j)].surfaceDeltas[s];
                for (size_t k = 0; k < a.size(); ++k) sum += a[k].x * b[k].x + a[k].y * b[k].y + a[k].z * b[k].z;
            }
            gram[static_cast<size_t>(i * n + j)] = gram[static_cast<size_t>(j * n + i)] = sum;
        }
    if (!choleskyFactor(gram, n)) return Error{"the identity units are linearly dependent"};
    space.gramFactor_ = std::move(gram);
    return space;
}

SurfaceModel IdentitySpace::face(std::span<const double> w) const {
    SurfaceModel out = generic_;
    for (size_t i = 0; i < w.size() && i < units_.units.size(); ++i) {
        if (w[i] == 0) continue;
        for (size_t s = 0; s < out.features.size(); ++s) {
            std::vector<Vec4<double>>& points = out.features[s].surface.controlPoints;
            const DeltaNet& d = units_.units[i].surfaceDeltas[s];
            for (size_t k = 0; k < points.size(); ++k)
                points[k] = homogeneous(cartesian(points[k]) + w[i] * Vec3<double>(d[k].x, d[k].y, d[k].z), points[k].w);
        }
    }
    return out;
}

std::vector<glm::dvec3> IdentitySpace::landmarks(std::span<const double> w) const {
    std::vector<glm::dvec3> out = genericLandmarks_;
    for (size_t i = 0; i < w.size() && i < landmarkDerivatives_.size(); ++i)
        for (size_t l = 0; l < out.size(); ++l) out[l] += w[i] * landmarkDerivatives_[i][l];
    return out;
}

Result<IdentitySpace::Projection> IdentitySpace::project(const SurfaceModel& face) const {
    if (face.features.size() != generic_.features.size())
        return Error{"the face has " + std::to_string(face.features.size()) + " surfaces, the identity space " +
                     std::to_string(generic_.features.size())};
    std::vector<std::vector<glm::dvec3>> offset(face.features.size());
    for (size_t s = 0; s < face.features.size(); ++s) {
        const auto& points = face.features[s].surface.controlPoints;
        const auto& base = generic_.features[s].surface.controlPoints;
        if (points.size() != base.size())
            return Error{"surface " + std::to_string(s) + " has a " + std::to_string(points.size()) +
                         "-point net, the identity space's has " + std::to_string(base.size())};
        for (size_t k = 0; k < points.size(); ++k) offset[s].push_back(cartesian(points[k]) - cartesian(base[k]));
    }
    const int n = modes();
    Projection out;
    out.weights.assign(static_cast<size_t>(n), 0.0);
    for (int i = 0; i < n; ++i)
        for (size_t s = 0; s < offset.size(); ++s) {
            const DeltaNet& d = units_.units[static_cast<size_t>(i)].surfaceDeltas[s];
            for (size_t k = 0; k < d.size(); ++k)
                out.weights[static_cast<size_t>(i)] += glm::dot(glm::dvec3(d[k]), offset[s][k]);
        }
    choleskySolve(gramFactor_, n, out.weights);
    double sum2 = 0;
    size_t count = 0;
    for (size_t s = 0; s < offset.size(); ++s)
        for (size_t k = 0; k < offset[s].size(); ++k) {
            glm::dvec3 r = offset[s][k];
            for (int i = 0; i < n; ++i)
                r -= out.weights[static_cast<size_t>(i)] * glm::dvec3(units_.units[static_cast<size_t>(i)].surfaceDeltas[s][k]);
            const double e = glm::length(r);
            sum2 += e * e, ++count;
            out.residualMax = std::max(out.residualMax, e);
        }
    out.residualRms = count ? std::sqrt(sum2 / static_cast<double>(count)) : 0.0;
    double w2 = 0;
    for (double w : out.weights) w2 += w * w;
    out.mahalanobis = std::sqrt(w2);
    return out;
}

Result<std::vector<double>> IdentitySpace::changeMeasurement(std::span<const glm::dvec3> landmarks,
                                                             std::span<const double> w, const Measurement& target,
                                                             double deltaCm, std::span<const Measurement> held) const {
    const size_t n = static_cast<size_t>(modes());
    std::vector<const Measurement*> constrained = {&target};
    for (const Measurement& m : held)
        if (m.name != target.name) constrained.push_back(&m);
    const size_t c = constrained.size();
    std::vector<double> goal(c);
    for (size_t k = 0; k < c; ++k) goal[k] = measure(*constrained[k], landmarks) + (k == 0 ? deltaCm : 0.0);

    std::vector<double> out(n, 0.0);
    std::copy_n(w.begin(), std::min(w.size(), n), out.begin());
    std::vector<glm::dvec3> at(landmarks.begin(), landmarks.end());
    std::vector<double> gradients(c * n), normal(c * c), residual(c);
    for (int iteration = 0; iteration < 20; ++iteration) {
        for (size_t l = 0; l < at.size(); ++l) {
            at[l] = landmarks[l];
            for (size_t i = 0; i < n; ++i) {
                const double dw = out[i] - (i < w.size() ? w[i] : 0.0);
                if (dw != 0) at[l] += dw * landmarkDerivatives_[i][l];
            }
        }
        double worst = 0;
        for (size_t k = 0; k < c; ++k) {
            residual[k] = goal[k] - measure(*constrained[k], at);
            worst = std::max(worst, std::abs(residual[k]));
            for (size_t i = 0; i < n; ++i) gradients[k * n + i] = measureDerivative(*constrained[k], at, landmarkDerivatives_[i]);
        }
        if (worst <= 1e-6) return out;
        // The minimum-norm step of G dw = r: dw = G^T (G G^T)^-1 r.
        for (size_t a = 0; a < c; ++a)
            for (size_t b = 0; b < c; ++b) {
                double sum = 0;
                for (size_t i = 0; i < n; ++i) sum += gradients[a * n + i] * gradients[b * n + i];
                normal[a * c + b] = sum;
            }
        if (!choleskyFactor(normal, static_cast<int>(c)))
            return Error{"the identity units cannot change " + target.name + " while holding the other measurements"};
        choleskySolve(normal, static_cast<int>(c), residual);
        for (size_t i = 0; i < n; ++i)
            for (size_t k = 0; k < c; ++k) out[i] += gradients[k * n + i] * residual[k];
    }
    return Error{target.name + " does not reach a change of " + formatNumber(deltaCm) + " cm in the identity space"};
}

std::vector<double> randomIdentityWeights(unsigned long long seed, double sigma, int modes) {
    std::mt19937_64 engine(seed);
    // A uniform double in (0, 1] from the engine's top 53 bits.
    const auto uniform = [&engine] { return (static_cast<double>(engine() >> 11) + 1.0) / 9007199254740992.0; };
    std::vector<double> w;
    while (static_cast<int>(w.size()) < modes) {
        const double r = std::sqrt(-2.0 * std::log(uniform())), angle = 6.283185307179586 * uniform();
        w.push_back(sigma * r * std::cos(angle));
        if (static_cast<int>(w.size()) < modes) w.push_back(sigma * r * std::sin(angle));
    }
    return w;
}

double implausibleMahalanobis(int modes) {
    // The chi distribution's 99.9th percentile by the Wilson-Hilferty approximation of chi^2:
    // k (1 - 2/(9k) + z sqrt(2/(9k)))^3 with z = 3.0902 (the normal's 99.9th percentile).
    const double k = modes, z = 3.0902;
    const double c = 1 - 2 / (9 * k) + z * std::sqrt(2 / (9 * k));
    return std::sqrt(k * c * c * c);
}

}  // namespace mf
