#include "tables/cell_boundary.h"

#include "vdbmesh/mesher/cube.h"

#include <numeric>
#include <stdexcept>
#include <tuple>

namespace vdbmesh::detail {

namespace {

// Twice the position of vertex v, as integers: corners at 0/2, edge midpoints at 1.
std::array<int, 3>
doubledPosition(int v)
{
    if (v < kEdgeVertexBase) {
        const auto o = cornerOffset(v);
        return {2 * o[0], 2 * o[1], 2 * o[2]};
    }
    const auto& ec = kEdgeCorners[v - kEdgeVertexBase];
    const auto a = cornerOffset(ec[0]);
    const auto b = cornerOffset(ec[1]);
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

// Rule 2's order. Two cells that share a face see its vertices translated by the same vector,
// so this order, and with it the fan, is the same from both sides.
std::tuple<int, int, int, int>
fanOrderKey(int v)
{
    const auto p = doubledPosition(v);
    return {v < kEdgeVertexBase ? 0 : 1, p[2], p[1], p[0]};
}

// Rule 1: walk the face's corners counter-clockwise (seen from outside), emitting inside
// corners and the edge node of every sign-changing side. On an ambiguous face this yields the
// joined hexagon.
std::vector<int>
facePolygon(unsigned caseIndex, int f)
{
    std::vector<int> polygon;
    const auto& fc = kFaceCorners[f];
    for (int i = 0; i < 4; ++i) {
        const int c = fc[i];
        const int next = fc[(i + 1) % 4];
        if (cornerInside(caseIndex, c)) polygon.push_back(c);
        if (cornerInside(caseIndex, c) != cornerInside(caseIndex, next)) {
            polygon.push_back(kEdgeVertexBase + edgeBetween(c, next));
        }
    }
    bool anyInside = false;
    for (int c : fc) anyInside = anyInside || cornerInside(caseIndex, c);
    if (!anyInside) polygon.clear();
    return polygon;
}

int
findRoot(std::array<int, 8>& parent, int c)
{
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
}

}  // namespace

int
fanStartIndex(const std::vector<int>& polygon)
{
    int best = 0;
    for (int i = 1; i < int(polygon.size()); ++i) {
        if (fanOrderKey(polygon[i]) < fanOrderKey(polygon[best])) best = i;
    }
    return best;
}

std::vector<Triangle>
fanTriangles(const std::vector<int>& polygon, int start)
{
    std::vector<Triangle> triangles;
    const int n = int(polygon.size());
    for (int i = 1; i + 1 < n; ++i) {
        triangles.push_back(
            {polygon[start], polygon[(start + i) % n], polygon[(start + i + 1) % n]});
    }
    return triangles;
}

CellBoundary
buildCellBoundary(unsigned caseIndex)
{
    CellBoundary b;
    b.caseIndex = caseIndex;

    // Components: inside corners sharing a cube face (an edge or a face diagonal) are joined;
    // only body-diagonal opposites (c ^ 7) are not. This is the mesh's 18-connectivity.
    std::array<int, 8> parent{};
    std::iota(parent.begin(), parent.end(), 0);
    for (int a = 0; a < 8; ++a) {
        for (int c = a + 1; c < 8; ++c) {
            if (cornerInside(caseIndex, a) && cornerInside(caseIndex, c) && (a ^ c) != 7) {
                parent[findRoot(parent, a)] = findRoot(parent, c);
            }
        }
    }
    std::array<int, 8> rootComponent;
    rootComponent.fill(-1);
    for (int c = 0; c < 8; ++c) {
        b.cornerComponent[c] = -1;
        if (!cornerInside(caseIndex, c)) continue;
        int& comp = rootComponent[findRoot(parent, c)];
        if (comp < 0) comp = b.componentCount++;
        b.cornerComponent[c] = comp;
    }

    // Faces: polygons, fans, and the segments between consecutive edge nodes. The surface
    // traverses each segment against the face polygon's direction, so that face polygons and
    // surface together form one consistently oriented closed surface.
    std::array<int, kCellVertexCount> surfaceNext;
    surfaceNext.fill(-1);
    for (int f = 0; f < kCubeFaces; ++f) {
        auto& polygon = b.facePolygons[f];
        polygon = facePolygon(caseIndex, f);
        b.faceComponent[f] = -1;
        if (polygon.empty()) continue;
        b.fullFace[f] = polygon.size() == 4 && polygon[0] < kEdgeVertexBase &&
            polygon[1] < kEdgeVertexBase && polygon[2] < kEdgeVertexBase &&
            polygon[3] < kEdgeVertexBase;
        b.faceTriangles[f] = fanTriangles(polygon, fanStartIndex(polygon));
        for (int v : polygon) {
            if (v < kEdgeVertexBase) b.faceComponent[f] = b.cornerComponent[v];
        }
        const int n = int(polygon.size());
        for (int i = 0; i < n; ++i) {
            const int u = polygon[i];
            const int w = polygon[(i + 1) % n];
            if (u >= kEdgeVertexBase && w >= kEdgeVertexBase) {
                if (surfaceNext[w] >= 0) throw std::logic_error("edge node with two successors");
                surfaceNext[w] = u;
            }
        }
    }

    // Loops, each started at its smallest vertex id so the result does not depend on search
    // order; every loop belongs to the component of its edge nodes' inside corners.
    std::array<bool, kCellVertexCount> visited{};
    for (int start = kEdgeVertexBase; start < kEdgeVertexBase + kCubeEdges; ++start) {
        if (!edgeCrosses(caseIndex, start - kEdgeVertexBase) || visited[start]) continue;
        std::vector<int> loop;
        int component = -1;
        for (int v = start; !visited[v]; v = surfaceNext[v]) {
            if (surfaceNext[v] < 0) throw std::logic_error("open surface loop");
            visited[v] = true;
            loop.push_back(v);
            const auto& ec = kEdgeCorners[v - kEdgeVertexBase];
            const int inside = cornerInside(caseIndex, ec[0]) ? ec[0] : ec[1];
            if (component >= 0 && component != b.cornerComponent[inside]) {
                throw std::logic_error("surface loop touching two components");
            }
            component = b.cornerComponent[inside];
        }
        b.loops.push_back(loop);
        b.loopComponent.push_back(component);
    }
    return b;
}

}  // namespace vdbmesh::detail
