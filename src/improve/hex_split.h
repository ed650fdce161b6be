// Splitting chosen hexes of a hex-tet mesh into the six Kuhn tets of tet mode, so that nodes
// at their corners may move (node_relax.h).
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/read/scan_geometry.h"

#include <cstdint>
#include <vector>

namespace vdbmesh::detail {

struct SlabScope;  // slab_scope.h

/// @brief Replaces every hex h with split[h] by the Kuhn tets of its cell (cube.h kKuhnTets,
/// found from the corners' lattice positions) with case 255 and the hex's label, placed after
/// the tets of the hex's layer (VolumeMesh::layerEnds), in hex order. The Kuhn split cuts each face on the diagonal the cut-cell tables
/// use, so the new tets match the cut cells around them; a face toward a hex that stays
/// becomes a transition face, one toward a cut cell stops being one (transitionFaces is
/// updated). Only for hex-tet meshes: there every hex face toward a cut cell is a transition.
void splitHexesIntoKuhnTets(
    VolumeMesh& mesh, const std::vector<std::uint8_t>& split, const ScanGeometry& geometry);

/// @brief Splits (as above) the hexes at every corner node with a warning tet among its
/// elements and no pyramid; returns how many. With `warningTets`, leaves there whether each
/// tet of the mesh after the split is a warning element (the tets before it as this scored
/// them, the new ones scored), so that the relaxation need not score them again.
/// With `scope`, also counts there what it did at the scope's owned hexes.
std::uint64_t splitHexesAtWarningCorners(VolumeMesh& mesh, const ScanGeometry& geometry,
    std::vector<std::uint8_t>* warningTets = nullptr, SlabScope* scope = nullptr);

}  // namespace vdbmesh::detail
