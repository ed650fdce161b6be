#include "support/mesh_invariants.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <sstream>
#include <utility>

namespace vdbmesh::test {

namespace {

using Face = std::vector<int>;  // oriented outward from its element, 3 or 4 nodes

/// A face without a heap allocation, for the per-element passes over millions of faces.
struct SmallFace
{
    std::array<int, 4> n{{-1, -1, -1, -1}};
    int size = 0;
};

/// The element's faces, oriented outward; returns how many (4, 5 or 6).
int
outwardFaces(const CheckElement& e, std::array<SmallFace, 6>& out)
{
    const auto& n = e.nodes;
    auto set = [&](int i, std::initializer_list<int> nodes) {
        out[i] = SmallFace{};
        for (int v : nodes) out[i].n[out[i].size++] = v;
    };
    switch (e.kind) {
        case ElementKind::TET:
            set(0, {n[0], n[2], n[1]}), set(1, {n[0], n[1], n[3]}), set(2, {n[1], n[2], n[3]}),
                set(3, {n[0], n[3], n[2]});
            return 4;
        case ElementKind::PYRAMID:
            set(0, {n[0], n[3], n[2], n[1]}), set(1, {n[0], n[1], n[4]}),
                set(2, {n[1], n[2], n[4]});
            set(3, {n[2], n[3], n[4]}), set(4, {n[3], n[0], n[4]});
            return 5;
        case ElementKind::HEX:  // ABAQUS C3D8 faces S1-S6
            set(0, {n[0], n[3], n[2], n[1]}), set(1, {n[4], n[5], n[6], n[7]}),
                set(2, {n[0], n[1], n[5], n[4]});
            set(3, {n[1], n[2], n[6], n[5]}), set(4, {n[2], n[3], n[7], n[6]}),
                set(5, {n[3], n[0], n[4], n[7]});
            return 6;
    }
    return 0;
}

// A face with its cyclic order normalised to start at its smallest node: two faces are the
// same oriented face iff equal, opposite iff one equals the other reversed and normalised
// (`opposite` in checkMeshInvariants).
Face
normalised(Face f)
{
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    return f;
}

void
normalise(SmallFace& f)
{
    std::rotate(
        f.n.begin(), std::min_element(f.n.begin(), f.n.begin() + f.size), f.n.begin() + f.size);
}

Vec3
sub(const Vec3& a, const Vec3& b)
{
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

double
triple(const Vec3& u, const Vec3& v, const Vec3& w)
{
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
        u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// Volume, and the smallest of the element's corner Jacobians (a hex is positive when the
// triple product at each of its corners is).
std::pair<double, double>
elementVolume(const CheckMesh& m, const CheckElement& e)
{
    const auto& p = m.nodes;
    const auto& n = e.nodes;
    if (e.kind == ElementKind::TET) {
        const double v = tetVolume(p[n[0]], p[n[1]], p[n[2]], p[n[3]]);
        return {v, v};
    }
    if (e.kind == ElementKind::PYRAMID) {
        const double a = tetVolume(p[n[0]], p[n[1]], p[n[2]], p[n[4]]);
        const double b = tetVolume(p[n[0]], p[n[2]], p[n[3]], p[n[4]]);
        const double c = tetVolume(p[n[0]], p[n[1]], p[n[3]], p[n[4]]);
        const double d = tetVolume(p[n[1]], p[n[2]], p[n[3]], p[n[4]]);
        return {a + b, std::min({a, b, c, d})};
    }
    // Hex corners: each node with its three neighbours in C3D8 order, right-handed.
    static const int nb[8][3] = {
        {1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
    double minJ = 1e300;
    for (int i = 0; i < 8; ++i) {
        minJ = std::min(minJ,
            triple(sub(p[n[nb[i][0]]], p[n[i]]), sub(p[n[nb[i][1]]], p[n[i]]),
                sub(p[n[nb[i][2]]], p[n[i]])));
    }
    // Volume: five tets of the hex (exact for the planar faces of lattice hexes).
    const int c[8] = {n[0], n[1], n[3], n[2], n[4], n[5], n[7], n[6]};  // back to corner order
    const int kuhn[6][4] = {
        {0, 1, 3, 7}, {0, 5, 1, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 6, 4, 7}};
    double v = 0;
    for (const auto& k : kuhn) v += tetVolume(p[c[k[0]]], p[c[k[1]]], p[c[k[2]]], p[c[k[3]]]);
    return {v, minJ};
}

template<typename... Args>
void
note(InvariantReport& r, Args&&... args)
{
    if (!r.firstProblem.empty()) return;
    std::ostringstream s;
    (s << ... << args);
    r.firstProblem = s.str();
}

}  // namespace

double
tetVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
    return triple(sub(b, a), sub(c, a), sub(d, a)) / 6.0;
}

InvariantReport
checkMeshInvariants(const CheckMesh& mesh, bool allowTransitions)
{
    InvariantReport r;
    r.minVolume = 1e300;

    // Nodes: all used, none twice at the same position.
    std::vector<bool> used(mesh.nodes.size(), false);
    for (const auto& e : mesh.elements) {
        for (int i = 0; i < e.nodeCount(); ++i) used[e.nodes[i]] = true;
    }
    r.unusedNodes = std::size_t(std::count(used.begin(), used.end(), false));
    if (r.unusedNodes) note(r, r.unusedNodes, " unused nodes");
    std::vector<Vec3> sortedNodes = mesh.nodes;
    std::sort(sortedNodes.begin(), sortedNodes.end());
    r.duplicateNodes =
        std::size_t(sortedNodes.end() - std::unique(sortedNodes.begin(), sortedNodes.end()));
    if (r.duplicateNodes) note(r, r.duplicateNodes, " duplicate nodes");

    // Elements: positive, not repeated (a repeat is an element whose sorted nodes equal those
    // of an earlier one; found by sorting, not a map: the checker runs on millions).
    std::vector<std::pair<std::array<int, 8>, std::size_t>> elementKeys(mesh.elements.size());
    for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
        const auto& e = mesh.elements[i];
        std::array<int, 8> key{{-1, -1, -1, -1, -1, -1, -1, -1}};
        std::copy(e.nodes.begin(), e.nodes.begin() + e.nodeCount(), key.begin());
        std::sort(key.begin(), key.begin() + e.nodeCount());
        elementKeys[i] = {key, i};
    }
    std::sort(elementKeys.begin(), elementKeys.end());
    std::vector<bool> repeats(mesh.elements.size(), false);
    for (std::size_t k = 1; k < elementKeys.size(); ++k)
        if (elementKeys[k].first == elementKeys[k - 1].first) repeats[elementKeys[k].second] = true;
    for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
        const auto& e = mesh.elements[i];
        const auto [v, minJ] = elementVolume(mesh, e);
        r.volume += v;
        r.minVolume = std::min(r.minVolume, minJ);
        if (!(minJ > 0)) {
            ++r.nonPositiveElements;
            note(r, "element ", i, " has non-positive volume ", minJ);
        }
        if (repeats[i]) {
            ++r.duplicateElements;
            note(r, "element ", i, " repeats another");
        }
    }

    // Faces: sort all element faces by node set; a matched face is one pair of opposite
    // orientations. (Sorting, not maps: the checker runs on millions of faces; the sorted
    // nodes packed in two words, compared as two integers rather than four.)
    struct FaceRecord
    {
        std::uint64_t key[2];     // sorted nodes, -1 padded, two to a word
        std::array<int, 4> face;  // normalised orientation, -1 padded
        int size;
        bool sameNodes(const FaceRecord& o) const
        {
            return key[0] == o.key[0] && key[1] == o.key[1];
        }
    };
    const auto pack = [](int a, int b) {
        return std::uint64_t(std::uint32_t(a)) << 32 | std::uint32_t(b);
    };
    std::vector<FaceRecord> records;
    records.reserve(mesh.elements.size() * 5);
    std::array<SmallFace, 6> faces;
    for (const auto& e : mesh.elements) {
        const int count = outwardFaces(e, faces);
        for (int k = 0; k < count; ++k) {
            SmallFace& f = faces[k];
            normalise(f);
            std::array<int, 4> sorted = f.n;  // insertion sort: 3 or 4 nodes
            for (std::size_t a = 1; a < std::size_t(f.size); ++a) {
                for (std::size_t b = a; b > 0 && sorted[b - 1] > sorted[b]; --b)
                    std::swap(sorted[b - 1], sorted[b]);
            }
            records.push_back(
                {{pack(sorted[0], sorted[1]), pack(sorted[2], sorted[3])}, f.n, f.size});
        }
    }
    std::sort(records.begin(), records.end(), [](const FaceRecord& a, const FaceRecord& b) {
        return a.key[0] != b.key[0] ? a.key[0] < b.key[0] : a.key[1] < b.key[1];
    });
    std::map<Face, int> unmatched;  // oriented face -> count
    // Both normalised to start at their smallest node, [a, x1 .. xs-1] and [a, xs-1 .. x1] are
    // one face seen from its two sides (compared in place: most faces are such pairs).
    const auto opposite = [](const FaceRecord& f, const FaceRecord& g) {
        if (f.size != g.size || f.face[0] != g.face[0]) return false;
        for (int k = 1; k < f.size; ++k) {
            if (g.face[std::size_t(k)] != f.face[std::size_t(f.size - k)]) return false;
        }
        return true;
    };
    for (std::size_t i = 0; i < records.size();) {
        std::size_t j = i + 1;
        while (j < records.size() && records[j].sameNodes(records[i])) ++j;
        if (j - i == 1) {
            unmatched[Face(records[i].face.begin(), records[i].face.begin() + records[i].size)]++;
        } else if (j - i == 2 && opposite(records[i], records[i + 1])) {
            // matched inner face
        } else {
            ++r.overusedFaces;
            note(r, "face shared by ", j - i, " elements or from the same side");
        }
        i = j;
    }

    // Transition faces: an unmatched hex quad exactly covered by two unmatched triangles of
    // the opposite orientation, split on either diagonal.
    std::vector<Face> quads;
    for (const auto& [f, n] : unmatched) {
        if (f.size() == 4) quads.push_back(f);
    }
    for (const auto& q : quads) {
        bool covered = false;
        for (int d = 0; d < 2 && !covered; ++d) {
            const Face t1 = normalised({q[d], q[(d + 3) % 4], q[(d + 2) % 4]});
            const Face t2 = normalised({q[d], q[(d + 2) % 4], q[(d + 1) % 4]});
            if (unmatched.count(t1) && unmatched.count(t2)) {
                unmatched.erase(t1);
                unmatched.erase(t2);
                covered = true;
            }
        }
        unmatched.erase(q);
        if (covered && allowTransitions) {
            ++r.transitionFaces;
        } else {
            ++r.cracks;
            note(r, covered ? "transition face in a conforming mode" : "unmatched quad face");
        }
    }

    // What is left is the boundary: triangles of surface nodes forming a closed 2-manifold.
    // Its directed edges and vertex links as sorted vectors, not maps: random volumes have
    // hundreds of thousands of boundary triangles.
    std::vector<std::uint64_t> directedEdges;  // a << 32 | b, once per triangle using a -> b
    std::vector<std::array<int, 3>> links;     // {v, b, c}: the link edge b -> c around v
    directedEdges.reserve(3 * unmatched.size());
    links.reserve(3 * unmatched.size());
    for (const auto& [f, n] : unmatched) {
        ++r.boundaryTriangles;
        for (int i = 0; i < 3; ++i) {
            const int a = f[i], b = f[(i + 1) % 3], c = f[(i + 2) % 3];
            directedEdges.push_back(pack(a, b));
            links.push_back({a, b, c});
            if (!mesh.surfaceNode.empty() && !mesh.surfaceNode[a]) {
                ++r.nonSurfaceBoundaryNodes;
                note(r, "boundary node ", a, " is not an edge node");
            }
        }
        // Coned from the first node, not the origin: a scan 800 mm from the origin would
        // otherwise sum terms of ~800^3 to a volume of ~1e-9 (a fuzz finding of the checker).
        const auto& p = mesh.nodes;
        r.boundaryVolume += tetVolume(p.front(), p[f[0]], p[f[1]], p[f[2]]);
    }
    std::sort(directedEdges.begin(), directedEdges.end());
    const auto uses = [&](std::uint64_t edge) {
        const auto [lo, hi] = std::equal_range(directedEdges.begin(), directedEdges.end(), edge);
        return hi - lo;
    };
    for (auto at = directedEdges.begin(); at != directedEdges.end();) {
        const auto end = std::upper_bound(at, directedEdges.end(), *at);
        const int a = int(*at >> 32), b = int(*at & 0xffffffffu);
        if (end - at != 1 || uses(pack(b, a)) != 1) {
            ++r.nonManifoldEdges;
            note(r, "boundary edge ", a, "-", b, " is not manifold");
        }
        at = end;
    }
    // Shells: boundary triangles joined through shared vertices (union-find over vertices;
    // -1: not a boundary vertex).
    std::vector<int> parent(mesh.nodes.size(), -1);
    auto find = [&](int x) {
        if (parent[x] < 0) return parent[x] = x;
        int root = x;
        while (parent[root] != root) root = parent[root];
        while (parent[x] != root) x = std::exchange(parent[x], root);
        return root;
    };
    for (const auto& [f, n] : unmatched) {
        const int r = find(f[0]);
        parent[find(f[1])] = r;
        parent[find(f[2])] = r;
    }
    for (int v = 0; v < int(parent.size()); ++v) r.boundaryShells += parent[v] >= 0 && find(v) == v;
    // Each vertex's link edges b -> c must form a single cycle (sorted by vertex, then b).
    std::sort(links.begin(), links.end());
    for (auto group = links.begin(); group != links.end();) {
        const int v = (*group)[0];
        const auto end = std::find_if(group, links.end(), [v](const auto& l) { return l[0] != v; });
        const auto next = [&](int b) {  // c of the link edge leaving b, or -1
            const auto it = std::lower_bound(group, end, std::array<int, 3>{v, b, -1});
            return it != end && (*it)[1] == b ? (*it)[2] : -1;
        };
        bool ok = true;
        for (auto l = group + 1; l < end; ++l)
            ok = ok && (*l)[1] != (*(l - 1))[1];  // one edge leaves each b
        const std::size_t size = std::size_t(end - group);
        std::size_t steps = 0;
        if (ok) {
            const int start = (*group)[1];
            int at = start;
            do {
                at = next(at);
                if (at < 0) {
                    ok = false;
                    break;
                }
                ++steps;
            } while (at != start && steps <= size);
        }
        if (!ok || steps != size) {
            ++r.nonDiscVertices;
            note(r, "boundary vertex ", v, " has a link that is not one disc");
        }
        group = end;
    }
    return r;
}

}  // namespace vdbmesh::test
