/// @file stream_match.h
/// @brief The check that streamScan() gives what the whole-image path (readInputImage(),
/// prepareField(), denseToScan()) gives: geometry, clean-up report, every voxel the mesher
/// reads, and the mesh in every cell mode.
#pragma once

#include "vdbmesh/prepare/prepare_field.h"

#include <string>
#include <vector>

namespace vdbmesh::test {

/// @param what names the case in failure messages.
/// @param bySlices whether the input must be read slice by slice (else whole, as streamScan()
/// reads what only ITK reads: StreamedScan::readWhole).
void expectStreamMatchesDense(const std::string& path, const PrepareParams& params,
    const std::string& what, bool bySlices = true);

/// @brief Five clean-ups at `iso`: none, islands under 20 mm^3 removed, the largest part
/// kept, cavities filled, cavities filled and islands under 5 mm^3 removed.
std::vector<PrepareParams> cleanUpVariants(double iso);

}  // namespace vdbmesh::test
