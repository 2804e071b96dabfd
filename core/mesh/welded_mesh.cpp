#include "core/mesh/welded_mesh.h"

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

namespace mf {
namespace {

// Sides of a surface's grid, with their grid vertex (i, j) at position k along the side.
enum Side { kU0, kU1, kV0, kV1 };  // i = 0, i = N-1, j = 0, j = N-1

double gridParameter(double start, double end, int i, int n) {
    return i == n - 1 ? end : start + (end - start) * i / (n - 1);
}

struct Grid {
    int n;
    size_t raw(int surface, int i, int j) const {
        return (static_cast<size_t>(surface) * n + static_cast<size_t>(i)) * n + static_cast<size_t>(j);
    }
    std::pair<int, int> sideVertex(Side side, int k) const {
        switch (side) {
            case kU0:
                return {0, k};
            case kU1:
                return {n - 1, k};
            case kV0:
                return {k, 0};
            default:
                return {k, n - 1};
        }
    }
};

// Welding: a hash of cells of the tolerance's size; a point joins the first earlier point within
// the tolerance in its cell or the 26 around it.
class Welder {
public:
    explicit Welder(double tolerance) : tolerance_(tolerance), cell_(std::max(tolerance, 1e-300)) {}

    // The index of the earlier point p welds to, or `index` (and p is kept) if none.
    size_t add(const glm::dvec3& p, size_t index) {
        const std::array<long long, 3> c = cellOf(p);
        for (long long dx = -1; dx <= 1; ++dx)
            for (long long dy = -1; dy <= 1; ++dy)
                for (long long dz = -1; dz <= 1; ++dz) {
                    const auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
                    if (it == cells_.end()) continue;
                    for (const auto& [q, id] : it->second)
                        if (glm::distance(p, q) <= tolerance_) return id;
                }
        cells_[key(c)].emplace_back(p, index);
        return index;
    }

private:
    std::array<long long, 3> cellOf(const glm::dvec3& p) const {
        return {static_cast<long long>(std::floor(p.x / cell_)), static_cast<long long>(std::floor(p.y / cell_)),
                static_cast<long long>(std::floor(p.z / cell_))};
    }
    static size_t key(const std::array<long long, 3>& c) {
        size_t h = 1469598103934665603ull;
        for (long long v : c) h = (h ^ static_cast<size_t>(v)) * 1099511628211ull;
        return h;
    }
    double tolerance_, cell_;
    std::unordered_map<size_t, std::vector<std::pair<glm::dvec3, size_t>>> cells_;
};

// The parameter in [t0, t1] of the point of curve(t) nearest p (golden-section search: the
// distance is unimodal over one tessellation segment near its foot point).
template <class Curve>
double nearestParameter(const Curve& curve, const glm::dvec3& p, double t0, double t1) {
    constexpr double kRatio = 0.6180339887498949;
    double a = t0, b = t1;
    double c = b - kRatio * (b - a), d = a + kRatio * (b - a);
    double fc = glm::distance(curve(c), p), fd = glm::distance(curve(d), p);
    for (int it = 0; it < 80 && b - a > 1e-15 * std::max(1.0, std::abs(b)); ++it) {
        if (fc < fd) {
            b = d, d = c, fd = fc;
            c = b - kRatio * (b - a);
            fc = glm::distance(curve(c), p);
        } else {
            a = c, c = d, fc = fd;
            d = a + kRatio * (b - a);
            fd = glm::distance(curve(d), p);
        }
    }
    return (a + b) / 2;
}

double distanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::distance(p, a + t * ab);
}

struct Insertion {
    double t;
    uint32_t vertex;
};

}  // namespace

Result<WeldedMesh> buildWeldedMesh(std::span<const Surface<double>> surfaces, int pointsPerSide,
                                   double relativeTolerance) {
    const int n = pointsPerSide;
    if (n < 2 || n > 1024) return Error{"points per side " + std::to_string(n) + " is outside 2..1024"};
    if (!(relativeTolerance > 0 && relativeTolerance < 1e-2)) return Error{"the weld tolerance must be in (0, 0.01)"};
    if (surfaces.empty()) return Error{"the model has no surfaces"};
    for (size_t s = 0; s < surfaces.size(); ++s)
        if (Status st = validateSurface(surfaces[s]); !st) return Error{"surface " + std::to_string(s) + ": " + st.message()};
    const int surfaceCount = static_cast<int>(surfaces.size());
    const Grid grid{n};

    glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (const Surface<double>& surf : surfaces)
        for (const auto& p : surf.controlPoints) {
            lo = glm::min(lo, glm::dvec3(cartesian(p)));
            hi = glm::max(hi, glm::dvec3(cartesian(p)));
        }
    const double tolerance = relativeTolerance * std::max(glm::distance(lo, hi), 1e-12);

    // 1. Grid points, welded in order: each raw grid vertex maps to the first point it coincides with.
    const size_t rawCount = grid.raw(surfaceCount, 0, 0);
    std::vector<glm::dvec3> rawPoints(rawCount);
    std::vector<size_t> root(rawCount);
    Welder welder(tolerance);
    for (int s = 0; s < surfaceCount; ++s) {
        const Surface<double>& surf = surfaces[static_cast<size_t>(s)];
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const size_t r = grid.raw(s, i, j);
                rawPoints[r] = surfacePoint(surf, gridParameter(surf.uStart(), surf.uEnd(), i, n),
                                            gridParameter(surf.vStart(), surf.vEnd(), j, n));
                root[r] = welder.add(rawPoints[r], r);
            }
    }
    WeldedMesh mesh;
    std::vector<uint32_t> vertexOf(rawCount);
    std::vector<std::vector<MeshVertexSource>> sourcesOf;
    for (size_t r = 0; r < rawCount; ++r) {
        const int s = static_cast<int>(r / (static_cast<size_t>(n) * n));
        const int i = static_cast<int>(r / n % n), j = static_cast<int>(r % n);
        const Surface<double>& surf = surfaces[static_cast<size_t>(s)];
        const MeshVertexSource source{s, gridParameter(surf.uStart(), surf.uEnd(), i, n),
                                      gridParameter(surf.vStart(), surf.vEnd(), j, n)};
        if (root[r] == r) {
            vertexOf[r] = static_cast<uint32_t>(sourcesOf.size());
            sourcesOf.push_back({source});
        } else {
            vertexOf[r] = vertexOf[root[r]];
            sourcesOf[vertexOf[r]].push_back(source);
            ++mesh.weldedVertices;
        }
    }
    // The surfaces each vertex belongs to (it may not be inserted into their own sides).
    const auto onSurface = [&](uint32_t vertex, int s) {
        for (const MeshVertexSource& src : sourcesOf[vertex])
            if (src.surface == s) return true;
        return false;
    };

    // 2. T-junctions: other surfaces' boundary vertices lying on a side, inside one of its segments.
    std::vector<uint32_t> boundary;  // every vertex on some surface's side, once
    {
        std::vector<bool> seen(sourcesOf.size(), false);
        for (int s = 0; s < surfaceCount; ++s)
            for (Side side : {kU0, kU1, kV0, kV1})
                for (int k = 0; k < n; ++k) {
                    const auto [i, j] = grid.sideVertex(side, k);
                    const uint32_t v = vertexOf[grid.raw(s, i, j)];
                    if (!seen[v]) seen[v] = true, boundary.push_back(v);
                }
    }
    std::map<std::array<int, 3>, std::vector<Insertion>> insertions;  // (surface, side, segment)
    for (int s = 0; s < surfaceCount; ++s) {
        const Surface<double>& surf = surfaces[static_cast<size_t>(s)];
        for (Side side : {kU0, kU1, kV0, kV1}) {
            const bool alongV = side == kU0 || side == kU1;  // the side's parameter is v
            const double fixed = side == kU0   ? surf.uStart()
                                 : side == kU1 ? surf.uEnd()
                                 : side == kV0 ? surf.vStart()
                                               : surf.vEnd();
            const auto curve = [&](double t) {
                return alongV ? surfacePoint(surf, fixed, t) : surfacePoint(surf, t, fixed);
            };
            const double start = alongV ? surf.vStart() : surf.uStart(), end = alongV ? surf.vEnd() : surf.uEnd();
            std::vector<glm::dvec3> points(static_cast<size_t>(n));
            std::vector<double> params(static_cast<size_t>(n)), slack(static_cast<size_t>(n - 1));
            glm::dvec3 boxLo(HUGE_VAL), boxHi(-HUGE_VAL);
            double maxSlack = 0;
            for (int k = 0; k < n; ++k) {
                const auto [i, j] = grid.sideVertex(side, k);
                points[static_cast<size_t>(k)] = rawPoints[grid.raw(s, i, j)];
                params[static_cast<size_t>(k)] = gridParameter(start, end, k, n);
                boxLo = glm::min(boxLo, points[static_cast<size_t>(k)]);
                boxHi = glm::max(boxHi, points[static_cast<size_t>(k)]);
            }
            // How far the curve may stray from each chord (a cheap filter before the exact search):
            // the chord's length, or twice the farthest of three samples. Generous on purpose: sides
            // are chains of curve pieces joined C0, and a kink inside a segment (a mouth corner)
            // strays far more than the segment's midpoint shows.
            for (int k = 0; k + 1 < n; ++k) {
                const glm::dvec3 &a = points[static_cast<size_t>(k)], &b = points[static_cast<size_t>(k + 1)];
                const double t0 = params[static_cast<size_t>(k)], t1 = params[static_cast<size_t>(k + 1)];
                double stray = glm::distance(a, b);
                for (double f : {0.25, 0.5, 0.75})
                    stray = std::max(stray, 2 * distanceToSegment(curve(t0 + f * (t1 - t0)), a, b));
                slack[static_cast<size_t>(k)] = stray + 2 * tolerance;
                maxSlack = std::max(maxSlack, slack[static_cast<size_t>(k)]);
            }
            for (uint32_t v : boundary) {
                if (onSurface(v, s)) continue;
                const MeshVertexSource& src = sourcesOf[v][0];
                const Surface<double>& other = surfaces[static_cast<size_t>(src.surface)];
                const glm::dvec3 p = surfacePoint(other, src.u, src.v);
                if (glm::any(glm::lessThan(p, boxLo - maxSlack)) || glm::any(glm::greaterThan(p, boxHi + maxSlack)))
                    continue;
                for (int k = 0; k + 1 < n; ++k) {
                    const glm::dvec3 &a = points[static_cast<size_t>(k)], &b = points[static_cast<size_t>(k + 1)];
                    if (distanceToSegment(p, a, b) > slack[static_cast<size_t>(k)]) continue;
                    const double t =
                        nearestParameter(curve, p, params[static_cast<size_t>(k)], params[static_cast<size_t>(k + 1)]);
                    if (glm::distance(curve(t), p) > tolerance) continue;
                    if (glm::distance(p, a) <= tolerance || glm::distance(p, b) <= tolerance)
                        break;  // a corner: welded
                    insertions[{s, side, k}].push_back({t, v});
                    ++mesh.junctionVertices;
                    break;
                }
            }
        }
    }
    for (auto& [key, list] : insertions)
        std::sort(list.begin(), list.end(), [](const Insertion& a, const Insertion& b) { return a.t < b.t; });

    // 3. Triangles: two per grid quad, with the inserted vertices on their boundary edges.
    const auto inserted = [&](int s, Side side, int segment, bool reversed, std::vector<uint32_t>& out) {
        const auto it = insertions.find({s, side, segment});
        if (it == insertions.end()) return false;
        if (reversed)
            for (auto r = it->second.rbegin(); r != it->second.rend(); ++r) out.push_back(r->vertex);
        else
            for (const Insertion& ins : it->second) out.push_back(ins.vertex);
        return true;
    };
    const auto emit = [&](uint32_t a, uint32_t b, uint32_t c) {
        if (a == b || b == c || a == c) return;  // collapsed
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
    };
    struct Edge {
        bool onSide;
        Side side;
        int segment;
        bool reversed;
    };
    for (int s = 0; s < surfaceCount; ++s) {
        const Surface<double>& surf = surfaces[static_cast<size_t>(s)];
        for (int i = 0; i + 1 < n; ++i)
            for (int j = 0; j + 1 < n; ++j) {
                const std::array<int, 2> c00{i, j}, c10{i + 1, j}, c11{i + 1, j + 1}, c01{i, j + 1};
                // (p00, p10, p11) and (p00, p11, p01): counter-clockwise about dS/du x dS/dv.
                const std::array<std::array<std::array<int, 2>, 3>, 2> triangles{{{c00, c10, c11}, {c00, c11, c01}}};
                const std::array<std::array<Edge, 3>, 2> edges{{
                    {{{j == 0, kV0, i, false}, {i + 1 == n - 1, kU1, j, false}, {false, kU0, 0, false}}},
                    {{{false, kU0, 0, false}, {j + 1 == n - 1, kV1, i, true}, {i == 0, kU0, j, true}}},
                }};
                for (int t = 0; t < 2; ++t) {
                    std::array<uint32_t, 3> corner;
                    for (int k = 0; k < 3; ++k)
                        corner[static_cast<size_t>(k)] = vertexOf[grid.raw(s, triangles[t][k][0], triangles[t][k][1])];
                    std::vector<uint32_t> polygon;
                    int split = 0, splitEdge = -1;
                    for (int k = 0; k < 3; ++k) {
                        polygon.push_back(corner[static_cast<size_t>(k)]);
                        const Edge& e = edges[static_cast<size_t>(t)][static_cast<size_t>(k)];
                        if (e.onSide && inserted(s, e.side, e.segment, e.reversed, polygon)) ++split, splitEdge = k;
                    }
                    if (split == 0) {
                        emit(corner[0], corner[1], corner[2]);
                    } else if (split == 1) {
                        // Fan from the corner opposite the split edge (edge k runs from corner k to k + 1).
                        const uint32_t apex = corner[static_cast<size_t>((splitEdge + 2) % 3)];
                        const auto at = std::find(polygon.begin(), polygon.end(), apex);
                        std::rotate(polygon.begin(), at, polygon.end());
                        for (size_t k = 1; k + 1 < polygon.size(); ++k) emit(apex, polygon[k], polygon[k + 1]);
                    } else {
                        double u = 0, v = 0;
                        for (int k = 0; k < 3; ++k) {
                            u += gridParameter(surf.uStart(), surf.uEnd(), triangles[t][k][0], n) / 3;
                            v += gridParameter(surf.vStart(), surf.vEnd(), triangles[t][k][1], n) / 3;
                        }
                        const uint32_t centre = static_cast<uint32_t>(sourcesOf.size());
                        sourcesOf.push_back({{s, u, v}});
                        for (size_t k = 0; k < polygon.size(); ++k)
                            emit(centre, polygon[k], polygon[(k + 1) % polygon.size()]);
                    }
                }
            }
    }

    mesh.sourceStart.push_back(0);
    for (const auto& list : sourcesOf) {
        mesh.sources.insert(mesh.sources.end(), list.begin(), list.end());
        mesh.sourceStart.push_back(static_cast<uint32_t>(mesh.sources.size()));
    }
    if (Status st = evaluateWeldedMesh(mesh, surfaces, mesh.positions, mesh.normals); !st) return st.error();
    return mesh;
}

Status evaluateWeldedMesh(const WeldedMesh& mesh, std::span<const Surface<double>> posed,
                          std::vector<glm::dvec3>& positions, std::vector<glm::dvec3>& normals) {
    const size_t count = mesh.sourceStart.empty() ? 0 : mesh.sourceStart.size() - 1;
    for (const MeshVertexSource& s : mesh.sources)
        if (s.surface < 0 || static_cast<size_t>(s.surface) >= posed.size())
            return Error{"the mesh uses surface " + std::to_string(s.surface) + ", the model has " +
                         std::to_string(posed.size())};
    positions.resize(count);
    normals.resize(count);
    for (size_t k = 0; k < count; ++k) {
        const MeshVertexSource& first = mesh.sources[mesh.sourceStart[k]];
        positions[k] = surfacePoint(posed[static_cast<size_t>(first.surface)], first.u, first.v);
        glm::dvec3 sum(0.0);
        for (uint32_t q = mesh.sourceStart[k]; q < mesh.sourceStart[k + 1]; ++q) {
            const MeshVertexSource& s = mesh.sources[q];
            sum += surfaceNormal(posed[static_cast<size_t>(s.surface)], s.u, s.v);
        }
        const double len = glm::length(sum);
        normals[k] = len > 0 ? sum / len : glm::dvec3(0, 0, 1);
    }
    return {};
}

}  // namespace mf
