// Parameter tokens in the library's messages, and their spelling by the library itself.
#include "vdbmesh/util/errors.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>

namespace vdbmesh {

namespace {

// Every field of PipelineParams by its path, in parameterRules()' order, and the sweep's SDFs.
const std::vector<std::string_view> kParameterPaths{
    "threads",
    "read.series",
    "read.resampleSlices",
    "read.streaming",
    "prepare.iso",
    "prepare.roiIndex",
    "prepare.roiMm",
    "prepare.voxelSizeMm",
    "prepare.smoothSigmaMm",
    "prepare.labelsFile",
    "prepare.labels",
    "prepare.labelNamesFile",
    "prepare.hysteresisLow",
    "prepare.keepLargest",
    "prepare.seeds",
    "prepare.minVolumeMm3",
    "prepare.islandVoxels",
    "prepare.islandFraction",
    "prepare.fillCavities",
    "prepare.closeVoxels",
    "prepare.openVoxels",
    "mesh.sdf",
    "mesh.mode",
    "mesh.order",
    "mesh.maxMemoryBytes",
    "mesh.allowEmpty",
    "mesh.slabs",
    "improve.warpAlpha",
    "improve.relaxPasses",
    "improve.relaxShift",
    "fe.axis",
    "fe.bandMm",
    "fe.material",
    "fe.boneMaterials",
    "fe.bone.densityIntercept",
    "fe.bone.densitySlope",
    "fe.bone.modulusCoefficient",
    "fe.bone.modulusExponent",
    "fe.bone.minimumModulus",
    "fe.bone.poissonRatio",
    "fe.bone.bins",
    "fe.bone.calibrationGiven",
    "fe.labelMaterials",
    "fe.loadCase",
    "fe.displacementMm",
    "fe.angleDeg",
    "fe.plates",
    "fe.solver",
    "quality.measure",
    "output.dialect",
    "output.ras",
    "output.compress",
    "output.gridsPath",
    "sweep.sdfs",
};

bool
isNameChar(char c)
{
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.';
}

}  // namespace

std::string
spellParameters(
    std::string_view text, const std::function<std::optional<std::string>(std::string_view)>& spell)
{
    std::string out;
    out.reserve(text.size());
    std::size_t i = 0;
    while (i < text.size()) {
        const std::size_t open = text.find('{', i);
        if (open == std::string_view::npos) break;
        std::size_t end = open + 1;
        while (end < text.size() && isNameChar(text[end])) ++end;
        const std::string_view name = text.substr(open + 1, end - open - 1);
        const bool token = end < text.size() && text[end] == '}' && !name.empty() &&
            std::islower(static_cast<unsigned char>(name[0]));
        const std::optional<std::string> spelled = token ? spell(name) : std::nullopt;
        out.append(text.substr(i, open - i));
        if (spelled) {
            out += *spelled;
            i = end + 1;
        } else {
            out += '{';
            i = open + 1;
        }
    }
    out.append(text.substr(std::min(i, text.size())));
    return out;
}

const std::vector<std::string_view>&
parameterPaths()
{
    return kParameterPaths;
}

std::optional<std::string>
libraryParameterName(std::string_view path)
{
    if (std::find(kParameterPaths.begin(), kParameterPaths.end(), path) == kParameterPaths.end())
        return std::nullopt;
    return std::string(path);
}

std::string
parameterValue(double value)
{
    std::array<char, 32> buffer{};
    const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), r.ptr);
}

}  // namespace vdbmesh
