/// @file prepare_report.h
/// @brief What the clean-up before meshing found and changed (prepare_field.h).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace vdbmesh {

/// @brief What the scan held and what was changed (voxel counts and mm^3).
struct PrepareReport
{
    struct Part
    {
        std::uint64_t voxels = 0;
        double volumeMm3 = 0;
        std::array<double, 3> worldPoint{};  ///< the part's first voxel, world mm
    };
    std::vector<Part> components;  ///< inside components before clean-up, largest first
    std::vector<Part> cavities;    ///< enclosed outside components
    std::uint64_t removedComponents = 0, removedVoxels = 0;
    std::uint64_t filledCavities = 0, filledVoxels = 0;
    std::uint64_t grownVoxels = 0;  ///< voxels added by hysteresis
    /// Components of fewer voxels were dropped as islands (minVolumeMm3 or the island rule).
    std::uint64_t islandMinimumVoxels = 0;
};

}  // namespace vdbmesh
