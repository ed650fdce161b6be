// The slabs' finished parts of a mesh (docs/design.md §10), waiting in a scratch file: each
// slab's owned nodes of each id group and owned elements of each kind, in the whole mesh's ids.
// The whole mesh's arrays are these parts one after another, group by group and kind by kind,
// so the stages after the slabs read them a part at a time, or assemble the mesh.
#pragma once

#include "util/spill_file.h"

#include "vdbmesh/mesh/mesh_blocks.h"
#include "vdbmesh/mesh/volume_mesh.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vdbmesh {

namespace detail {

/// What one slab left in the spill file.
struct SpilledPart
{
    SpillFile::Span nodes[3];              ///< its corner, edge and centre nodes (x, y, z doubles)
    SpillFile::Span elements[3];           ///< its hexes, tets and pyramids (node ids)
    SpillFile::Span cases[3];              ///< their cell cases
    std::vector<ElementCounts> layerEnds;  ///< within the part

    std::uint64_t nodeCount(int group) const { return nodes[group].bytes / (3 * sizeof(double)); }
    std::uint64_t elementCount(int kind) const { return cases[kind].bytes; }
};

}  // namespace detail

struct SlabParts
{
    explicit SlabParts(const std::string& directory) : spill(directory) {}

    detail::SpillFile spill;
    std::vector<detail::SpilledPart> parts;
    /// The whole mesh's group sizes and counts (its arrays are the parts').
    std::uint64_t cornerNodes = 0, edgeNodes = 0, centreNodes = 0, transitionFaces = 0;
    /// The nodes read back in RAS (convertToRas: x and y negated), by the blocks and
    /// assemble alike: the slabs mesh in the scan's LPS, and the conversion comes after them.
    bool ras = false;

    std::uint64_t nodeCount() const { return cornerNodes + edgeNodes + centreNodes; }
    ElementCounts elementCounts() const;

    /// @brief fn(first node id, x y z of the nodes from it) for every part's group in id order.
    void forEachNodes(const MeshBlocks::Nodes& fn) const;
    /// @brief fn(first element of the kind, node ids of the elements from it) for every part's
    /// elements of `kind` (0 hexes, 1 tets, 2 pyramids) in order.
    void forEachElements(int kind, const MeshBlocks::Elements& fn) const;
    /// @brief fn(cases of the elements) for every part's elements of `kind` in order.
    void forEachCases(
        int kind, const std::function<void(const std::vector<std::uint8_t>&)>& fn) const;

    /// @brief The parts as blocks, one part at a time in memory; they must outlive them.
    MeshBlocks blocks() const;

    /// @brief The whole mesh, read back.
    VolumeMesh assemble() const;
};

}  // namespace vdbmesh
