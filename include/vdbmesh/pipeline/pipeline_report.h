/// @file pipeline_report.h
/// @brief A pipeline run as JSON (the `--report` of `vdbmesh mesh`): the input, the steps that
/// changed the field, the options, the counts, the FE model and the quality summary. What the
/// machine measured (timings, memory) the caller adds.
#pragma once

#include "vdbmesh/vdbmesh.h"

#include <nlohmann/json.hpp>

#include <string>

namespace vdbmesh {

/// @param outputPath the mesh file written, as the report names it.
nlohmann::json pipelineReport(
    const PipelineResult& result, const PipelineParams& params, const std::string& outputPath);

}  // namespace vdbmesh
