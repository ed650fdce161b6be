/// @file inp_mesh_lines.h
/// @brief The mesh part of an .inp (before the FE model), shared by the writer of a whole mesh
/// and that of the slabs' parts (inp_mesh_lines.cpp): the heading, the nodes and the linear
/// elements read a block at a time, the set of all elements, the surface's node range.
#pragma once

#include "util/text_output.h"

#include "vdbmesh/mesh/mesh_blocks.h"
#include "vdbmesh/write/write_mesh.h"

#include <cstdint>
#include <vector>

namespace vdbmesh::detail {

/// An element's node list as written (0-based).
using InpNodeList = std::vector<std::uint32_t>;

/// @brief *HEADING and the options' heading lines.
void putInpHeading(TextOutput& out, const MeshFileOptions& options);

/// @brief *NODE, NSET=NALL and every node of `blocks`, 1-based.
void putInpNodes(TextOutput& out, const MeshBlocks& blocks);

/// @brief The *ELEMENT line of a kind (0 hexes, 1 tets, 2 pyramids): C3D8, C3D4, C3D5 (CalculiX:
/// a C3D8 with its top face collapsed onto the apex); quadratic C3D20R, C3D10, and the pyramid
/// as a C3D20R collapsed the same way.
void putInpElementHeader(TextOutput& out, int kind, bool quadratic, bool calculix);

/// @brief The corners of a linear element of `kind` as written (the collapsed pyramid's apex
/// three times more for CalculiX).
void linearInpNodes(int kind, const std::uint32_t* corners, bool calculix, InpNodeList& nodes);

/// @brief Data lines of `count` elements numbered from `firstId` (1-based), at most 16 entries
/// a line (ABAQUS's limit), so a C3D20 continues on a second line. Formatted in parallel:
/// nodesOf(element within the block, nodes) must be safe to call concurrently.
template<typename NodesOf>
void
putInpElementLines(TextOutput& out, std::uint64_t firstId, std::uint64_t count, NodesOf nodesOf)
{
    out.putInParallel(count, [&](TextChunk& text, std::uint64_t begin, std::uint64_t end) {
        InpNodeList nodes;
        for (std::uint64_t e = begin; e < end; ++e) {
            nodesOf(e, nodes);
            text.putUnsigned(firstId + e);
            for (std::size_t i = 0; i < nodes.size(); ++i) {
                text.put(i == 15 ? ",\n" : ", ", 2);
                text.putUnsigned(std::uint64_t(nodes[i]) + 1);
            }
            text.put('\n');
        }
    });
}

/// @brief Every element of a linear mesh's `blocks`, one *ELEMENT section a kind present.
void putLinearInpElements(TextOutput& out, const MeshBlocks& blocks, bool calculix);

/// @brief *ELSET, ELSET=ALL of the kinds' sets present.
void putAllElementSet(TextOutput& out, const ElementCounts& counts);

/// @brief *NSET, NSET=SURFACE of the edge nodes, which lie on the marching-cubes boundary and
/// are numbered contiguously after the corner nodes; nothing where there are none.
void putSurfaceNodeRange(TextOutput& out, std::uint64_t cornerNodes, std::uint64_t edgeNodes);

}  // namespace vdbmesh::detail
