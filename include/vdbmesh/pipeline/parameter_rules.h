/// @file parameter_rules.h
/// @brief The one table of what each pipeline parameter does: whether it can change a byte of
/// the mesh, which other parameters it needs or is refused with, and the inputs and outputs it
/// acts on. checkParams() and the two checks below walk it before any work, so that every
/// parameter either changes the result or is refused with the reason; the record of a mesh
/// (parameter_record.h) holds exactly the parameters whose effect is MESH.
#pragma once

#include "vdbmesh/vdbmesh.h"

#include <string>
#include <string_view>
#include <vector>

namespace vdbmesh {

enum class ParameterEffect : std::uint8_t {
    MESH,     ///< can change the mesh file's bytes: recorded in its heading and report
    NEUTRAL,  ///< never changes them (threads, memory limits, what is reported)
};

/// @brief The inputs a parameter acts on.
enum class InputKind : std::uint8_t {
    ANY,
    IMAGE,  ///< a scan image or DICOM series, not a .vdb grid (which is meshed as it is)
    DICOM,  ///< a DICOM series
};

/// @brief One relation of a parameter to others, when the parameter is set (differs from its
/// default).
struct ParameterRelation
{
    enum Kind : std::uint8_t {
        NEEDS,      ///< one of `others` must be set (to `value`, if given) for it to act
        CONFLICTS,  ///< none of `others` may be set with it (to `value`, if given)
    } kind = NEEDS;
    std::vector<std::string_view> others;
    /// The value the other must have (NEEDS) or must not have (CONFLICTS), as
    /// parameterValues() writes it ("\"calculix\"", "0"); empty: any but its default.
    std::string_view value;
    /// Why, completing "{path} needs {other}: " or "{path} cannot be used with {other}: ".
    std::string_view why;
};

struct ParameterRule
{
    std::string_view path;  ///< as in parameterPaths(): "prepare.iso"
    ParameterEffect effect = ParameterEffect::MESH;
    std::vector<ParameterRelation> relations;
    InputKind input = InputKind::ANY;
    /// The mesh formats it acts on, by extension (".inp"); empty: every format.
    std::vector<std::string_view> outputs;
};

/// @brief Every parameter of PipelineParams, in parameterValues()'s order.
const std::vector<ParameterRule>& parameterRules();

/// @brief The rule of `path`, or null.
const ParameterRule* parameterRule(std::string_view path);

/// @brief Whether `path` differs from its default in `params`.
bool isParameterSet(const PipelineParams& params, std::string_view path);

/// @brief The relations of every set parameter. checkParams() calls it.
/// @throw ParameterError naming the parameter and the one it needs or conflicts with.
void checkParameterRelations(const PipelineParams& params);

/// @brief Every set parameter acts on the input at `path` (.vdb grids skip the preparation;
/// only DICOM series have series). meshFile() calls it before reading.
/// @throw ParameterError naming the parameter and the input.
void checkInputParams(const std::string& path, const PipelineParams& params);

/// @brief Every set parameter acts on the mesh format of `path` (the FE model is written to
/// .inp only, compression is .vtu's). writeResult() calls it; a front end calls it before
/// any work.
/// @throw ParameterError naming the parameter and the format.
void checkOutputParams(const std::string& path, const PipelineParams& params);

}  // namespace vdbmesh
