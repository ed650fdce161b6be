/// @file mesh_in_slabs.h
/// @brief The mesher and the improvement slab by slab along z (docs/design.md §10): the mesh
/// of meshScan then improveMesh, the same in every byte for any number of slabs.
///
/// The cell mask is cut into slabs of whole layers of leaves, about as many elements each. A
/// slab is meshed with ghost layers on both sides (ghostCells in src/slabs/slab_plan.h: 32
/// cells for the default 3 passes), numbered on its own, split and relaxed; then its owned
/// nodes and elements, renumbered to the unsliced ids (slab-major, docs/design.md §4), go
/// into a scratch file and the slab's arrays are freed: meshInSlabs reads the mesh back after
/// the last slab, meshSlabs leaves it there for the stages after it to read a part at a time.
/// The mesher's and the improvement's memory is then that of one slab and its ghosts.
#pragma once

#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/improve/improve_mesh.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/quality/mesh_quality.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vdbmesh {

/// @brief The most slabs a run may ask for.
constexpr int kMaxSlabs = 1024;

/// @brief The range check of PipelineParams::Mesh::slabs (what it is refused with is in the
/// parameter rules, parameter_rules.h).
/// @throw ParameterError (mesh.slabs) outside [0, kMaxSlabs].
void checkSlabs(int slabs);

/// @brief What the stages after the mesh take from each slab while its mesh is in memory,
/// rather than from the whole mesh.
struct SlabSummaries
{
    bool quality = false;        ///< measureMeshQuality's summary (QualityTally)
    bool quadratic = false;      ///< the quality's types named as order 2 writes them
    bool boundaryFaces = false;  ///< boundaryFaces (boundary_faces.h), for the FE sets
};

/// The slabs' finished parts on disk (src/slabs/slab_parts.h).
struct SlabParts;

struct SlabbedMesh
{
    /// The whole mesh; from meshSlabs, only its group sizes and transition faces.
    VolumeMesh mesh;
    /// From meshSlabs: the mesh's arrays.
    std::shared_ptr<SlabParts> parts;
    ImproveReport improved;
    /// measureMeshQuality(mesh) where SlabSummaries::quality asked for it.
    std::optional<MeshQuality> quality;
    /// boundaryFaces(mesh) where SlabSummaries::boundaryFaces asked for them.
    std::optional<std::vector<ElementFace>> boundaryFaces;
    int slabs = 0;       ///< how many slabs there were (fewer than asked with fewer layers)
    int ghostCells = 0;  ///< the ghost depth on each side, in cells (whole leaf layers)
    /// The memory guard's estimate of the run in these slabs (estimateSlabbedRunBytes).
    std::uint64_t estimateBytes = 0;
};

/// @brief meshScan then improveMesh, `slabs` slabs at a time; 0: as few as params'
/// maxMemoryBytes allows (2, 4, 8, ... until the estimate fits).
/// @throw MemoryLimitError when the estimate of the run in those slabs (in the most slabs the
/// layers allow, for 0) exceeds params.maxMemoryBytes.
/// @param spillDirectory where the slabs' finished parts wait (a scratch file, unlinked at
/// once, about the mesh's size); empty: the system's temporary directory.
/// @param ghostLayers for tests: ghost layers of leaves on each side instead of those the
/// improvement needs (-1).
/// @param summaries what the slabs also give, for the stages after the mesh.
/// @throw what meshScan and improveMesh throw; checkSlabs' errors; std::invalid_argument in
/// voxel mode or with the warp.
SlabbedMesh meshInSlabs(const Scan& scan, const MeshParams& params, const ImproveParams& improve,
    int slabs, const std::string& spillDirectory = {}, int ghostLayers = -1,
    const SlabSummaries& summaries = {});

/// @brief meshInSlabs but for the mesh's arrays, which wait in the parts (read a part at a
/// time, or assembled: slab_parts.h), so that the caller frees the scan first or never holds
/// the whole mesh.
SlabbedMesh meshSlabs(const Scan& scan, const MeshParams& params, const ImproveParams& improve,
    int slabs, const std::string& spillDirectory = {}, int ghostLayers = -1,
    const SlabSummaries& summaries = {});

}  // namespace vdbmesh
