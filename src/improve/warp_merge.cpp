#include "improve/warp_merge.h"

#include "mesh/face_key.h"

#include "vdbmesh/improve/corner_warp.h"

#include <algorithm>
#include <numeric>

namespace vdbmesh::detail {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// A positive tet's faces, each counter-clockwise seen from outside.
constexpr int kTetFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

struct StarScore
{
    std::uint64_t warnings = 0;
    double minJacobian = std::numeric_limits<double>::infinity();

    void add(const ElementQuality& q)
    {
        warnings += isWarningElement(ElementShape::TET, q);
        minJacobian = std::min(minJacobian, q.scaledJacobian);
    }
};

// Directed edges (u, v) that make one path or one cycle (`closed` says which): no vertex
// starts or ends two of them, and walking from the path's start (or anywhere on a cycle)
// passes every edge.
bool
onePathOrCycle(std::vector<std::pair<std::uint32_t, std::uint32_t>> edges, bool* closed = nullptr)
{
    if (edges.empty()) return false;
    std::vector<std::uint32_t> ends;
    for (const auto& e : edges) ends.push_back(e.second);
    std::sort(edges.begin(), edges.end());
    std::sort(ends.begin(), ends.end());
    for (std::size_t i = 1; i < edges.size(); ++i) {
        if (edges[i].first == edges[i - 1].first || ends[i] == ends[i - 1]) return false;
    }
    // The start: a vertex that ends no edge (a path), else any (a cycle).
    std::uint32_t start = edges[0].first;
    bool cycle = true;
    for (const auto& e : edges) {
        if (!std::binary_search(ends.begin(), ends.end(), e.first)) {
            start = e.first;
            cycle = false;
            break;
        }
    }
    if (closed) *closed = cycle;
    auto next = [&](std::uint32_t u) {
        const auto it =
            std::lower_bound(edges.begin(), edges.end(), std::make_pair(u, std::uint32_t(0)));
        return it != edges.end() && it->first == u ? it->second : kNone;
    };
    std::size_t walked = 0;
    for (std::uint32_t u = start; walked < edges.size();) {
        u = next(u);
        if (u == kNone) break;
        ++walked;
        if (u == start) break;
    }
    return walked == edges.size();
}

int
findRoot(std::vector<int>& parent, int v)
{
    while (parent[std::size_t(v)] != v)
        v = parent[std::size_t(v)] = parent[std::size_t(parent[std::size_t(v)])];
    return v;
}

// The link of the target (the faces opposite it) is a disc: connected, every edge in one or
// two of its triangles, the edges in one being exactly the rim's `rimEdges`, and Euler
// characteristic 1 (a connected orientable surface with one boundary circle and chi = 1 has
// genus 0).
bool
linkIsDisc(const std::vector<std::array<std::uint32_t, 3>>& link, std::size_t rimEdges)
{
    if (link.empty()) return false;
    std::vector<std::uint32_t> vertices;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const auto& t : link) {
        for (int i = 0; i < 3; ++i) {
            vertices.push_back(t[std::size_t(i)]);
            edges.emplace_back(std::min(t[std::size_t(i)], t[std::size_t((i + 1) % 3)]),
                std::max(t[std::size_t(i)], t[std::size_t((i + 1) % 3)]));
        }
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    std::sort(edges.begin(), edges.end());
    std::size_t uniqueEdges = 0, single = 0;
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i + 1;
        while (j < edges.size() && edges[j] == edges[i]) ++j;
        if (j - i > 2) return false;
        single += j - i == 1;
        ++uniqueEdges;
        i = j;
    }
    if (single != rimEdges) return false;
    if (std::int64_t(vertices.size()) - std::int64_t(uniqueEdges) + std::int64_t(link.size()) != 1)
        return false;
    std::vector<int> parent(vertices.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto index = [&](std::uint32_t v) {
        return int(std::lower_bound(vertices.begin(), vertices.end(), v) - vertices.begin());
    };
    for (const auto& t : link) {
        parent[std::size_t(findRoot(parent, index(t[1])))] = findRoot(parent, index(t[0]));
        parent[std::size_t(findRoot(parent, index(t[2])))] = findRoot(parent, index(t[0]));
    }
    const int root = findRoot(parent, 0);
    for (std::size_t v = 1; v < vertices.size(); ++v) {
        if (findRoot(parent, int(v)) != root) return false;
    }
    // A surface, not just a connected set of triangles: around each vertex, the edges opposite
    // it make one path or one cycle (two discs touching at a vertex would pass the counts).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> around;
    for (std::uint32_t w : vertices) {
        around.clear();
        for (const auto& t : link) {
            for (int i = 0; i < 3; ++i) {
                if (t[std::size_t(i)] == w)
                    around.emplace_back(t[std::size_t((i + 1) % 3)], t[std::size_t((i + 2) % 3)]);
            }
        }
        if (!onePathOrCycle(around)) return false;
    }
    return true;
}

}  // namespace

bool
tryMerge(const MeshElements& mesh, const NodeElements& stars, SurfaceIndex& surface,
    SurfaceIndex::Marks& marks, const std::vector<bool>& removedNode,
    const std::vector<std::uint32_t>& merged, std::uint32_t target)
{
    std::vector<std::uint64_t> region;
    auto addStar = [&](std::uint32_t v) {
        region.insert(region.end(), stars.elements.begin() + std::ptrdiff_t(stars.first[v]),
            stars.elements.begin() + std::ptrdiff_t(stars.first[v + 1]));
    };
    addStar(target);
    for (std::uint32_t m : merged) addStar(m);
    std::sort(region.begin(), region.end());
    region.erase(std::unique(region.begin(), region.end()), region.end());
    auto isMerged = [&](std::uint32_t v) {
        return std::find(merged.begin(), merged.end(), v) != merged.end();
    };

    StarScore before, after;
    std::vector<std::array<std::uint32_t, 4>> changed(region.size());
    std::vector<FaceKey> faces;         // every face at the target, after the merge
    std::vector<FaceKey> boundaryKeys;  // those whose nodes are all surface nodes
    std::vector<SurfaceTriangle> boundaryTriangles;
    std::vector<std::array<std::uint32_t, 3>> link;
    std::vector<std::size_t> moved;  // region slots of the tets that change but stay
    for (std::size_t k = 0; k < region.size(); ++k) {
        const std::uint64_t el = region[k];
        const std::uint32_t* n = mesh.nodes(el);
        auto& c = changed[k];
        c[0] = kRemovedElement;
        if (!mesh.isTet(el)) return false;      // a hex or pyramid at a moving node or the target
        if (n[0] == kRemovedElement) continue;  // emptied by an earlier merge
        int atTarget = 0;
        for (int i = 0; i < 4; ++i) {
            c[std::size_t(i)] = isMerged(n[i]) ? target : n[i];
            atTarget += c[std::size_t(i)] == target;
        }
        if (atTarget > 1) {
            c[0] = kRemovedElement;  // no volume left
            continue;
        }
        if (!std::equal(c.begin(), c.end(), n)) {
            if (!(mesh.tetVolumeOf(c.data()) > 0.0)) return false;  // the cheap test first
            moved.push_back(k);
        }
        for (const auto& f : kTetFaces) {
            const SurfaceTriangle t{
                c[std::size_t(f[0])], c[std::size_t(f[1])], c[std::size_t(f[2])]};
            if (t[0] != target && t[1] != target && t[2] != target) {
                link.push_back(t);  // the face opposite the target
                continue;
            }
            faces.push_back(FaceKey::of({t[0], t[1], t[2], 0}, 3));
            if (mesh.surfaceNode(t[0]) && mesh.surfaceNode(t[1]) && mesh.surfaceNode(t[2])) {
                boundaryKeys.push_back(faces.back());
                boundaryTriangles.push_back(t);
            }
        }
    }

    // No node may be left without an element (a piece of the surface would vanish with it).
    std::vector<std::uint64_t> emptied;
    for (std::size_t k = 0; k < region.size(); ++k) {
        if (changed[k][0] == kRemovedElement && mesh.nodes(region[k])[0] != kRemovedElement)
            emptied.push_back(region[k]);
    }
    for (std::uint64_t el : emptied) {
        for (int i = 0; i < 4; ++i) {
            const std::uint32_t v = mesh.nodes(el)[i];
            if (v == target || isMerged(v)) continue;
            bool kept = false;
            for (std::uint64_t j = stars.first[v]; j < stars.first[v + 1] && !kept; ++j) {
                const std::uint64_t other = stars.elements[j];
                kept = mesh.nodes(other)[0] != kRemovedElement &&
                    !std::binary_search(emptied.begin(), emptied.end(), other);
            }
            if (!kept) return false;
        }
    }

    // Every face at the target shared by two tets, or a boundary face of one.
    std::sort(faces.begin(), faces.end());
    std::vector<std::pair<std::uint32_t, std::uint32_t>> rim;
    std::vector<SurfaceTriangle> fan;
    for (std::size_t i = 0; i < faces.size();) {
        std::size_t j = i + 1;
        while (j < faces.size() && faces[j] == faces[i]) ++j;
        if (j - i > 2) return false;
        if (j - i == 1) {
            const auto it = std::find(boundaryKeys.begin(), boundaryKeys.end(), faces[i]);
            if (it == boundaryKeys.end()) return false;  // an inner face left open: a crack
            const SurfaceTriangle& t = boundaryTriangles[std::size_t(it - boundaryKeys.begin())];
            const int at = t[0] == target ? 0 : t[1] == target ? 1 : 2;
            rim.emplace_back(t[std::size_t((at + 1) % 3)], t[std::size_t((at + 2) % 3)]);
            fan.push_back(t);
        }
        i = j;
    }
    // The boundary around the target: one cycle of rim edges (u, v) of its triangles
    // (target, u, v).
    bool closedRim = false;
    if (rim.size() < 3 || !onePathOrCycle(rim, &closedRim) || !closedRim ||
        !linkIsDisc(link, rim.size()))
        return false;

    // The changed tets, before and after (the others are the same on both sides).
    for (std::size_t k = 0; k < region.size(); ++k) {
        const std::uint32_t* n = mesh.nodes(region[k]);
        if (n[0] != kRemovedElement &&
            (changed[k][0] == kRemovedElement ||
                !std::equal(changed[k].begin(), changed[k].end(), n))) {
            before.add(mesh.tetQualityOf(n));
        }
    }
    for (std::size_t k : moved) {
        const ElementQuality q = mesh.tetQualityOf(changed[k].data());
        if (isErrorElement(q) || !(q.scaledJacobian > kMinWarpedJacobian)) return false;
        after.add(q);
    }
    const bool better = after.warnings < before.warnings ||
        (after.warnings == before.warnings && after.minJacobian >= before.minJacobian);
    if (!better) return false;
    const auto stale = [&](const SurfaceTriangle& t) {
        for (std::uint32_t v : t) {
            if (v == target || removedNode[v] || isMerged(v)) return true;
        }
        return false;
    };
    if (surface.crosses(fan, stale, marks)) return false;

    for (const auto& t : fan) surface.add(t);
    for (std::size_t k = 0; k < region.size(); ++k) {
        std::uint32_t* n = mesh.nodes(region[k]);
        if (n[0] != kRemovedElement) std::copy(changed[k].begin(), changed[k].end(), n);
    }
    return true;
}

}  // namespace vdbmesh::detail
