/// @file cell_tables.h
/// @brief The element tables of cut cells, as the mesher reads them.
///
/// A cut cell (case 1-254, see cube.h) is replaced by the elements of its table entry, in cell
/// vertex ids: 0-7 corners, 8 + e the node on edge e, 20 the cell centre. The tables are
/// generated (cell_table_generator.h) and proven for every case and every edge parameter in
/// [kEdgeTau, 1 - kEdgeTau] by tests/mesher/test_cell_tables.cpp. Thread-safe: constant data.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace vdbmesh {

/// @brief Which table: the paper's mixed mesh, or its conforming pyramid variant.
enum class CellTableMode : std::uint8_t {
    HEX_TET,          ///< full faces of cut cells split on their lowest-highest diagonal
    HEX_PYRAMID_TET,  ///< full faces of cut cells kept whole as pyramid bases
};

/// @brief A read-only run of table rows.
template<typename T>
struct TableRows
{
    const T* first = nullptr;
    std::size_t count = 0;

    const T* begin() const { return first; }
    const T* end() const { return first + count; }
    std::size_t size() const { return count; }
    bool empty() const { return count == 0; }
    const T& operator[](std::size_t i) const { return first[i]; }
};

/// @brief The elements and surface triangles of one case.
struct CellCaseElements
{
    /// Tetrahedra, det(v1 - v0, v2 - v0, v3 - v0) > 0 (ABAQUS C3D4 / VTK_TETRA order).
    TableRows<std::array<std::uint8_t, 4>> tets;
    /// Pyramids (b0, b1, b2, b3, apex), base counter-clockwise seen from the apex
    /// (ABAQUS C3D5 / VTK_PYRAMID order). Empty in hex-tet mode.
    TableRows<std::array<std::uint8_t, 5>> pyramids;
    /// Marching-cubes triangles on the mesh boundary, counter-clockwise seen from outside.
    TableRows<std::array<std::uint8_t, 3>> surface;
};

/// @brief The table entry of `caseIndex` (0-255) in `mode`. Cases 0 and 255 are empty: the
/// mesher drops case 0 and emits a hexahedron (or Kuhn tets) for case 255.
CellCaseElements cellCaseElements(CellTableMode mode, unsigned caseIndex);

}  // namespace vdbmesh
