/// @file vdbmesh.h
/// @brief The whole pipeline as one library call: a scan file (or an image in memory) to a
/// written FE mesh with its model and reports. The parameters below are the tool's only
/// defaults: the command line reads its option defaults from them.
///
///     vdbmesh::PipelineParams params;          // the defaults of `vdbmesh mesh`
///     params.prepare.iso = 250;
///     vdbmesh::PipelineResult r = vdbmesh::meshFile("L3.nii.gz", params);
///     vdbmesh::writeResult("L3.inp", r, params);
#pragma once

#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/improve/corner_warp.h"
#include "vdbmesh/improve/node_relax.h"
#include "vdbmesh/mesh/id_limit.h"
#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/pipeline/pipeline_stage.h"
#include "vdbmesh/prepare/prepare_report.h"
#include "vdbmesh/quality/mesh_quality.h"
#include "vdbmesh/read/dense_image.h"
#include "vdbmesh/read/scan_geometry.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/write/inp_dialect.h"

#include <array>
#include <cstdint>
#include <future>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vdbmesh {

// Declared in mesh_scan.h and sdf_sweep.h, which bring OpenVDB: this header does not.
struct MeshParams;
struct SweepRow;

/// @brief HU -> apparent density -> Young's modulus, binned. Defaults: a linear calibration of
/// 0.001 g/cm^3 per HU (water 0, 1000 HU -> 1 g/cm^3; replace it by your phantom's), and
/// Morgan, Bayraktar and Keaveny's vertebral relation E = 4730 rho^1.56 MPa (J Biomech 36(7),
/// 2003, rho apparent density in g/cm^3).
struct BoneMaterialParams
{
    double densityIntercept = 0.0;       ///< g/cm^3
    double densitySlope = 0.001;         ///< g/cm^3 per HU
    double modulusCoefficient = 4730.0;  ///< MPa
    double modulusExponent = 1.56;
    double minimumModulus = 1.0;  ///< MPa, where density <= 0 (soft tissue, noise)
    double poissonRatio = 0.3;
    int bins = 10;  ///< materials, equal-width in E between min and max
    /// The density calibration was given for these values, so they need not be HU
    /// (hounsfield.h); the command line sets it with --density.
    bool calibrationGiven = false;
};

/// @brief Passes of node relaxation unless given: later passes find little (the L3 CT: 3
/// passes move 14 836 nodes, the third only a few hundred).
constexpr int kDefaultRelaxPasses = 3;
/// @brief The passes unless given: kDefaultRelaxPasses, none in voxel mode (its elements are
/// the voxels).
inline int
defaultRelaxPasses(ElementMode mode)
{
    return mode == ElementMode::VOXEL ? 0 : kDefaultRelaxPasses;
}
/// @brief How far a boundary node may move unless given, in voxels: inside the 0.1 voxel of
/// the SDF-1 surface that issue 7 allows, and enough for < 1% warnings on the L3 CT at SDF 1
/// (docs/quality.md).
constexpr double kDefaultRelaxShift = 0.09;

struct PipelineParams
{
    /// Reading the scan (read_scan.h, stream_scan.h).
    struct Read
    {
        /// DICOM: the series to read, UID or number in `info`'s list; empty: the largest.
        std::string series;
        /// DICOM: interpolate uneven or gapped slices onto a uniform grid at the median spacing.
        bool resampleSlices = false;
        /// A scan with no step that needs the whole image is read slice by slice into the grid
        /// (same mesh, less memory; stream_scan.h); false reads it whole.
        bool streaming = true;
    } read;

    /// The field meshed: crop, resample, smooth, labels, clean-up, morphology (DESIGN order).
    struct Prepare
    {
        /// Corners with value >= iso are inside (HU for CT).
        double iso = 200.0;
        /// Crop to the inclusive index box {i0, j0, k0, i1, j1, k1}; none: the whole scan.
        std::optional<std::array<int, 6>> roiIndex;
        /// Crop to the world box {x0, y0, z0, x1, y1, z1} (mm, LPS); none: the whole scan.
        std::optional<std::array<double, 6>> roiMm;
        /// Resample (trilinear) to this voxel size (mm); none: the scan's own.
        std::optional<std::array<double, 3>> voxelSizeMm;
        /// Gaussian smoothing, sigma in mm; 0: off.
        double smoothSigmaMm = 0.0;
        /// Label map (any image format, resampled onto the scan by physical point); empty: none.
        /// With labels the chosen ones are meshed as one body at the zero level of their
        /// smooth signed distance.
        std::string labelsFile;
        /// The labels meshed, numbers or names from labelNamesFile; empty: every nonzero one.
        std::vector<std::string> labels;
        /// Table of label names, "NUMBER NAME" per line; empty: none.
        std::string labelNamesFile;
        /// Hysteresis threshold (Canny 1986): voxels >= this, 18-connected to voxels >= iso,
        /// are inside too; NaN: off. The region-growing step of Kang, Engelke and Kalender's 3D
        /// adaptive segmentation of bone in CT (IEEE TMI 22(5), 2003): it keeps thin cortex and
        /// trabeculae that dip below the global threshold but continue bone that exceeds it.
        double hysteresisLow = std::numeric_limits<double>::quiet_NaN();
        /// Keep only the largest connected component (18-connected).
        bool keepLargest = false;
        /// Keep the components containing these world points (mm, LPS); empty: all.
        std::vector<std::array<double, 3>> seeds;
        /// Drop components smaller than this (mm^3); 0 keeps all; none: the island rule below.
        std::optional<double> minVolumeMm3;
        /// The island rule, the same at any voxel size: a component is dropped when it has
        /// fewer than islandVoxels voxels or less than islandFraction of the largest one's.
        /// Eight voxels are the smallest part that makes a hexahedron; a thousandth of the
        /// largest keeps every part that holds 0.1% of the bone (docs/quality.md lists what it
        /// removes on each shared scan).
        int islandVoxels = 8;
        double islandFraction = 0.001;
        /// Fill enclosed cavities (marrow spaces).
        bool fillCavities = false;
        /// Morphological closing and opening, ball radius in voxels; 0: off. Either meshes the
        /// mask's signed distance.
        int closeVoxels = 0, openVoxels = 0;
    } prepare;

    /// The mesher (mesh_scan.h).
    struct Mesh
    {
        /// Smooth-distortion factor in [0, 1]: 1 linear edge points, 0 midpoints.
        double sdf = 1.0;
        ElementMode mode = ElementMode::HEX_TET;
        /// 1 (C3D8, C3D4, C3D5) or 2 (C3D20R, C3D10, pyramids as collapsed C3D20R).
        int order = 1;
        /// Refuse a mesh whose estimated memory exceeds this many bytes; 0: no limit; none: the
        /// memory available when the call starts.
        std::optional<std::uint64_t> maxMemoryBytes;
        /// An empty mesh is a result, not an EmptyMeshError.
        bool allowEmpty = false;
        /// Refuse a mesh with more nodes or elements than this once they are counted, before it
        /// is allocated: the output format's (outputIdLimit in write_mesh.h, which the command
        /// line sets from -o; writeResult checks it again). Not an option: the output sets it.
        IdLimit idLimit;
        /// Mesh and improve slab by slab along z, this many slabs (docs/design.md §10); the
        /// same bytes as 0 (whole), less memory for the improvement. Not with voxel mode or the
        /// warp.
        int slabs = 0;
        /// Where the slabs' finished parts wait until the last slab is done (a scratch file of
        /// about the mesh's size, unlinked at once); empty: the system's temporary directory.
        /// Not an option: the command line gives the output's folder.
        std::string spillDirectory;
    } mesh;

    /// What improves the mesh after the mesher (corner_warp.h, node_relax.h).
    struct Improve
    {
        /// Corner warp distance as a fraction of an edge, in [0, kMaxWarpAlpha]; 0: off.
        double warpAlpha = 0.0;
        /// Passes of node relaxation in [0, kMaxRelaxPasses]; none: kDefaultRelaxPasses, 0 in
        /// voxel mode.
        std::optional<int> relaxPasses;
        /// How far the relaxation may move a boundary node, in voxels, in [0, kMaxRelaxShift].
        double relaxShift = kDefaultRelaxShift;

        /// relaxPasses, or its default for `mode`.
        int passes(ElementMode mode) const
        {
            return relaxPasses ? *relaxPasses : defaultRelaxPasses(mode);
        }
    } improve;

    /// The FE model written with the mesh (fe_model.h, bone_materials.h).
    struct Fe
    {
        /// Inferior-to-superior world axis (LPS superior by default).
        std::array<double, 3> axis{0, 0, 1};
        /// INFERIOR / SUPERIOR node sets: nodes within this distance (mm) of the ends.
        double bandMm = 1.0;
        /// One material {E (MPa), nu}; none: no material unless boneMaterials.
        std::optional<std::array<double, 2>> material;
        /// Materials from HU: density a + b HU, E = c rho^p, binned (the scan's values before
        /// smoothing and masks).
        bool boneMaterials = false;
        BoneMaterialParams bone;
        /// Material of single labels, label (number or name) to {E, nu}; needs a material for
        /// the other elements.
        std::vector<std::pair<std::string, std::array<double, 2>>> labelMaterials;
        /// A runnable load case; NONE: the mesh, its sets and materials only.
        LoadCase loadCase = LoadCase::NONE;
        /// Compression: the superior end moved this far (mm) towards inferior.
        double displacementMm = 0.0;
        /// Torsion: the superior end rotated this far (degrees) about the axis, right hand.
        double angleDeg = 0.0;
        /// Load through rigid end plates (*RIGID BODY) instead of the end nodes themselves.
        bool plates = false;
        /// CalculiX only: an iterative *STATIC solver instead of the direct one.
        CcxSolver solver = CcxSolver::DIRECT;
    } fe;

    /// The element quality summary (mesh_quality.h).
    struct Quality
    {
        bool measure = true;
    } quality;

    /// What the mesh file holds (write_mesh.h).
    struct Output
    {
        InpDialect dialect = InpDialect::ABAQUS;
        /// Coordinates in RAS instead of ITK's LPS.
        bool ras = false;
        /// .vtu: zlib-compress the appended arrays.
        bool compress = false;
        /// Also write the grids behind the mesh (scan, inside corners, each cell's case) to this
        /// .vdb, before meshing; empty: none.
        std::string gridsPath;
    } output;

    /// Worker threads of the call (a tbb::task_arena of its own); 0: all cores. Never changes
    /// the output.
    int threads = 0;
};

/// The slabs' finished parts of a mesh, on disk (src/slabs/slab_parts.h).
struct SlabParts;

/// @brief A mesh's sizes.
struct MeshSizes
{
    std::uint64_t nodes = 0, cornerNodes = 0, edgeNodes = 0, centreNodes = 0, midEdgeNodes = 0;
    std::uint64_t hexes = 0, tets = 0, pyramids = 0, transitionFaces = 0;

    std::uint64_t elements() const { return hexes + tets + pyramids; }
};

/// @brief Everything a run made and found.
struct PipelineResult
{
    /// What was read: its path ("" for an image in memory), a one-line description, the
    /// scan's geometry, index box and smallest value.
    std::string inputPath, inputDescription;
    ScanGeometry geometry;
    std::array<int, 3> dims{0, 0, 0};
    double minimum = 0;
    /// The steps that changed the field, as the report lists them: the index box cropped to
    /// and the dims after it, the dims after resampling.
    std::optional<std::array<std::array<int, 3>, 2>> roiBox;
    std::array<int, 3> roiDims{0, 0, 0}, resampledDims{0, 0, 0};
    /// The isovalue meshed: prepare.iso, or 0 (the zero level of a signed distance) with
    /// labels or morphology.
    double meshedIso = 0;
    /// The clean-up's findings, and the isovalue it thresholded at; prepared is false for .vdb
    /// input, which is not prepared.
    bool prepared = false;
    PrepareReport preparation;
    double preparedIso = 0;
    /// Labels: the ones meshed, and the label names read.
    std::vector<std::int32_t> chosenLabels;
    std::map<std::int32_t, std::string> labelNames;

    VolumeMesh mesh;
    /// In slabs, where no stage after them needs the whole mesh (no labels, RAS, order 2,
    /// materials or load case): the mesh's arrays wait here, on disk, and `mesh` holds only
    /// its group sizes and transition faces; writeResult() writes .vtu from them a slab at a
    /// time, assembleMesh() reads them into `mesh`.
    std::shared_ptr<SlabParts> meshParts;
    /// @brief The mesh's sizes, whether in `mesh` or in meshParts.
    MeshSizes meshSizes() const;
    FeModel model;
    CornerWarpReport warp;
    NodeRelaxReport relax;
    /// Elements per connected component, largest first.
    std::vector<std::uint64_t> components;
    std::optional<MeshQuality> quality;
    /// The threads the call ran on.
    int threads = 0;
    /// The memory the guard estimated the run to need beyond the scan (mesh_memory_guard.h),
    /// bytes; 0 for a result that was not meshed. And the scan's sparse grid as it was meshed
    /// (OpenVDB's memUsage), bytes.
    std::uint64_t memoryEstimateBytes = 0, gridBytes = 0;
    /// Slab by slab (PipelineParams::Mesh::slabs): the slabs meshed and their ghost depth on
    /// each side, in cells; 0 when meshed whole.
    int slabs = 0, slabGhostCells = 0;
    /// Why a run not asked for slabs was meshed in slabs (the whole mesh's estimate past
    /// PipelineParams::Mesh::maxMemoryBytes), for a front end to say; empty otherwise.
    std::string slabsWhy;

    /// The input file's SHA-256 (hex), computed beside the other stages; invalid for an image
    /// in memory. writeResult() waits for it.
    std::shared_future<std::string> inputDigest;
};

/// @brief The threshold found components but nothing was left to mesh (and allowEmpty is
/// off): the message names the step that removed them, and `partial` holds what the run found
/// until then (the input, the clean-up's components) for a report.
struct EmptyResultError : EmptyMeshError
{
    EmptyResultError(const std::string& text, std::shared_ptr<PipelineResult> partial);
    std::shared_ptr<PipelineResult> partial;
};

/// @brief Checks every parameter's range and their combinations, before any work.
/// @throw UsageError naming the parameter's option and the allowed values.
void checkParams(const PipelineParams& params);

/// @brief Reads `path` (an image file, a DICOM directory or a .vdb) and runs every stage up to
/// the quality summary, on params.threads threads of its own arena.
/// @throw InputError, UsageError, EmptyMeshError (EmptyResultError when the scan had voxels
/// but nothing was left), MemoryLimitError, CancelledError (the flag
/// of `progress` was raised); nothing is written but params.output.gridsPath.
PipelineResult meshFile(
    const std::string& path, const PipelineParams& params, const Progress& progress = {});

/// @brief The same for an image in memory (no streaming, no digest; bone materials read its
/// values). `name` stands for the input in messages and the heading.
PipelineResult meshImage(DenseImage image, const std::string& name, const PipelineParams& params,
    const Progress& progress = {});

/// @brief The mesher's parameters of a run that meshes at `iso` (PipelineResult::meshedIso).
MeshParams mesherParams(const PipelineParams& params, double iso);

/// @brief The SDFs of a sweep unless given (sdf_sweep.h's parseSdfList reads it): the paper's
/// Table 3, 0 to 1 by 0.1.
inline const char* const kDefaultSweepSdfs = "0:1:0.1";

/// @brief The paper's Table 3 for a file: the field meshFile() would mesh, read and prepared
/// the same way, meshed at each SDF in `sdfs` (and at 1, the reference) with the mesher's and
/// improvement parameters of `params` (params.mesh.sdf is not used).
/// @param description receives a one-line description of what was read, if not null.
std::vector<SweepRow> sweepFile(const std::string& path, const PipelineParams& params,
    const std::vector<double>& sdfs, const Progress& progress = {},
    std::string* description = nullptr);

/// @brief The heading lines of the mesh file: the tool and its version, the input and its
/// SHA-256 `digest`, the record of the parameters that made the mesh (parameter_record.h) and
/// the `job` digest; an empty digest or job leaves its part out.
std::vector<std::string> headingLines(const PipelineResult& result, const PipelineParams& params,
    const std::string& digest, const std::string& job);

/// @brief Reads a mesh that waits in result.meshParts into result.mesh (nothing when it is
/// there already).
/// @throw OutputError when its scratch file cannot be read back.
void assembleMesh(PipelineResult& result);

/// @brief Writes the mesh in the format of `path`'s extension with its FE model and heading;
/// the file appears whole or not at all. Waits for the input digest (Stage::INPUT_HASH). A
/// mesh in result.meshParts is written from them to a raw .vtu, else assembled first.
/// @throw OutputError, CancelledError.
void writeResult(const std::string& path, PipelineResult& result, const PipelineParams& params,
    const Progress& progress = {});

}  // namespace vdbmesh
