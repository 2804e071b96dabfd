#include "core/mesh/welded_mesh.h"

#include "core/io/zsm.h"
#include "core/model/expression_pose.h"

#include <catch2/catch.hpp>

#include <map>
#include <set>

using namespace mf;

namespace {

const std::string kGenericFace = std::string(MIMICFACE_ASSETS_DIR) + "/generic_face.zsm";

struct Topology {
    size_t edges = 0, boundaryEdges = 0, nonManifoldEdges = 0, repeatedDirectedEdges = 0;
    int boundaryLoops = 0;
    long long euler = 0;  // V - E + F over the vertices triangles use
};

Topology topology(const WeldedMesh& mesh) {
    std::map<std::pair<uint32_t, uint32_t>, int> undirected, directed;
    std::set<uint32_t> used;
    for (size_t t = 0; t < mesh.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = mesh.indices[t + k], b = mesh.indices[t + (k + 1) % 3];
            ++directed[{a, b}];
            ++undirected[{std::min(a, b), std::max(a, b)}];
            used.insert(a);
        }
    Topology topo;
    topo.edges = undirected.size();
    std::map<uint32_t, std::vector<uint32_t>> boundaryNext;
    for (const auto& [e, n] : undirected) {
        if (n == 1) ++topo.boundaryEdges;
        if (n > 2) ++topo.nonManifoldEdges;
    }
    for (const auto& [e, n] : directed) {
        if (n > 1) ++topo.repeatedDirectedEdges;
        if (undirected[{std::min(e.first, e.second), std::max(e.first, e.second)}] == 1)
            boundaryNext[e.first].push_back(e.second);
    }
    // Walk the boundary edges into loops.
    std::set<std::pair<uint32_t, uint32_t>> visited;
    for (const auto& [from, tos] : boundaryNext)
        for (uint32_t to : tos) {
            if (visited.count({from, to})) continue;
            ++topo.boundaryLoops;
            uint32_t a = from, b = to;
            while (visited.insert({a, b}).second) {
                const auto it = boundaryNext.find(b);
                if (it == boundaryNext.end()) break;
                a = b;
                b = it->second.front();
            }
        }
    topo.euler = static_cast<long long>(used.size()) - static_cast<long long>(topo.edges) +
                 static_cast<long long>(mesh.triangleCount());
    return topo;
}

}  // namespace

TEST_CASE("the welded mesh of the generic face is watertight: one disk, closed at every T-junction",
          "[mesh][welded-mesh]") {
    auto face = readZsm(kGenericFace);
    REQUIRE(face.ok());
    for (int n : {5, 16, 33}) {
        auto mesh = buildWeldedMesh(surfacesOf(*face), n);
        REQUIRE(mesh.ok());
        const Topology topo = topology(*mesh);
        INFO("N " << n << ": " << mesh->vertexCount() << " vertices, " << mesh->triangleCount() << " triangles, "
                  << mesh->weldedVertices << " welded, " << mesh->junctionVertices << " at T-junctions; " << topo.edges
                  << " edges, " << topo.boundaryEdges << " on the boundary in " << topo.boundaryLoops
                  << " loops, Euler " << topo.euler);
        CHECK(mesh->weldedVertices > 0);
        CHECK(mesh->junctionVertices > 0);  // the face's sides are shared in pieces
        // The 21 surfaces tile a disk: one boundary loop (the face's outline, no crack anywhere).
        CHECK(topo.boundaryLoops == 1);
        // Manifold and consistently oriented: every edge in at most two triangles, each directed
        // edge once (the first generic face's folded brow patches overlapped on one sliver).
        CHECK(topo.nonManifoldEdges == 0);
        CHECK(topo.repeatedDirectedEdges == 0);
        CHECK(topo.euler == 1 + static_cast<long long>(topo.repeatedDirectedEdges) / 2);
        // Triangles face the way the surfaces' normals do; not all: near some patch corners (the
        // brows' ends, the upper lids, beside the nose) the surfaces turn over in small spots:
        // 20 of 778 triangles at N 5, 0.2 % at N 33.
        size_t agree = 0;
        for (size_t t = 0; t < mesh->indices.size(); t += 3) {
            const glm::dvec3 &a = mesh->positions[mesh->indices[t]], &b = mesh->positions[mesh->indices[t + 1]],
                             &c = mesh->positions[mesh->indices[t + 2]];
            const glm::dvec3 n = mesh->normals[mesh->indices[t]] + mesh->normals[mesh->indices[t + 1]] +
                                 mesh->normals[mesh->indices[t + 2]];
            agree += glm::dot(glm::cross(b - a, c - a), n) > 0;
        }
        CHECK(agree >= mesh->triangleCount() * 95 / 100);
    }
}

TEST_CASE("the welded mesh evaluates on a posed face with the same topology", "[mesh][welded-mesh]") {
    auto face = readZsm(kGenericFace);
    REQUIRE(face.ok());
    auto mesh = buildWeldedMesh(surfacesOf(*face), 9);
    REQUIRE(mesh.ok());
    // An affine delta moves every curve by the same map whatever its control polygon, so surfaces
    // that share a boundary curve (with different control points) still meet when posed.
    ExpressionSet set;
    ExpressionUnit stretch{"stretch", {}};
    for (const auto& f : face->features) {
        DeltaNet net;
        for (const auto& p : f.surface.controlPoints) {
            const glm::dvec3 c(cartesian(p));
            net.emplace_back(0.02 * c.x, -0.1 * c.y + 0.03 * c.z, 0.05 * c.x, 0.0);
        }
        stretch.surfaceDeltas.push_back(std::move(net));
    }
    set.units.push_back(std::move(stretch));
    const std::vector<ExpressionWeight> jaw = {{"stretch", 1.0}};
    auto posed = poseFace(*face, set, jaw);
    REQUIRE(posed.ok());
    std::vector<glm::dvec3> positions, normals;
    REQUIRE(evaluateWeldedMesh(*mesh, surfacesOf(*posed), positions, normals).ok());
    REQUIRE(positions.size() == mesh->vertexCount());
    // Every source of a welded vertex still agrees on the posed face (shared points share deltas).
    double gap = 0, moved = 0;
    for (size_t k = 0; k < mesh->vertexCount(); ++k) {
        moved = std::max(moved, glm::distance(positions[k], mesh->positions[k]));
        for (uint32_t q = mesh->sourceStart[k]; q < mesh->sourceStart[k + 1]; ++q) {
            const MeshVertexSource& s = mesh->sources[q];
            gap = std::max(
                gap, glm::distance(positions[k],
                                   surfacePoint(posed->features[static_cast<size_t>(s.surface)].surface, s.u, s.v)));
        }
        CHECK(glm::length(normals[k]) == Approx(1.0));
    }
    CHECK(moved > 0.5);  // cm
    CHECK(gap < 1e-9);
    SurfaceModel fewer = *face;
    fewer.features.resize(3);
    CHECK(evaluateWeldedMesh(*mesh, surfacesOf(fewer), positions, normals).message().find("the model has 3") != std::string::npos);
    CHECK(buildWeldedMesh(surfacesOf(*face), 1).error().message == "points per side 1 is outside 2..1024");
    CHECK(buildWeldedMesh({}, 4).error().message == "the model has no surfaces");
}
