/// @file block_mesher.h
/// @brief A deliberately simple dense mesher of a small block of lattice values, built only
/// from the cell tables: the reference that proves the tables assemble into valid meshes.
/// (The real mesher works on sparse VDB grids; this one uses plain arrays and no threads.)
#pragma once

#include "support/mesh_invariants.h"

#include <vector>

namespace vdbmesh::test {

enum class BlockMode { HEX_TET, HEX_PYRAMID_TET, TET };

/// @brief Values at the lattice points (i, j, k), 0 <= i < nx, ...; points outside read as
/// `outside` (below any isovalue used), so an object touching the block's border is closed.
struct LatticeBlock
{
    int nx = 0, ny = 0, nz = 0;
    std::vector<double> values;  // x fastest
    double outside = -1e9;
    double at(int i, int j, int k) const
    {
        if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) return outside;
        return values[std::size_t(i) + std::size_t(nx) * (std::size_t(j) + std::size_t(ny) * k)];
    }
};

/// @brief Meshes every cell with at least one inside corner (value >= iso); edge nodes placed
/// by edgeParameter(). The result marks edge nodes as the only allowed surface nodes.
CheckMesh meshBlock(const LatticeBlock& block, double iso, double sdf, BlockMode mode);

}  // namespace vdbmesh::test
