/// @file voxel_components.h
/// @brief Connected components of a binary mask, with the mesh's own connectivity
/// (docs/design.md §2): inside voxels 18-connected (faces and edges), outside voxels 6-connected.
/// The mask is held as runs along x, row by row, so that a scan streamed in slices can be
/// labelled without ever being dense (and a dense mask costs a few runs a row, not its voxels).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace vdbmesh {

enum class Connectivity { FACE_6, FACE_EDGE_18 };

/// @brief The voxels of a mask as runs along x. Rows are (y, z) in raster order, row = y + ny*z;
/// they are added in that order. rowStart[row] is the first run of `row`; after the last row,
/// rowStart has rows + 1 entries.
struct MaskRuns
{
    struct Run
    {
        std::int32_t begin, end;  ///< [begin, end) along x
    };
    std::array<int, 3> dims{0, 0, 0};
    std::vector<Run> runs;
    std::vector<std::uint64_t> rowStart{0};

    std::uint64_t rowCount() const { return rowStart.size() - 1; }
    /// @brief Appends the next row: the runs of voxels equal to `value` in row[0..nx).
    void addRow(const std::uint8_t* row, std::uint8_t value);
    /// @brief Appends the next row from runs already made (begin-ordered, disjoint).
    void addRow(const Run* first, const Run* last);
    /// @brief The run of `row` that holds x, or -1.
    std::int64_t runAt(std::uint64_t row, std::int32_t x) const;
};

/// @brief The runs of the voxels equal to `value` in a dense mask (x fastest).
MaskRuns maskRuns(
    const std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims, std::uint8_t value);

/// @brief The runs of the complement of `runs` (all rows complete).
MaskRuns complementRuns(const MaskRuns& runs);

/// @brief Components of a run mask: `runId[run]` is the component of each run, numbered in
/// first-voxel order, so the result is deterministic. `sizes[id]` is the voxel count,
/// `firstVoxel[id]` the index of its first voxel (x fastest), `touchesBorder[id]` is true when
/// the component reaches the volume's border.
struct RunComponents
{
    std::vector<std::int32_t> runId;
    std::vector<std::uint64_t> sizes;
    std::vector<std::uint64_t> firstVoxel;
    std::vector<bool> touchesBorder;
};

RunComponents labelRuns(const MaskRuns& runs, Connectivity connectivity);

/// @brief Component ids of the voxels equal to `value` in `mask` (x fastest), -1 elsewhere,
/// with the statistics of labelRuns().
struct ComponentLabels
{
    std::vector<std::int32_t> id;
    std::vector<std::uint64_t> sizes;
    std::vector<std::uint64_t> firstVoxel;
    std::vector<bool> touchesBorder;
};

/// @param voxelIds false: leave `id` empty (sizes, first voxels and border flags only), which
/// saves 4 bytes per voxel when only the components' statistics are wanted.
ComponentLabels labelComponents(const std::vector<std::uint8_t>& mask,
    const std::array<int, 3>& dims, std::uint8_t value, Connectivity connectivity,
    bool voxelIds = true);

}  // namespace vdbmesh
