// The cell mesher's kernels (mesher_kernels.h). Shape of every pass (docs/design.md §4): a
// LeafManager range, one accessor per task, writes only to this leaf's slots: no hash map and no
// atomic, so the output depends only on the input, never on the thread count.
#include "mesher/mesher_kernels.h"

#include "mesher/slab_order.h"

#include "vdbmesh/mesh/id_limit.h"
#include "vdbmesh/mesher/cube.h"
#include "vdbmesh/mesher/edge_parameter.h"
#include "vdbmesh/mesher/mesh_memory_guard.h"
#include "vdbmesh/util/errors.h"

#include <tbb/parallel_invoke.h>

#include <stdexcept>

namespace vdbmesh::detail {

namespace {

using openvdb::Coord;
using openvdb::UInt32Tree;
using MaskLeaf = openvdb::MaskTree::LeafNodeType;
using IdAccessor = openvdb::tree::ValueAccessor<const UInt32Tree>;

CellTableMode
tableMode(ElementMode mode)
{
    return mode == ElementMode::HEX_PYRAMID_TET ? CellTableMode::HEX_PYRAMID_TET
                                                : CellTableMode::HEX_TET;
}

bool
usesCentre(const CellCaseElements& entry)
{
    for (const auto& t : entry.tets)
        for (auto v : t)
            if (v == kCentreVertex) return true;
    for (const auto& p : entry.pyramids)
        if (p[4] == kCentreVertex) return true;
    return false;
}

bool
faceFull(unsigned caseIndex, int f)
{
    for (int c : kFaceCorners[f])
        if (!cornerInside(caseIndex, c)) return false;
    return true;
}

LeafCounts
countLeaf(const LeafHalo& h, ElementMode mode, const CaseInfos& info)
{
    LeafCounts n;
    for (openvdb::Index i = 0; i < MaskLeaf::SIZE; ++i) {
        int x, y, z;
        localCoord(i, x, y, z);
        const unsigned cs = h.caseAt(x, y, z);
        if (cs == 0) continue;
        n.corners += cornerInside(cs, 0);
        n.edges += edgeCrosses(cs, 0) + edgeCrosses(cs, 4) + edgeCrosses(cs, 8);
        if (cs == 255) {
            if (mode == ElementMode::TET) {
                n.tets += kKuhnTets.size();
            } else {
                n.hexes += 1;
            }
        } else {
            n.tets += info[cs].entry.tets.size();
            n.pyramids += info[cs].entry.pyramids.size();
            n.centres += info[cs].centre;
        }
        if (mode == ElementMode::HEX_TET) {
            // A full face between this cell and its upper neighbour along each axis is a
            // transition when exactly one of the two is a hexahedron.
            const int up[3][3] = {{x + 1, y, z}, {x, y + 1, z}, {x, y, z + 1}};
            for (int a = 0; a < 3; ++a) {
                if (!faceFull(cs, 2 * a + 1)) continue;
                const unsigned other = h.caseAt(up[a][0], up[a][1], up[a][2]);
                n.transitions += (cs == 255) != (other == 255);
            }
        }
    }
    return n;
}

void
writeNode(
    const ScanGeometry& geometry, VolumeMesh& mesh, std::uint64_t id, double i, double j, double k)
{
    const auto p = geometry.indexToWorld(i, j, k);
    mesh.nodes[3 * id] = p[0];
    mesh.nodes[3 * id + 1] = p[1];
    mesh.nodes[3 * id + 2] = p[2];
}

// Within a leaf, voxels in offset order; per voxel its corner node, then its crossing
// +x, +y, +z edges; cell-centre nodes in the same cell order.
void
numberLeaf(const LeafHalo& h, double iso, double sdf, const CaseInfos& info, const LeafCounts& b,
    const LeafCounts& total, const ScanGeometry& geometry, bool nodesOnly,
    UInt32Tree::LeafNodeType& cornerLeaf, UInt32Tree::LeafNodeType& edgeLeaf, VolumeMesh& mesh)
{
    if (cornerLeaf.origin() != h.origin || edgeLeaf.origin() != h.origin) {
        throw std::logic_error("id tree leaf order differs from the cell mask's");
    }
    std::uint64_t corner = b.corners;
    std::uint64_t edge = total.corners + b.edges;
    std::uint64_t centre = total.corners + total.edges + b.centres;
    const Coord o = h.origin;
    for (openvdb::Index n = 0; n < MaskLeaf::SIZE; ++n) {
        int x, y, z;
        localCoord(n, x, y, z);
        const unsigned cs = h.caseAt(x, y, z);
        if (cs == 0) continue;
        const double gi = o.x() + x, gj = o.y() + y, gk = o.z() + z;
        if (cornerInside(cs, 0)) {
            cornerLeaf.setValueOnly(n, std::uint32_t(corner));
            writeNode(geometry, mesh, corner++, gi, gj, gk);
        }
        edgeLeaf.setValueOnly(n, std::uint32_t(edge));
        const int edgesOfVoxel[3] = {0, 4, 8};  // +x, +y, +z from corner 0
        for (int a = 0; a < 3; ++a) {
            if (!edgeCrosses(cs, edgesOfVoxel[a])) continue;
            const float f0 = h.at(x, y, z);
            const float f1 = h.at(x + (a == 0), y + (a == 1), z + (a == 2));
            const bool lowInside = isInside(f0, iso);
            const double t =
                lowInside ? edgeParameter(f0, f1, iso, sdf) : edgeParameter(f1, f0, iso, sdf);
            const double s = lowInside ? t : 1.0 - t;  // from the lower corner
            writeNode(
                geometry, mesh, edge++, gi + (a == 0) * s, gj + (a == 1) * s, gk + (a == 2) * s);
        }
        if (cs != 255 && info[cs].centre && !nodesOnly)
            writeNode(geometry, mesh, centre++, gi + 0.5, gj + 0.5, gk + 0.5);
    }
}

void
putTet(VolumeMesh& mesh, bool mirrored, std::uint64_t at, const std::uint32_t* vid,
    const std::array<int, 4>& t, unsigned cs)
{
    std::uint32_t* out = &mesh.tets[4 * at];
    for (int i = 0; i < 4; ++i) out[i] = vid[t[i]];
    if (mirrored) std::swap(out[1], out[2]);
    mesh.tetCase[at] = std::uint8_t(cs);
}

void
emitLeaf(const LeafHalo& h, double iso, ElementMode mode, const CaseInfos& info, bool mirrored,
    const LeafCounts& b, const LeafCounts& total, const IdAccessor& cornerAcc,
    const IdAccessor& edgeAcc, VolumeMesh& mesh)
{
    std::uint64_t hex = b.hexes, tet = b.tets, pyr = b.pyramids;
    std::uint64_t centre = total.corners + total.edges + b.centres;
    const Coord o = h.origin;
    std::uint32_t vid[kCellVertexCount];
    for (openvdb::Index n = 0; n < MaskLeaf::SIZE; ++n) {
        int x, y, z;
        localCoord(n, x, y, z);
        const unsigned cs = h.caseAt(x, y, z);
        if (cs == 0) continue;
        const Coord cell = o.offsetBy(x, y, z);
        for (int c = 0; c < 8; ++c) {
            if (!cornerInside(cs, c)) continue;
            const auto off = cornerOffset(c);
            vid[c] = cornerAcc.getValue(cell.offsetBy(off[0], off[1], off[2]));
        }
        for (int e = 0; e < kCubeEdges; ++e) {
            if (!edgeCrosses(cs, e)) continue;
            // The lower corner's voxel owns the edge; its crossings on lower axes come first.
            const auto off = cornerOffset(kEdgeCorners[e][0]);
            const int ox = x + off[0], oy = y + off[1], oz = z + off[2];
            const bool ownerInside = isInside(h.at(ox, oy, oz), iso);
            std::uint32_t rank = 0;
            for (int a = 0; a < edgeAxis(e); ++a) {
                rank +=
                    isInside(h.at(ox + (a == 0), oy + (a == 1), oz + (a == 2)), iso) != ownerInside;
            }
            vid[kEdgeVertexBase + e] =
                edgeAcc.getValue(cell.offsetBy(off[0], off[1], off[2])) + rank;
        }
        if (cs == 255) {
            if (mode == ElementMode::TET) {
                for (const auto& k : kKuhnTets) putTet(mesh, mirrored, tet++, vid, k, 255);
            } else {
                std::uint32_t* out = &mesh.hexes[8 * hex];
                for (int i = 0; i < 8; ++i) out[i] = vid[kHexNodeOrder[i]];
                if (mirrored) {  // swap bottom and top faces: positive again
                    for (int i = 0; i < 4; ++i) std::swap(out[i], out[i + 4]);
                }
                mesh.hexCase[hex++] = 255;
            }
            continue;
        }
        const auto& entry = info[cs];
        if (entry.centre) vid[kCentreVertex] = std::uint32_t(centre++);
        for (const auto& t : entry.entry.tets)
            putTet(mesh, mirrored, tet++, vid, {t[0], t[1], t[2], t[3]}, cs);
        for (const auto& p : entry.entry.pyramids) {
            std::uint32_t* out = &mesh.pyramids[5 * pyr];
            for (int i = 0; i < 5; ++i) out[i] = vid[p[i]];
            if (mirrored) std::swap(out[1], out[3]);  // reverse the base
            mesh.pyramidCase[pyr++] = std::uint8_t(cs);
        }
    }
}

struct NoTaskState
{};

}  // namespace

void
LeafHalo::load(const FloatAccessor& acc, const Coord& leafOrigin, double iso)
{
    origin = leafOrigin;
    for (int bx = 0; bx < 2; ++bx) {
        for (int by = 0; by < 2; ++by) {
            for (int bz = 0; bz < 2; ++bz) {
                const Coord o = origin.offsetBy(8 * bx, 8 * by, 8 * bz);
                const int x0 = 8 * bx, x1 = bx ? H : 8;
                const int y0 = 8 * by, y1 = by ? H : 8;
                const int z0 = 8 * bz, z1 = bz ? H : 8;
                if (const auto* leaf = acc.probeConstLeaf(o)) {
                    const float* d = leaf->buffer().data();
                    for (int x = x0; x < x1; ++x)
                        for (int y = y0; y < y1; ++y)
                            for (int z = z0; z < z1; ++z)
                                value[v(x, y, z)] = d[((x - x0) << 6) + ((y - y0) << 3) + (z - z0)];
                } else {
                    // No leaf: a tile or the background, constant over this 8^3 block.
                    const float tileValue = acc.getValue(o);
                    for (int x = x0; x < x1; ++x)
                        for (int y = y0; y < y1; ++y)
                            for (int z = z0; z < z1; ++z) value[v(x, y, z)] = tileValue;
                }
            }
        }
    }
    for (int x = 0; x < C; ++x) {
        for (int y = 0; y < C; ++y) {
            for (int z = 0; z < C; ++z) {
                unsigned cs = 0;
                for (int k = 0; k < 8; ++k) {
                    if (isInside(
                            value[v(x + (k & 1), y + ((k >> 1) & 1), z + ((k >> 2) & 1))], iso)) {
                        cs |= 1u << k;
                    }
                }
                cellCase[c(x, y, z)] = std::uint8_t(cs);
            }
        }
    }
}

CaseInfos
caseInfos(ElementMode mode)
{
    CaseInfos info;
    for (unsigned c = 0; c < 256; ++c) {
        info[c].entry = cellCaseElements(tableMode(mode), c);
        info[c].centre = usesCentre(info[c].entry);
    }
    return info;
}

std::vector<LeafCounts>
classifyCells(const LeafPassInput& in, ElementMode mode, const CaseInfos& cases)
{
    std::vector<LeafCounts> counts(in.cells.leafCount());
    forEachLeafHalo(
        in, [] { return NoTaskState{}; },
        [&](const LeafHalo& halo, std::size_t leaf, NoTaskState&) {
            LeafCounts& n = counts[leaf] = countLeaf(halo, mode, cases);
            if (in.nodesOnly(halo.origin)) n = LeafCounts{n.corners, n.edges};
        });
    return counts;
}

IdRanges
idRanges(const std::vector<LeafCounts>& counts, const std::vector<Coord>& origins)
{
    if (origins.size() != counts.size())
        throw std::logic_error("idRanges: one origin per leaf's counts expected");
    IdRanges r;
    r.base.resize(counts.size());
    LeafCounts& total = r.total;
    const std::vector<std::size_t> order = slabMajorOrder(origins);
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        r.base[i] = total;
        total += counts[i];
        if (k + 1 == order.size() || origins[order[k + 1]].z() != origins[i].z())
            r.layerEnds.push_back({total.hexes, total.tets, total.pyramids});
    }
    return r;
}

VolumeMesh
allocateMesh(const IdRanges& ranges)
{
    const LeafCounts& total = ranges.total;
    const std::uint64_t nodes = ranges.nodes();
    requireIdsWithin(nodes, total.hexes + total.tets + total.pyramids, IdLimit{});
    VolumeMesh mesh;
    mesh.cornerNodes = total.corners;
    mesh.edgeNodes = total.edges;
    mesh.centreNodes = total.centres;
    mesh.transitionFaces = total.transitions;
    mesh.layerEnds = ranges.layerEnds;
    // Hundreds of MB zero-filled, and first touched, on the threads rather than on one: this
    // was the mesher's largest serial part (0.05 s of the vertebra 256^3's "classify" stage,
    // 0.3 s on memory the machine had not touched yet).
    tbb::parallel_invoke([&] { mesh.nodes.resize(3 * nodes); },
        [&] { mesh.hexes.resize(8 * total.hexes); }, [&] { mesh.tets.resize(4 * total.tets); },
        [&] {
            mesh.hexCase.resize(total.hexes);
            mesh.tetCase.resize(total.tets);
            mesh.pyramids.resize(5 * total.pyramids);
            mesh.pyramidCase.resize(total.pyramids);
        });
    return mesh;
}

std::unique_ptr<NodeIdTrees>
numberNodes(const LeafPassInput& in, const openvdb::MaskTree& cellMask, double sdf,
    const CaseInfos& cases, const IdRanges& ranges, const ScanGeometry& geometry, VolumeMesh& mesh)
{
    auto ids = std::make_unique<NodeIdTrees>();
    ids->corners.topologyUnion(cellMask);
    ids->firstEdges.topologyUnion(cellMask);
    ids->corners.voxelizeActiveTiles();
    ids->firstEdges.voxelizeActiveTiles();
    openvdb::tree::LeafManager<UInt32Tree> cornerLeaves(ids->corners), edgeLeaves(ids->firstEdges);
    if (cornerLeaves.leafCount() != in.cells.leafCount() ||
        edgeLeaves.leafCount() != in.cells.leafCount()) {
        throw std::logic_error("id trees do not match the cell mask");
    }
    forEachLeafHalo(
        in, [] { return NoTaskState{}; },
        [&](const LeafHalo& halo, std::size_t leaf, NoTaskState&) {
            numberLeaf(halo, in.iso, sdf, cases, ranges.base[leaf], ranges.total, geometry,
                in.nodesOnly(halo.origin), cornerLeaves.leaf(leaf), edgeLeaves.leaf(leaf), mesh);
        });
    return ids;
}

void
emitElements(const LeafPassInput& in, ElementMode mode, const CaseInfos& cases,
    const IdRanges& ranges, const NodeIdTrees& ids, bool mirrored, VolumeMesh& mesh)
{
    struct IdAccessors
    {
        IdAccessor corners, firstEdges;
    };
    forEachLeafHalo(
        in,
        [&] {
            return IdAccessors{IdAccessor(ids.corners), IdAccessor(ids.firstEdges)};
        },
        [&](const LeafHalo& halo, std::size_t leaf, IdAccessors& acc) {
            if (in.nodesOnly(halo.origin)) return;
            emitLeaf(halo, in.iso, mode, cases, mirrored, ranges.base[leaf], ranges.total,
                acc.corners, acc.firstEdges, mesh);
        });
}

VolumeMesh
buildMesh(const LeafPassInput& in, const openvdb::MaskTree& cellMask, const MeshParams& params,
    const CaseInfos& cases, const IdRanges& ranges, const ScanGeometry& geometry)
{
    VolumeMesh mesh = allocateMesh(ranges);
    params.progress.start(Stage::NUMBER);
    const auto ids = numberNodes(in, cellMask, params.sdf, cases, ranges, geometry, mesh);
    params.progress.start(Stage::EMIT);
    const bool mirrored = geometry.determinant() < 0;
    emitElements(in, params.mode, cases, ranges, *ids, mirrored, mesh);
    params.progress.checkCancel();  // a cancel skips the leaves left, so the mesh is not whole
    return mesh;
}

}  // namespace vdbmesh::detail
