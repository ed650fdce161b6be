// Derives each case's elements from its boundary (cell_boundary.cpp): coning from a vertex
// where one sees every boundary triangle from inside for every cut position, otherwise (pyramid
// mode) from the cell centre, otherwise an advancing-front search. Why coning first: it is
// simple, its validity is a per-triangle check, and it gives few tets when the apex touches
// many boundary triangles, which is what the apex choice below maximizes.
#include "vdbmesh/tables/cell_table_generator.h"

#include "tables/cell_boundary.h"
#include "tables/front_search.h"
#include "vdbmesh/mesher/cube.h"
#include "vdbmesh/tables/exact_cell_geometry.h"

#include <algorithm>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

namespace vdbmesh {

using detail::Quad;
using detail::Tet;
using detail::Triangle;

namespace {

// The pieces of one inside component's boundary. Face triangles are fixed by rule 2; the
// loops' fans are chosen by the decomposition.
struct ComponentBoundary
{
    std::vector<int> vertices;
    std::vector<Triangle> faceTriangles;
    std::vector<Quad> fullFaces;  // pyramid mode only
    std::vector<std::vector<int>> loops;
    unsigned fullFaceMask = 0;
};

struct ComponentElements
{
    std::vector<Tet> tets;
    std::vector<std::array<int, 5>> pyramids;
    std::vector<Triangle> surface;
};

ComponentBoundary
componentBoundary(const detail::CellBoundary& cell, int component, CellTableMode mode)
{
    ComponentBoundary cb;
    std::array<bool, kCellVertexCount> used{};
    for (int f = 0; f < kCubeFaces; ++f) {
        if (cell.faceComponent[f] != component) continue;
        for (int v : cell.facePolygons[f]) used[v] = true;
        if (mode == CellTableMode::HEX_PYRAMID_TET && cell.fullFace[f]) {
            const auto& p = cell.facePolygons[f];
            cb.fullFaces.push_back({p[0], p[1], p[2], p[3]});
            cb.fullFaceMask |= 1u << f;
        } else {
            for (const auto& t : cell.faceTriangles[f]) cb.faceTriangles.push_back(t);
        }
    }
    for (std::size_t l = 0; l < cell.loops.size(); ++l) {
        if (cell.loopComponent[l] != component) continue;
        for (int v : cell.loops[l]) used[v] = true;
        cb.loops.push_back(cell.loops[l]);
    }
    for (int v = 0; v < kCellVertexCount; ++v) {
        if (used[v]) cb.vertices.push_back(v);
    }
    return cb;
}

bool
contains(const Triangle& t, int v)
{
    return t[0] == v || t[1] == v || t[2] == v;
}

// A fan triangle with all three vertices on one cube face would lie in that face, on top of
// the face polygon: the boundary would no longer be an embedded surface.
bool
fanLiesOffFaces(const std::vector<Triangle>& fan)
{
    for (const auto& t : fan) {
        if (detail::vertexFaceMask(t[0]) & detail::vertexFaceMask(t[1]) &
            detail::vertexFaceMask(t[2])) {
            return false;
        }
    }
    return true;
}

// The tet that apex sees the outward triangle t through, positive when apex is inside.
Tet
coneTet(const Triangle& t, int apex)
{
    return {t[0], t[2], t[1], apex};
}

// Cones the component from `apex`; empty when some element would not be positive everywhere.
std::optional<ComponentElements>
coneFrom(unsigned caseIndex, const ComponentBoundary& cb, int apex)
{
    ComponentElements out;
    for (const auto& t : cb.faceTriangles) {
        if (contains(t, apex)) continue;
        const Tet tet = coneTet(t, apex);
        if (!detail::tetPositiveOverBox(caseIndex, tet)) return std::nullopt;
        out.tets.push_back(tet);
    }
    for (const auto& q : cb.fullFaces) {
        // Outward base reversed: counter-clockwise seen from the apex.
        const std::array<int, 5> pyramid{q[0], q[3], q[2], q[1], apex};
        if (!detail::pyramidPositiveOverBox(caseIndex, pyramid)) return std::nullopt;
        out.pyramids.push_back(pyramid);
    }
    // Each loop's fan only affects its own tets: choose it per loop, fewest tets first, then
    // the smallest start.
    for (const auto& loop : cb.loops) {
        std::optional<std::vector<Triangle>> bestFan;
        std::size_t bestCount = 0;
        for (int s = 0; s < int(loop.size()); ++s) {
            const auto fan = detail::fanTriangles(loop, s);
            if (!fanLiesOffFaces(fan)) continue;
            std::size_t count = 0;
            bool valid = true;
            for (const auto& t : fan) {
                if (contains(t, apex)) continue;
                ++count;
                if (!detail::tetPositiveOverBox(caseIndex, coneTet(t, apex))) {
                    valid = false;
                    break;
                }
            }
            if (valid && (!bestFan || count < bestCount)) {
                bestFan = fan;
                bestCount = count;
            }
        }
        if (!bestFan) return std::nullopt;
        for (const auto& t : *bestFan) {
            out.surface.push_back(t);
            if (!contains(t, apex)) out.tets.push_back(coneTet(t, apex));
        }
    }
    return out;
}

std::size_t
elementCount(const ComponentElements& e)
{
    return e.tets.size() + e.pyramids.size();
}

// Best vertex cone: fewest elements, then smallest apex id. In pyramid mode the apex must not
// lie on a full face, which would then be no pyramid's base.
std::optional<ComponentElements>
bestVertexCone(unsigned caseIndex, const ComponentBoundary& cb)
{
    std::optional<ComponentElements> best;
    for (int apex : cb.vertices) {
        if (detail::vertexFaceMask(apex) & cb.fullFaceMask) continue;
        auto cone = coneFrom(caseIndex, cb, apex);
        if (cone && (!best || elementCount(*cone) < elementCount(*best))) best = std::move(cone);
    }
    return best;
}

// Every combination of loop fans (off the faces), for the search.
void
forEachLoopFanChoice(const std::vector<std::vector<int>>& loops, std::size_t l,
    std::vector<Triangle>& chosen, const std::function<void(const std::vector<Triangle>&)>& fn)
{
    if (l == loops.size()) {
        fn(chosen);
        return;
    }
    for (int s = 0; s < int(loops[l].size()); ++s) {
        const auto fan = detail::fanTriangles(loops[l], s);
        if (!fanLiesOffFaces(fan)) continue;
        chosen.insert(chosen.end(), fan.begin(), fan.end());
        forEachLoopFanChoice(loops, l + 1, chosen, fn);
        chosen.resize(chosen.size() - fan.size());
    }
}

std::optional<ComponentElements>
searchComponent(unsigned caseIndex, const ComponentBoundary& cb)
{
    constexpr int kMaxSearchTets = 16;
    std::optional<ComponentElements> best;
    std::vector<Triangle> chosen;
    forEachLoopFanChoice(cb.loops, 0, chosen, [&](const std::vector<Triangle>& surface) {
        std::vector<Triangle> boundary = cb.faceTriangles;
        boundary.insert(boundary.end(), surface.begin(), surface.end());
        const int limit = best ? int(best->tets.size()) - 1 : kMaxSearchTets;
        auto tets = detail::searchTetrahedralization(caseIndex, cb.vertices, boundary, limit);
        if (tets) best = ComponentElements{*tets, {}, surface};
    });
    return best;
}

GeneratedCellCase
toGeneratedCase(const std::vector<ComponentElements>& parts, CellCaseMethod method)
{
    GeneratedCellCase out;
    out.method = method;
    auto u8 = [](int v) { return std::uint8_t(v); };
    for (const auto& p : parts) {
        for (const auto& t : p.tets) out.tets.push_back({u8(t[0]), u8(t[1]), u8(t[2]), u8(t[3])});
        for (const auto& y : p.pyramids) {
            out.pyramids.push_back({u8(y[0]), u8(y[1]), u8(y[2]), u8(y[3]), u8(y[4])});
        }
        for (const auto& s : p.surface) out.surface.push_back({u8(s[0]), u8(s[1]), u8(s[2])});
    }
    return out;
}

GeneratedCellCase
generateCase(unsigned caseIndex, CellTableMode mode)
{
    const detail::CellBoundary cell = detail::buildCellBoundary(caseIndex);
    std::vector<ComponentElements> parts;
    CellCaseMethod method = CellCaseMethod::VERTEX_CONE;
    for (int c = 0; c < cell.componentCount; ++c) {
        const ComponentBoundary cb = componentBoundary(cell, c, mode);
        if (auto cone = bestVertexCone(caseIndex, cb)) {
            parts.push_back(std::move(*cone));
            continue;
        }
        if (mode == CellTableMode::HEX_PYRAMID_TET) {
            if (auto cone = coneFrom(caseIndex, cb, kCentreVertex)) {
                parts.push_back(std::move(*cone));
                method = CellCaseMethod::CENTRE_CONE;
                continue;
            }
        }
        if (auto found = searchComponent(caseIndex, cb)) {
            parts.push_back(std::move(*found));
            method = CellCaseMethod::SEARCH;
            continue;
        }
        throw std::logic_error("no valid decomposition for case " + std::to_string(caseIndex));
    }
    return toGeneratedCase(parts, method);
}

bool
hasFullFace(unsigned caseIndex)
{
    for (const auto& fc : kFaceCorners) {
        bool full = true;
        for (int c : fc) full = full && cornerInside(caseIndex, c);
        if (full) return true;
    }
    return false;
}

}  // namespace

GeneratedCellTable
generateCellTable(CellTableMode mode)
{
    GeneratedCellTable table;
    table.mode = mode;
    for (unsigned c = 1; c < 255; ++c) {
        if (mode == CellTableMode::HEX_PYRAMID_TET && !hasFullFace(c)) {
            // Identical rules where no face is kept whole, so the same elements.
            table.cases[c] = generateCase(c, CellTableMode::HEX_TET);
            table.cases[c].method = CellCaseMethod::FROM_HEX_TET;
        } else {
            table.cases[c] = generateCase(c, mode);
        }
    }
    for (const auto& cc : table.cases) {
        table.totalTets += cc.tets.size();
        table.totalPyramids += cc.pyramids.size();
        table.maxElementsPerCase =
            std::max(table.maxElementsPerCase, cc.tets.size() + cc.pyramids.size());
        table.searchedCases += cc.method == CellCaseMethod::SEARCH;
        table.centreConedCases += cc.method == CellCaseMethod::CENTRE_CONE;
    }
    return table;
}

}  // namespace vdbmesh
