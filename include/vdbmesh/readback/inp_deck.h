/// @file inp_deck.h
/// @brief Reads an ABAQUS/CalculiX input deck (ours or another tool's) as far as meshes and
/// results need it: nodes, solid elements, node and element sets, and the load vdbmesh wrote
/// in its "** vdbmesh load:" comment. Keywords it does not know are skipped.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vdbmesh {

/// @brief The solid element types read: ABAQUS names, node counts and VTK cell types.
struct InpElementType
{
    const char* name;
    int nodes;
    int vtkType;
};

/// @brief The table of known types (C3D4, C3D5, C3D8, C3D8R, C3D10, C3D20, C3D20R); null if
/// `name` (upper case) is not one of them.
const InpElementType* findInpElementType(const std::string& name);

struct InpElementBlock
{
    const InpElementType* type = nullptr;
    std::vector<std::uint64_t> ids;           ///< element ids as written
    std::vector<std::uint32_t> connectivity;  ///< 0-based node indices, type->nodes per element
};

/// @brief The load case vdbmesh wrote (empty `loadCase` if the deck has none).
struct InpLoad
{
    std::string loadCase;                ///< "compression" or "torsion"
    std::string reactionSet, momentSet;  ///< node sets whose reactions carry the load
    std::array<double, 3> axis{0, 0, 1}, centre{0, 0, 0};
    double value = 0;  ///< mm (compression) or radians (torsion)
};

struct InpDeck
{
    std::vector<std::uint64_t> nodeIds;                          ///< as written, in file order
    std::vector<double> nodes;                                   ///< x, y, z per node
    std::map<std::uint64_t, std::uint32_t> nodeIndex;            ///< id -> index
    std::vector<InpElementBlock> elements;                       ///< in file order
    std::map<std::string, std::vector<std::uint64_t>> nodeSets;  ///< upper-case name -> node ids
    std::map<std::string, std::vector<std::uint64_t>>
        elementSets;  ///< upper-case name -> element ids
    std::vector<std::string> heading;
    InpLoad load;

    std::size_t nodeCount() const { return nodeIds.size(); }
    std::size_t elementCount() const;
};

/// @brief Parses `path`.
/// @throw InputError naming the file, the line and the problem (missing file, bad number,
/// an element that names an undefined node, an unknown solid element type).
InpDeck readInpDeck(const std::string& path);

}  // namespace vdbmesh
