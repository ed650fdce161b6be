#include "support/block_mesher.h"

#include "vdbmesh/mesher/cell_tables.h"
#include "vdbmesh/mesher/cube.h"
#include "vdbmesh/mesher/edge_parameter.h"

#include <unordered_map>

namespace vdbmesh::test {

namespace {

// Lattice points and cells are indexed with a one-point margin on every side.
struct Indexer
{
    int nx, ny, nz;
    long point(int i, int j, int k) const
    {
        return (long(i) + 1) + long(nx + 2) * ((long(j) + 1) + long(ny + 2) * (long(k) + 1));
    }
};

}  // namespace

CheckMesh
meshBlock(const LatticeBlock& block, double iso, double sdf, BlockMode mode)
{
    CheckMesh mesh;
    const Indexer idx{block.nx, block.ny, block.nz};
    std::unordered_map<long, int> cornerIds, edgeIds, centreIds;

    auto cornerNode = [&](int i, int j, int k) {
        auto [it, added] = cornerIds.emplace(idx.point(i, j, k), int(mesh.nodes.size()));
        if (added) {
            mesh.nodes.push_back({double(i), double(j), double(k)});
            mesh.surfaceNode.push_back(false);
        }
        return it->second;
    };
    // The edge from lattice point (i,j,k) along `axis`, owned by that lower point.
    auto edgeNode = [&](int i, int j, int k, int axis) {
        const long key = idx.point(i, j, k) * 3 + axis;
        auto [it, added] = edgeIds.emplace(key, int(mesh.nodes.size()));
        if (added) {
            std::array<int, 3> lo{i, j, k}, hi{i, j, k};
            hi[axis] += 1;
            const double flo = block.at(lo[0], lo[1], lo[2]);
            const double fhi = block.at(hi[0], hi[1], hi[2]);
            const bool loInside = flo >= iso;
            const double t =
                loInside ? edgeParameter(flo, fhi, iso, sdf) : edgeParameter(fhi, flo, iso, sdf);
            Vec3 p{double(i), double(j), double(k)};
            p[axis] += loInside ? t : 1.0 - t;
            mesh.nodes.push_back(p);
            mesh.surfaceNode.push_back(true);
        }
        return it->second;
    };

    for (int k = -1; k < block.nz; ++k) {
        for (int j = -1; j < block.ny; ++j) {
            for (int i = -1; i < block.nx; ++i) {
                unsigned caseIndex = 0;
                for (int c = 0; c < 8; ++c) {
                    const auto o = cornerOffset(c);
                    if (block.at(i + o[0], j + o[1], k + o[2]) >= iso) caseIndex |= 1u << c;
                }
                if (caseIndex == 0) continue;
                auto vertexNode = [&](int v) {
                    if (v < kEdgeVertexBase) {
                        const auto o = cornerOffset(v);
                        return cornerNode(i + o[0], j + o[1], k + o[2]);
                    }
                    if (v == kCentreVertex) {
                        auto [it, added] =
                            centreIds.emplace(idx.point(i, j, k), int(mesh.nodes.size()));
                        if (added) {
                            mesh.nodes.push_back({i + 0.5, j + 0.5, k + 0.5});
                            mesh.surfaceNode.push_back(false);
                        }
                        return it->second;
                    }
                    const int e = v - kEdgeVertexBase;
                    const auto o = cornerOffset(kEdgeCorners[e][0]);
                    return edgeNode(i + o[0], j + o[1], k + o[2], edgeAxis(e));
                };
                if (caseIndex == 255) {
                    if (mode == BlockMode::TET) {
                        for (const auto& t : kKuhnTets) {
                            CheckElement el{ElementKind::TET, {}};
                            for (int n = 0; n < 4; ++n) el.nodes[n] = vertexNode(t[n]);
                            mesh.elements.push_back(el);
                        }
                    } else {
                        CheckElement el{ElementKind::HEX, {}};
                        for (int n = 0; n < 8; ++n) el.nodes[n] = vertexNode(kHexNodeOrder[n]);
                        mesh.elements.push_back(el);
                    }
                    continue;
                }
                const CellTableMode tableMode = mode == BlockMode::HEX_PYRAMID_TET
                    ? CellTableMode::HEX_PYRAMID_TET
                    : CellTableMode::HEX_TET;
                const CellCaseElements entry = cellCaseElements(tableMode, caseIndex);
                for (const auto& t : entry.tets) {
                    CheckElement el{ElementKind::TET, {}};
                    for (int n = 0; n < 4; ++n) el.nodes[n] = vertexNode(t[n]);
                    mesh.elements.push_back(el);
                }
                for (const auto& p : entry.pyramids) {
                    CheckElement el{ElementKind::PYRAMID, {}};
                    for (int n = 0; n < 5; ++n) el.nodes[n] = vertexNode(p[n]);
                    mesh.elements.push_back(el);
                }
            }
        }
    }
    return mesh;
}

}  // namespace vdbmesh::test
