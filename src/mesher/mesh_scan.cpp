// The mesher's entry point: its checks, then the kernels of mesher_kernels.h in order.
#include "vdbmesh/mesher/mesh_scan.h"

#include "mesher/mesher_kernels.h"
#include "mesher/slab_order.h"

#include "vdbmesh/mesher/inside_mask.h"
#include "vdbmesh/mesher/inside_rule.h"
#include "vdbmesh/util/errors.h"

#include <sstream>
#include <stdexcept>

namespace vdbmesh::detail {

openvdb::MaskTree::Ptr
cellMaskOf(const Scan& scan, const MeshParams& params)
{
    params.progress.start(Stage::INSIDE_MASK);
    auto inside = buildInsideMask(scan.grid->tree(), params.iso, scan.indexBox);
    params.progress.start(Stage::CELL_MASK);
    return buildCellMask(*inside);
}

void
requireMeshFits(const IdRanges& ranges, const Scan& scan, const MeshParams& params)
{
    const LeafCounts& total = ranges.total;
    requireIdsWithin(ranges.nodes(), total.hexes + total.tets + total.pyramids, params.idLimit);
    requireMeshMemory({ranges.nodes(), total.edges, total.hexes, total.tets, total.pyramids},
        scan.grid->memUsage(), params.memoryPlan, params.maxMemoryBytes);
}

VolumeMesh
meshCells(const Scan& scan, const MeshParams& params, std::atomic<std::uint64_t>* threadSlotsSeen)
{
    const openvdb::MaskTree::Ptr cellMask = cellMaskOf(scan, params);
    const CellMaskManager cells(*cellMask);
    const LeafPassInput in{scan.grid->tree(), cells, params.iso, params.progress, threadSlotsSeen};
    const CaseInfos cases = caseInfos(params.mode);

    params.progress.start(Stage::CLASSIFY);
    const IdRanges ranges = idRanges(classifyCells(in, params.mode, cases), leafOrigins(cells));
    requireMeshFits(ranges, scan, params);
    return buildMesh(in, *cellMask, params, cases, ranges, scan.geometry);
}

void
requireMeshable(const Scan& scan, const MeshParams& params)
{
    if (!scan.grid) throw std::invalid_argument("no scan grid");
    checkMeshParams(params);
    if (isInside(scan.grid->background(), params.iso)) {
        std::ostringstream s;
        s << "isovalue " << params.iso << " is at or below the scan's minimum "
          << scan.grid->background() << ": the whole scan and everything around it would be inside";
        throw EmptyMeshError(s.str());
    }
}

}  // namespace vdbmesh::detail

namespace vdbmesh {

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
}

VolumeMesh
meshScan(const Scan& scan, const MeshParams& params)
{
    detail::requireMeshable(scan, params);
    if (params.mode == ElementMode::VOXEL) return detail::meshVoxels(scan, params);
    return detail::meshCells(scan, params);
}

}  // namespace vdbmesh
