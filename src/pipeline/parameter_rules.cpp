// The table of parameter relations (parameter_rules.h) and the three checks that walk it.
#include "vdbmesh/pipeline/parameter_rules.h"

#include "vdbmesh/pipeline/parameter_record.h"
#include "vdbmesh/read/read_scan.h"
#include "vdbmesh/util/errors.h"

#include "util/path_suffix.h"

#include <algorithm>
#include <filesystem>

namespace vdbmesh {

namespace {

using detail::endsWith;
using Relation = ParameterRelation;
constexpr ParameterEffect NEUTRAL = ParameterEffect::NEUTRAL;

Relation
needs(std::vector<std::string_view> others, std::string_view why, std::string_view value = {})
{
    return {Relation::NEEDS, std::move(others), value, why};
}

Relation
conflicts(std::vector<std::string_view> others, std::string_view why, std::string_view value = {})
{
    return {Relation::CONFLICTS, std::move(others), value, why};
}

const std::vector<std::string_view> kInp{".inp"};

std::vector<ParameterRule>
makeRules()
{
    const Relation labelsOnly = needs({"prepare.labelsFile"}, "it applies to a label map");
    const Relation notWithLabels = conflicts({"prepare.labelsFile"},
        "labels are meshed at the zero level of their signed distance, which replaces the scan's "
        "values");
    const Relation boneOnly = needs({"fe.boneMaterials"}, "it is a parameter of the HU materials");
    const Relation deckOnly = needs({"fe.loadCase"}, "it is a parameter of the load case");
    const Relation materials = needs({"fe.material", "fe.boneMaterials"},
        "the elements need a material first (E,nu or HU materials)");
    const Relation islandRule =
        conflicts({"prepare.minVolumeMm3"}, "a minimum volume replaces the island rule");
    const auto image = InputKind::IMAGE;
    return {
        {"threads", NEUTRAL, {}, {}, {}},
        {"read.series", {}, {}, InputKind::DICOM, {}},
        {"read.resampleSlices", {}, {}, InputKind::DICOM, {}},
        {"read.streaming", NEUTRAL, {}, {}, {}},
        {"prepare.iso", {}, {notWithLabels}, {}, {}},
        {"prepare.roiIndex", {},
            {conflicts({"prepare.roiMm"}, "one box crops the scan (index or mm)")}, image, {}},
        {"prepare.roiMm", {}, {}, image, {}},
        {"prepare.voxelSizeMm", {}, {}, image, {}},
        {"prepare.smoothSigmaMm", {}, {notWithLabels}, image, {}},
        {"prepare.labelsFile", {}, {}, image, {}},
        {"prepare.labels", {}, {labelsOnly}, image, {}},
        {"prepare.labelNamesFile", {}, {labelsOnly}, image, {}},
        {"prepare.hysteresisLow", {}, {notWithLabels}, image, {}},
        {"prepare.keepLargest", {}, {}, image, {}},
        {"prepare.seeds", {}, {}, image, {}},
        {"prepare.minVolumeMm3", {}, {}, image, {}},
        {"prepare.islandVoxels", {}, {islandRule}, image, {}},
        {"prepare.islandFraction", {}, {islandRule}, image, {}},
        {"prepare.fillCavities", {}, {}, image, {}},
        {"prepare.closeVoxels", {}, {}, image, {}},
        {"prepare.openVoxels", {}, {}, image, {}},
        {"mesh.sdf", {}, {conflicts({"mesh.mode"}, "voxel mode has no cut cells", "\"voxel\"")}, {},
            {}},
        {"mesh.mode", {}, {}, {}, {}},
        {"mesh.order", {}, {}, {}, {".inp", ".vtu", ".msh"}},
        {"mesh.maxMemoryBytes", NEUTRAL, {}, {}, {}},
        {"mesh.allowEmpty", NEUTRAL, {}, {}, {}},
        {"mesh.slabs", NEUTRAL,
            {conflicts({"mesh.mode"}, "voxel mode is meshed whole", "\"voxel\""),
                conflicts({"improve.warpAlpha"},
                    "the warp merges nodes across cells and is not slab-aware yet")},
            {}, {}},
        {"improve.warpAlpha", {}, {}, {}, {}},
        {"improve.relaxPasses", {}, {}, {}, {}},
        {"improve.relaxShift", {},
            {conflicts({"improve.relaxPasses"}, "there is no relaxation to limit", "0"),
                conflicts({"mesh.mode"}, "voxel mode is not relaxed", "\"voxel\"")},
            {}, {}},
        {"fe.axis", {}, {}, {}, kInp},
        {"fe.bandMm", {}, {}, {}, kInp},
        {"fe.material", {},
            {conflicts({"fe.boneMaterials"}, "one material replaces the HU materials")}, {}, kInp},
        {"fe.boneMaterials", {}, {}, image, kInp},
        {"fe.bone.densityIntercept", {}, {boneOnly}, {}, kInp},
        {"fe.bone.densitySlope", {}, {boneOnly}, {}, kInp},
        {"fe.bone.modulusCoefficient", {}, {boneOnly}, {}, kInp},
        {"fe.bone.modulusExponent", {}, {boneOnly}, {}, kInp},
        {"fe.bone.minimumModulus", {}, {boneOnly}, {}, kInp},
        {"fe.bone.poissonRatio", {}, {boneOnly}, {}, kInp},
        {"fe.bone.bins", {}, {boneOnly}, {}, kInp},
        {"fe.bone.calibrationGiven", {}, {boneOnly}, {}, kInp},
        {"fe.labelMaterials", {}, {materials, labelsOnly}, {}, kInp},
        {"fe.loadCase", {}, {materials}, {}, kInp},
        {"fe.displacementMm", {},
            {needs({"fe.loadCase"}, "it is the compression deck's", "\"compression\"")}, {}, kInp},
        {"fe.angleDeg", {}, {needs({"fe.loadCase"}, "it is the torsion deck's", "\"torsion\"")}, {},
            kInp},
        {"fe.plates", {}, {deckOnly}, {}, kInp},
        {"fe.solver", {},
            {deckOnly,
                needs({"output.dialect"}, "the iterative solvers are CalculiX's", "\"calculix\"")},
            {}, kInp},
        {"quality.measure", NEUTRAL, {}, {}, {}},
        {"output.dialect", {}, {}, {}, kInp},
        {"output.ras", {}, {}, {}, {}},
        {"output.compress", {}, {}, {}, {".vtu"}},
        {"output.gridsPath", NEUTRAL, {}, {}, {}},
    };
}

const nlohmann::json&
defaultValues()
{
    static const nlohmann::json values = parameterValues(PipelineParams{});
    return values;
}

bool
isSetIn(const nlohmann::json& values, std::string_view path)
{
    const std::string key(path);
    return values.at(key) != defaultValues().at(key);
}

// "{a} or {b}"
std::string
tokens(const std::vector<std::string_view>& paths)
{
    std::string s;
    for (std::size_t i = 0; i < paths.size(); ++i)
        s += (i ? " or {" : "{") + std::string(paths[i]) + "}";
    return s;
}

}  // namespace

const std::vector<ParameterRule>&
parameterRules()
{
    static const std::vector<ParameterRule> rules = makeRules();
    return rules;
}

const ParameterRule*
parameterRule(std::string_view path)
{
    for (const auto& rule : parameterRules()) {
        if (rule.path == path) return &rule;
    }
    return nullptr;
}

bool
isParameterSet(const PipelineParams& params, std::string_view path)
{
    return isSetIn(parameterValues(params), path);
}

void
checkParameterRelations(const PipelineParams& params)
{
    const nlohmann::json values = parameterValues(params);
    for (const auto& rule : parameterRules()) {
        if (!isSetIn(values, rule.path)) continue;
        const std::string path(rule.path);
        for (const auto& relation : rule.relations) {
            const auto holds = [&](std::string_view other) {
                if (relation.value.empty()) return isSetIn(values, other);
                return values.at(std::string(other)).dump() == relation.value;
            };
            // "{path} calculix", "{path} 0": the other at the value the relation names.
            const auto withValue = [&](const std::string& names) {
                if (relation.value.empty()) return names;
                const auto v = nlohmann::json::parse(relation.value);
                return names + " " + (v.is_string() ? v.get<std::string>() : v.dump());
            };
            const bool any = std::any_of(relation.others.begin(), relation.others.end(), holds);
            if (relation.kind == Relation::NEEDS && !any) {
                throw ParameterError(path, "",
                    "{" + path + "} needs " + withValue(tokens(relation.others)) + ": " +
                        std::string(relation.why));
            }
            if (relation.kind == Relation::CONFLICTS && any) {
                std::vector<std::string_view> set;
                std::copy_if(
                    relation.others.begin(), relation.others.end(), std::back_inserter(set), holds);
                throw ParameterError(path, "",
                    "{" + path + "} cannot be used with " + withValue(tokens(set)) + ": " +
                        std::string(relation.why));
            }
        }
    }
}

void
checkInputParams(const std::string& path, const PipelineParams& params)
{
    const bool vdb = isVdbPath(path);
    std::error_code ec;
    const bool dicom = std::filesystem::is_directory(path, ec);
    const nlohmann::json values = parameterValues(params);
    for (const auto& rule : parameterRules()) {
        if (rule.input == InputKind::ANY || !isSetIn(values, rule.path)) continue;
        const std::string name(rule.path);
        if (rule.input == InputKind::IMAGE && vdb)
            throw ParameterError(name, "",
                "{" + name + "} needs a scan image: " + path +
                    " is a .vdb grid, which is meshed as it is");
        if (rule.input == InputKind::DICOM && !dicom)
            throw ParameterError(
                name, "", "{" + name + "} needs a DICOM series (a folder): " + path + " is a file");
    }
}

void
checkOutputParams(const std::string& path, const PipelineParams& params)
{
    const nlohmann::json values = parameterValues(params);
    for (const auto& rule : parameterRules()) {
        if (rule.outputs.empty() || !isSetIn(values, rule.path)) continue;
        if (std::any_of(rule.outputs.begin(), rule.outputs.end(),
                [&](std::string_view ext) { return endsWith(path, ext); }))
            continue;
        std::string formats;
        for (std::size_t i = 0; i < rule.outputs.size(); ++i)
            formats += (i ? ", " : "") + std::string(rule.outputs[i]);
        const std::string name(rule.path);
        throw ParameterError(
            name, "", "{" + name + "} acts on " + formats + " output only, not on " + path);
    }
}

}  // namespace vdbmesh
