/// @file cell_table_generator.h
/// @brief Derives the element tables of cut cells from the rules of docs/design.md §3.
///
/// The generator runs in the CLI (`vdbmesh tables --write FILE`, which writes the checked-in
/// src/mesher/cell_tables.inc) and in the tests (which regenerate the tables in memory and
/// compare them with the checked-in file). It is deterministic: same rules, same tables.
#pragma once

#include "vdbmesh/mesher/cell_tables.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vdbmesh {

/// @brief How a case's elements were found (reported, and written as a comment in the table).
enum class CellCaseMethod : std::uint8_t {
    EMPTY,         ///< case 0: nothing; case 255: the mesher emits a hexahedron
    VERTEX_CONE,   ///< every component coned from one of its vertices
    CENTRE_CONE,   ///< coned from the cell-centre Steiner node (pyramid mode only)
    SEARCH,        ///< at least one component needed the advancing-front search
    FROM_HEX_TET,  ///< pyramid mode, no full face: the hex-tet entry is used as it is
};

/// @brief The elements of one case, in cell vertex ids (cube.h: 0-7 corners, 8+e edge nodes,
/// 20 centre).
struct GeneratedCellCase
{
    /// Tetrahedra with det(v1 - v0, v2 - v0, v3 - v0) > 0.
    std::vector<std::array<std::uint8_t, 4>> tets;
    /// Pyramids (b0, b1, b2, b3, apex): base counter-clockwise seen from the apex.
    std::vector<std::array<std::uint8_t, 5>> pyramids;
    /// Marching-cubes surface triangles, outward: the mesh boundary inside this cell.
    std::vector<std::array<std::uint8_t, 3>> surface;
    CellCaseMethod method = CellCaseMethod::EMPTY;
};

/// @brief One complete table with its statistics.
struct GeneratedCellTable
{
    CellTableMode mode = CellTableMode::HEX_TET;
    std::array<GeneratedCellCase, 256> cases;
    std::size_t totalTets = 0, totalPyramids = 0;
    std::size_t maxElementsPerCase = 0;
    std::size_t searchedCases = 0, centreConedCases = 0;
};

/// @brief Generates the table of `mode` from the rules.
/// @throw std::logic_error if a case has no valid decomposition (a defect of the rules).
GeneratedCellTable generateCellTable(CellTableMode mode);

/// @brief The C++ source of src/mesher/cell_tables.inc for both tables.
/// @param command the command line that regenerates it, written into its header.
std::string renderCellTablesSource(const GeneratedCellTable& hexTet,
    const GeneratedCellTable& hexPyramidTet, const std::string& command);

/// @brief The command line that writes the checked-in tables.
constexpr const char* kCellTablesCommand = "vdbmesh tables --write src/mesher/cell_tables.inc";

}  // namespace vdbmesh
