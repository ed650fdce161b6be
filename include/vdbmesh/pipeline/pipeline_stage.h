/// @file pipeline_stage.h
/// @brief The pipeline's stages, in the order a run meets them, for progress, timings and
/// cancellation (vdbmesh.h). Not every run meets every stage: ROI, resampling, smoothing,
/// labels and morphology only when asked; split, warp and relax only when they apply.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

namespace vdbmesh {

enum class Stage : std::uint8_t {
    READ,         ///< the scan into memory (or slice by slice into the grid)
    ROI,          ///< cropped to an index or world box
    RESAMPLE,     ///< resampled to a voxel size
    SMOOTH,       ///< Gaussian smoothing
    LABELS,       ///< a label map onto the scan's grid, and its signed distance
    PREPARE,      ///< threshold, components, cavities (prepare_field.h)
    MORPHOLOGY,   ///< closing / opening of the mask, and its signed distance
    GRID,         ///< the dense field to the sparse grid
    GRIDS,        ///< the grids behind the mesh written to a .vdb
    INSIDE_MASK,  ///< the mesher: corners >= iso
    CELL_MASK,    ///< cells with an inside corner
    NODE_MASK,    ///< voxel mode: the voxels' corner nodes
    CLASSIFY,     ///< each cell's case and what it owns
    NUMBER,       ///< node ids and positions
    EMIT,         ///< elements into their slots
    SPLIT,        ///< hexes at warning corners into tets, before the relaxation
    WARP,         ///< lattice points onto the surface
    RELAX,        ///< node relaxation
    ORDER_2,      ///< mid-edge nodes
    FE_MODEL,     ///< node sets, surfaces, materials, the load case
    COMPONENTS,   ///< connected parts of the mesh
    QUALITY,      ///< the element quality summary
    INPUT_HASH,   ///< waiting for the input's SHA-256 (it runs beside the other stages)
    WRITE,        ///< the mesh file
};

/// @brief The stage's name in timings, profiles and reports: "read", "inside mask", "order 2", ...
const char* stageName(Stage stage);

/// @brief What a long library call reports and obeys: the stages it starts, and a flag that
/// stops it. Checked when a stage starts and between the leaves or passes of the long ones.
struct Progress
{
    /// Called as each stage starts; may be empty.
    std::function<void(Stage)> onStage;
    /// Raised (by another thread, or by onStage) to stop the call with CancelledError; may be
    /// null.
    const std::atomic<bool>* cancel = nullptr;

    bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
    /// @throw CancelledError if the flag is raised.
    void checkCancel() const;
    /// onStage(stage), then checkCancel().
    void start(Stage stage) const;
};

}  // namespace vdbmesh
