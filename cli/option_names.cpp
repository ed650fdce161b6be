#include "option_names.h"

#include "vdbmesh/util/errors.h"

#include <array>
#include <utility>

namespace vdbmesh::cli {

namespace {

// Each parameter a library message names (errors.cpp lists them) and the option setting it;
// the suite checks that the two lists hold the same paths.
constexpr std::array<std::pair<std::string_view, std::string_view>, 54> kParameterOptions{{
    {"threads", "--threads"},
    {"read.series", "--series"},
    {"read.resampleSlices", "--resample"},
    {"read.streaming", "--no-streaming"},
    {"prepare.iso", "--iso"},
    {"prepare.roiIndex", "--roi"},
    {"prepare.roiMm", "--roi-mm"},
    {"prepare.voxelSizeMm", "--voxel-size"},
    {"prepare.smoothSigmaMm", "--smooth"},
    {"prepare.labelsFile", "--labels"},
    {"prepare.labels", "--label"},
    {"prepare.labelNamesFile", "--label-names"},
    {"prepare.hysteresisLow", "--hysteresis"},
    {"prepare.keepLargest", "--largest"},
    {"prepare.seeds", "--seed"},
    {"prepare.minVolumeMm3", "--min-volume"},
    {"prepare.islandVoxels", "--island-voxels"},
    {"prepare.islandFraction", "--island-fraction"},
    {"prepare.fillCavities", "--fill-cavities"},
    {"prepare.closeVoxels", "--close"},
    {"prepare.openVoxels", "--open"},
    {"mesh.sdf", "--sdf"},
    {"mesh.mode", "--mode"},
    {"mesh.order", "--order"},
    {"mesh.maxMemoryBytes", "--max-memory"},
    {"mesh.allowEmpty", "--allow-empty"},
    {"mesh.slabs", "--slabs"},
    {"improve.warpAlpha", "--warp"},
    {"improve.relaxPasses", "--relax"},
    {"improve.relaxShift", "--relax-shift"},
    {"fe.axis", "--axis"},
    {"fe.bandMm", "--band"},
    {"fe.material", "--material"},
    {"fe.boneMaterials", "--bone-materials"},
    {"fe.bone.densityIntercept", "--density"},
    {"fe.bone.densitySlope", "--density"},
    {"fe.bone.modulusCoefficient", "--modulus"},
    {"fe.bone.modulusExponent", "--modulus"},
    {"fe.bone.minimumModulus", "--min-modulus"},
    {"fe.bone.poissonRatio", "--bone-poisson"},
    {"fe.bone.bins", "--bins"},
    {"fe.bone.calibrationGiven", "--density"},
    {"fe.labelMaterials", "--label-material"},
    {"fe.loadCase", "--deck"},
    {"fe.displacementMm", "--displacement"},
    {"fe.angleDeg", "--angle"},
    {"fe.plates", "--plates"},
    {"fe.solver", "--solver"},
    {"quality.measure", "--no-quality"},
    {"output.dialect", "--dialect"},
    {"output.ras", "--ras"},
    {"output.compress", "--compress"},
    {"output.gridsPath", "--grids"},
    {"sweep.sdfs", "--sdf"},
}};

}  // namespace

std::optional<std::string>
optionName(std::string_view parameter)
{
    for (const auto& [path, option] : kParameterOptions) {
        if (path == parameter) return std::string(option);
    }
    return std::nullopt;
}

std::vector<std::string>
parametersOfOption(std::string_view option)
{
    std::vector<std::string> paths;
    for (const auto& [path, name] : kParameterOptions) {
        if (name == option && path != "sweep.sdfs") paths.emplace_back(path);
    }
    return paths;
}

std::string
commandLineMessage(const std::exception& error)
{
    const auto* worded = dynamic_cast<const ErrorText*>(&error);
    return worded ? spellParameters(worded->text(), optionName) : error.what();
}

}  // namespace vdbmesh::cli
