/// @file sdf_sweep.h
/// @brief The paper's Table 3 for any scan: for each smooth-distortion factor, the elements,
/// errors and warnings, and what smoothness costs (volume, and how far the boundary nodes sit
/// from where SDF 1 puts them).
#pragma once

#include "vdbmesh/improve/improve_mesh.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/quality/mesh_quality.h"
#include "vdbmesh/read/scan.h"

#include <string>
#include <vector>

namespace vdbmesh {

struct SweepRow
{
    double sdf = 0;
    std::uint64_t elements = 0, cutCellElements = 0;  ///< cut-cell elements: tets and pyramids
    std::uint64_t errors = 0, warnings = 0, strictWarnings = 0, cutCellWarnings = 0;
    double volume = 0;
    /// Boundary (edge) nodes' distance from their SDF-1 position, in voxels (the along-edge
    /// gap: an upper bound on the distance to the SDF-1 surface). The node set and numbering
    /// do not depend on the SDF, so the nodes pair up by id.
    double meanShift = 0, maxShift = 0;
};

/// @brief Meshes `scan` at each SDF (and at 1, the reference, never improved) with `mesher`
/// otherwise, and improves each mesh with `improve`.
std::vector<SweepRow> sweepSdf(const Scan& scan, MeshParams mesher, const ImproveParams& improve,
    const std::vector<double>& sdfs, const QualityCriteria& criteria = {});

/// A range a:b:step gives at most this many values (each one is a whole mesh).
constexpr int kMaxSweepSdfs = 1000;

/// @brief "a:b:step" (inclusive, e.g. 0:1:0.1) or "a,b,c".
/// @throw UsageError for anything else, values outside [0, 1] or a range of more than
/// kMaxSweepSdfs values.
std::vector<double> parseSdfList(const std::string& text);

/// @brief CSV with a header line.
std::string sweepCsv(const std::vector<SweepRow>& rows);

/// @brief An SVG line plot of warnings (% of all elements) and the mean boundary shift
/// against the SDF, with the paper's Table 3 warnings for reference when `paper` is set.
std::string sweepSvg(const std::vector<SweepRow>& rows, const std::string& title, bool paper);

}  // namespace vdbmesh
