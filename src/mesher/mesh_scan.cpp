// The mesher's passes over the sparse grid. Shape of every pass (docs/design.md §4): a
// LeafManager range, one accessor per task, writes only to this leaf's slots. Per leaf, the
// 10^3 voxel values from its origin (its own 8^3 plus the upper neighbours' layers) are copied
// into a halo block at the start of each pass over it (three times in all: the passes keep no
// per-leaf state between them), so each cell reads plain arrays; the 9^3 cell cases of the halo
// let a cell see its +x/+y/+z neighbour's case (transition faces).
#include "vdbmesh/mesher/mesh_scan.h"

#include "improve/hex_split.h"

#include "vdbmesh/mesher/mesh_memory_guard.h"

#include "vdbmesh/mesher/cell_tables.h"

#include "vdbmesh/improve/corner_warp.h"
#include "vdbmesh/mesher/cube.h"
#include "vdbmesh/mesher/edge_parameter.h"
#include "vdbmesh/mesher/inside_mask.h"
#include "vdbmesh/mesher/inside_rule.h"
#include "vdbmesh/mesher/lattice_edge.h"
#include "vdbmesh/util/errors.h"

#include <openvdb/tree/LeafManager.h>

#include <cmath>

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace vdbmesh {

namespace {

using openvdb::Coord;
using openvdb::FloatTree;
using openvdb::MaskTree;
using openvdb::UInt32Tree;
using MaskLeaf = MaskTree::LeafNodeType;
using CellMaskManager = openvdb::tree::LeafManager<const MaskTree>;
using FloatAccessor = openvdb::tree::ValueAccessor<const FloatTree>;
using IdAccessor = openvdb::tree::ValueAccessor<const UInt32Tree>;

constexpr std::uint64_t kMaxId = std::uint64_t(std::numeric_limits<std::int32_t>::max());

// ---- inside mask and cell mask -------------------------------------------------------------

// ---- per-leaf halo -------------------------------------------------------------------------

constexpr int H = 10;  // halo width: leaf voxels 0..7 plus 8, 9 from the upper neighbours
constexpr int C = 9;   // cells whose case a leaf needs: its own 0..7 and the next one

struct LeafHalo
{
    Coord origin;
    float value[H * H * H];
    std::uint8_t cellCase[C * C * C];

    static int v(int x, int y, int z) { return (x * H + y) * H + z; }
    static int c(int x, int y, int z) { return (x * C + y) * C + z; }

    void load(const FloatAccessor& acc, const Coord& leafOrigin, double iso)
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
                                    value[v(x, y, z)] =
                                        d[((x - x0) << 6) + ((y - y0) << 3) + (z - z0)];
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
                        if (isInside(value[v(x + (k & 1), y + ((k >> 1) & 1), z + ((k >> 2) & 1))],
                                iso)) {
                            cs |= 1u << k;
                        }
                    }
                    cellCase[c(x, y, z)] = std::uint8_t(cs);
                }
            }
        }
    }

    unsigned caseAt(int x, int y, int z) const { return cellCase[c(x, y, z)]; }
    float at(int x, int y, int z) const { return value[v(x, y, z)]; }
};

// Local coordinates of leaf offset n (z fastest, as OpenVDB's leaf buffer).
inline void
localCoord(openvdb::Index n, int& x, int& y, int& z)
{
    x = int(n >> 6);
    y = int((n >> 3) & 7);
    z = int(n & 7);
}

// ---- counts and bases ----------------------------------------------------------------------

struct LeafCounts
{
    std::uint64_t corners = 0, edges = 0, centres = 0;
    std::uint64_t hexes = 0, tets = 0, pyramids = 0, transitions = 0;
};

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

// Per case, what a cell contributes; precomputed once per mesh.
struct CaseInfo
{
    CellCaseElements entry;
    bool centre = false;
};

std::array<CaseInfo, 256>
caseInfos(ElementMode mode)
{
    std::array<CaseInfo, 256> info;
    for (unsigned c = 0; c < 256; ++c) {
        info[c].entry = cellCaseElements(tableMode(mode), c);
        info[c].centre = usesCentre(info[c].entry);
    }
    return info;
}

bool
faceFull(unsigned caseIndex, int f)
{
    for (int c : kFaceCorners[f])
        if (!cornerInside(caseIndex, c)) return false;
    return true;
}

LeafCounts
countLeaf(const LeafHalo& h, ElementMode mode, const std::array<CaseInfo, 256>& info)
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

// ---- the mesher ----------------------------------------------------------------------------

class GridMesher
{
public:
    GridMesher(const Scan& scan, const MeshParams& params)
        : mScan(scan), mParams(params), mInfo(caseInfos(params.mode))
    {}

    VolumeMesh run()
    {
        mParams.progress.start(Stage::INSIDE_MASK);
        const FloatTree& tree = mScan.grid->tree();
        auto inside = buildInsideMask(tree, mParams.iso, mScan.indexBox);
        mParams.progress.start(Stage::CELL_MASK);
        mCells = buildCellMask(*inside);
        inside.reset();
        CellMaskManager cells(*mCells);

        mParams.progress.start(Stage::CLASSIFY);
        std::vector<LeafCounts> counts(cells.leafCount());
        tbb::parallel_for(cells.leafRange(), [&](const auto& range) {
            noteThread();
            FloatAccessor acc(tree);
            auto halo = std::make_unique<LeafHalo>();
            for (auto it = range.begin(); it && !mParams.progress.cancelled(); ++it) {
                halo->load(acc, it->origin(), mParams.iso);
                counts[it.pos()] = countLeaf(*halo, mParams.mode, mInfo);
            }
        });

        // Exclusive scans in leaf order: every id range depends only on the topology.
        std::vector<LeafCounts> base(counts.size());
        LeafCounts total;
        for (std::size_t i = 0; i < counts.size(); ++i) {
            base[i] = total;
            total.corners += counts[i].corners;
            total.edges += counts[i].edges;
            total.centres += counts[i].centres;
            total.hexes += counts[i].hexes;
            total.tets += counts[i].tets;
            total.pyramids += counts[i].pyramids;
            total.transitions += counts[i].transitions;
        }
        const std::uint64_t nodes = total.corners + total.edges + total.centres;
        if (nodes > kMaxId || total.hexes + total.tets + total.pyramids > kMaxId) {
            throw UsageError(
                "the mesh would need more than 2^31 - 1 node or element ids "
                "(ABAQUS and VTK readers use 32-bit ids); raise {prepare.iso} or crop the scan");
        }
        requireMeshMemory(nodes, total.hexes, total.tets, total.pyramids, mParams.maxMemoryBytes);
        VolumeMesh mesh;
        mesh.cornerNodes = total.corners;
        mesh.edgeNodes = total.edges;
        mesh.centreNodes = total.centres;
        mesh.transitionFaces = total.transitions;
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

        mParams.progress.start(Stage::NUMBER);
        UInt32Tree cornerIds(std::numeric_limits<std::uint32_t>::max());
        UInt32Tree firstEdgeIds(std::numeric_limits<std::uint32_t>::max());
        cornerIds.topologyUnion(*mCells);
        firstEdgeIds.topologyUnion(*mCells);
        cornerIds.voxelizeActiveTiles();
        firstEdgeIds.voxelizeActiveTiles();
        openvdb::tree::LeafManager<UInt32Tree> cornerLeaves(cornerIds), edgeLeaves(firstEdgeIds);
        if (cornerLeaves.leafCount() != cells.leafCount() ||
            edgeLeaves.leafCount() != cells.leafCount()) {
            throw std::logic_error("id trees do not match the cell mask");
        }
        tbb::parallel_for(cells.leafRange(), [&](const auto& range) {
            noteThread();
            FloatAccessor acc(tree);
            auto halo = std::make_unique<LeafHalo>();
            for (auto it = range.begin(); it && !mParams.progress.cancelled(); ++it) {
                halo->load(acc, it->origin(), mParams.iso);
                numberLeaf(*halo, base[it.pos()], total, cornerLeaves.leaf(it.pos()),
                    edgeLeaves.leaf(it.pos()), mesh);
            }
        });

        mParams.progress.start(Stage::EMIT);
        mMirrored = mScan.geometry.determinant() < 0;
        tbb::parallel_for(cells.leafRange(), [&](const auto& range) {
            noteThread();
            FloatAccessor acc(tree);
            IdAccessor cornerAcc(cornerIds), edgeAcc(firstEdgeIds);
            auto halo = std::make_unique<LeafHalo>();
            for (auto it = range.begin(); it && !mParams.progress.cancelled(); ++it) {
                halo->load(acc, it->origin(), mParams.iso);
                emitLeaf(*halo, base[it.pos()], total, cornerAcc, edgeAcc, mesh);
            }
        });
        mParams.progress.checkCancel();  // a cancel skips the leaves left, so the mesh is not whole
        return mesh;
    }

private:
    void noteThread() const
    {
        if (mParams.threadSlotsSeen) {
            const int slot = tbb::this_task_arena::current_thread_index();
            mParams.threadSlotsSeen->fetch_or(std::uint64_t(1) << (unsigned(slot) & 63u));
        }
    }

    void writeNode(VolumeMesh& mesh, std::uint64_t id, double i, double j, double k) const
    {
        const auto p = mScan.geometry.indexToWorld(i, j, k);
        mesh.nodes[3 * id] = p[0];
        mesh.nodes[3 * id + 1] = p[1];
        mesh.nodes[3 * id + 2] = p[2];
    }

    // Within a leaf, voxels in offset order; per voxel its corner node, then its crossing
    // +x, +y, +z edges; cell-centre nodes in the same cell order.
    void numberLeaf(const LeafHalo& h, const LeafCounts& b, const LeafCounts& total,
        UInt32Tree::LeafNodeType& cornerLeaf, UInt32Tree::LeafNodeType& edgeLeaf,
        VolumeMesh& mesh) const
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
                writeNode(mesh, corner++, gi, gj, gk);
            }
            edgeLeaf.setValueOnly(n, std::uint32_t(edge));
            const int edgesOfVoxel[3] = {0, 4, 8};  // +x, +y, +z from corner 0
            for (int a = 0; a < 3; ++a) {
                if (!edgeCrosses(cs, edgesOfVoxel[a])) continue;
                const float f0 = h.at(x, y, z);
                const float f1 = h.at(x + (a == 0), y + (a == 1), z + (a == 2));
                const bool lowInside = isInside(f0, mParams.iso);
                const double t = lowInside ? edgeParameter(f0, f1, mParams.iso, mParams.sdf)
                                           : edgeParameter(f1, f0, mParams.iso, mParams.sdf);
                const double s = lowInside ? t : 1.0 - t;  // from the lower corner
                writeNode(mesh, edge++, gi + (a == 0) * s, gj + (a == 1) * s, gk + (a == 2) * s);
            }
            if (cs != 255 && mInfo[cs].centre)
                writeNode(mesh, centre++, gi + 0.5, gj + 0.5, gk + 0.5);
        }
    }

    void emitLeaf(const LeafHalo& h, const LeafCounts& b, const LeafCounts& total,
        const IdAccessor& cornerAcc, const IdAccessor& edgeAcc, VolumeMesh& mesh) const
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
                const bool ownerInside = isInside(h.at(ox, oy, oz), mParams.iso);
                std::uint32_t rank = 0;
                for (int a = 0; a < edgeAxis(e); ++a) {
                    rank += isInside(h.at(ox + (a == 0), oy + (a == 1), oz + (a == 2)),
                                mParams.iso) != ownerInside;
                }
                vid[kEdgeVertexBase + e] =
                    edgeAcc.getValue(cell.offsetBy(off[0], off[1], off[2])) + rank;
            }
            if (cs == 255) {
                if (mParams.mode == ElementMode::TET) {
                    for (const auto& k : kKuhnTets) putTet(mesh, tet++, vid, k, 255);
                } else {
                    std::uint32_t* out = &mesh.hexes[8 * hex];
                    for (int i = 0; i < 8; ++i) out[i] = vid[kHexNodeOrder[i]];
                    if (mMirrored) {  // swap bottom and top faces: positive again
                        for (int i = 0; i < 4; ++i) std::swap(out[i], out[i + 4]);
                    }
                    mesh.hexCase[hex++] = 255;
                }
                continue;
            }
            const auto& info = mInfo[cs];
            if (info.centre) vid[kCentreVertex] = std::uint32_t(centre++);
            for (const auto& t : info.entry.tets)
                putTet(mesh, tet++, vid, {t[0], t[1], t[2], t[3]}, cs);
            for (const auto& p : info.entry.pyramids) {
                std::uint32_t* out = &mesh.pyramids[5 * pyr];
                for (int i = 0; i < 5; ++i) out[i] = vid[p[i]];
                if (mMirrored) std::swap(out[1], out[3]);  // reverse the base
                mesh.pyramidCase[pyr++] = std::uint8_t(cs);
            }
        }
    }

    void putTet(VolumeMesh& mesh, std::uint64_t at, const std::uint32_t* vid,
        const std::array<int, 4>& t, unsigned cs) const
    {
        std::uint32_t* out = &mesh.tets[4 * at];
        for (int i = 0; i < 4; ++i) out[i] = vid[t[i]];
        if (mMirrored) std::swap(out[1], out[2]);
        mesh.tetCase[at] = std::uint8_t(cs);
    }

    const Scan& mScan;
    MeshParams mParams;
    std::array<CaseInfo, 256> mInfo;
    MaskTree::Ptr mCells;
    bool mMirrored = false;
};

}  // namespace

VolumeMesh meshVoxels(const Scan& scan, const MeshParams& params);  // mesh_voxels.cpp

const char*
elementModeName(ElementMode mode)
{
    switch (mode) {
        case ElementMode::HEX_TET:
            return "hex-tet";
        case ElementMode::HEX_PYRAMID_TET:
            return "hex-pyramid-tet";
        case ElementMode::TET:
            return "tet";
        case ElementMode::VOXEL:
            return "voxel";
    }
    return "?";
}

ElementMode
parseElementMode(const std::string& name)
{
    for (auto m : {ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET,
             ElementMode::VOXEL}) {
        if (name == elementModeName(m)) return m;
    }
    throw UsageError(
        "unknown mode '" + name + "' (expected hex-tet, hex-pyramid-tet, tet or voxel)");
}

void
checkMeshParams(const MeshParams& params)
{
    if (!(params.sdf >= 0.0 && params.sdf <= 1.0)) {
        throw ParameterError(
            "mesh.sdf", parameterValue(params.sdf), "{mesh.sdf} must be in [0, 1]");
    }
    checkWarpAlpha(params.warpAlpha);
    if (params.warpAlpha > 0.0 && params.mode == ElementMode::VOXEL) {
        throw ParameterError("improve.warpAlpha", parameterValue(params.warpAlpha),
            "{improve.warpAlpha} does not apply to voxel mode (its nodes are voxel corners, not a "
            "surface)");
    }
    checkRelaxPasses(params.passes());
    checkRelaxShift(params.relaxShift);
    if (params.passes() > 0 && params.mode == ElementMode::VOXEL) {
        throw ParameterError("improve.relaxPasses", std::to_string(params.passes()),
            "{improve.relaxPasses} does not apply to voxel mode (its elements are the voxels "
            "themselves)");
    }
}

VolumeMesh
meshScan(const Scan& scan, const MeshParams& params)
{
    if (!scan.grid) throw std::invalid_argument("no scan grid");
    checkMeshParams(params);
    if (isInside(scan.grid->background(), params.iso)) {
        std::ostringstream s;
        s << "isovalue " << params.iso << " is at or below the scan's minimum "
          << scan.grid->background() << ": the whole scan and everything around it would be inside";
        throw EmptyMeshError(s.str());
    }
    if (params.mode == ElementMode::VOXEL) return meshVoxels(scan, params);
    VolumeMesh mesh = GridMesher(scan, params).run();
    // Hex corners never move: to relax a hex-tet mesh, the hexes at corners with a warning tet
    // are split into Kuhn tets before the warp, so that the warp too can move those corners.
    std::uint64_t splitHexes = 0;
    if (params.mode == ElementMode::HEX_TET && params.passes() > 0) {
        params.progress.start(Stage::SPLIT);
        splitHexes = detail::splitHexesAtWarningCorners(mesh, scan.geometry);
    }
    if (params.warpAlpha > 0.0) {
        params.progress.start(Stage::WARP);
        CornerWarpParams warp;
        warp.alpha = params.warpAlpha;
        warp.geometry = scan.geometry;
        const CornerWarpReport report = warpCornersOntoSurface(mesh, warp);
        if (params.warpReport) *params.warpReport = report;
    }
    if (params.edgeNodeEdges) {
        params.edgeNodeEdges->clear();
        for (std::uint64_t v = mesh.cornerNodes; v < mesh.cornerNodes + mesh.edgeNodes; ++v) {
            const std::array<double, 3> p{
                mesh.nodes[3 * v], mesh.nodes[3 * v + 1], mesh.nodes[3 * v + 2]};
            params.edgeNodeEdges->push_back(latticeEdgeOf(scan.geometry, p).key());
        }
    }
    if (params.passes() > 0) {
        params.progress.start(Stage::RELAX);
        NodeRelaxParams relax;
        relax.passes = params.passes();
        relax.splitHexes = params.mode == ElementMode::HEX_TET &&
            params.warpAlpha > 0.0;  // the warp's new warnings
        relax.geometry = scan.geometry;
        relax.boundaryShift = params.relaxShift;
        relax.progress.cancel = params.progress.cancel;
        NodeRelaxReport report = relaxNodes(mesh, relax);
        report.splitHexes += splitHexes;
        if (params.relaxReport) *params.relaxReport = report;
    }
    return mesh;
}

}  // namespace vdbmesh
