/// @file parameter_record.h
/// @brief The parameters of a run as data: every field of PipelineParams by its path, the
/// record of a mesh (the parameters that can change its bytes, as its heading and report
/// hold them), and the digest of a job (what batch compares to know a job is done).
#pragma once

#include "vdbmesh/vdbmesh.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace vdbmesh {

/// @brief Every parameter as one flat JSON object, path to value ("prepare.iso": 200); an
/// absent optional and a NaN are null, enums their names. Doubles are written as the shortest
/// decimal that reads back exactly, so a record read back is the same parameters.
nlohmann::json parameterValues(const PipelineParams& params);

/// @brief Sets the parameters `values` holds (paths as parameterValues() writes them; a path
/// it leaves out keeps its value in `params`).
/// @throw UsageError naming the path whose key or value is not a parameter's.
void setParameterValues(PipelineParams& params, const nlohmann::json& values);

/// @brief What made a mesh: parameterValues() of the parameters whose effect is MESH
/// (parameter_rules.h), defaults included, so that a later default changes no rerun.
nlohmann::json meshParameterRecord(const PipelineParams& params);

/// @brief The record as heading lines "parameters: path=value path=value ...", each at most
/// `width` characters (ABAQUS reads 256).
std::vector<std::string> recordLines(const nlohmann::json& record, std::size_t width = 200);

/// @brief One job's identity: SHA-256 (hex) of the tool's version, the input's SHA-256 and the
/// record, so that a job is "the same" exactly when all three are.
std::string jobDigest(const std::string& inputSha256, const nlohmann::json& record);

/// @brief The job digest a mesh file's heading recorded ("job: <hex>": .inp, .vtu, .ply), or ""
/// when it holds none (.msh has no heading, .stl's 80 bytes hold only its start; a file of an
/// older vdbmesh; no such file).
std::string recordedJobDigest(const std::string& meshPath);

/// @brief A job as its report (pipeline_report.h) recorded it, to run again.
struct RecordedJob
{
    PipelineParams params;  ///< the record's parameters; the others their defaults
    std::string input, inputSha256, output, version;
};

/// @brief Reads the job a `--report` file recorded.
/// @throw InputError naming `reportPath` when it is not such a report.
RecordedJob readRecordedJob(const std::string& reportPath);

/// @brief Refuses to rerun `job` on an input whose bytes are not the recorded ones.
/// @throw InputError naming `inputPath`, both digests and the report.
void checkRecordedInput(
    const RecordedJob& job, const std::string& inputPath, const std::string& reportPath);

}  // namespace vdbmesh
