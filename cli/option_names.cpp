#include "option_names.h"

#include "vdbmesh/util/errors.h"

#include <array>
#include <utility>

namespace vdbmesh::cli {

namespace {

// Each parameter a library message names (errors.cpp lists them) and the option setting it;
// the suite checks that the two lists hold the same paths.
constexpr std::array<std::pair<std::string_view, std::string_view>, 40> kParameterOptions{{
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
    {"prepare.fillCavities", "--fill-cavities"},
    {"prepare.closeVoxels", "--close"},
    {"prepare.openVoxels", "--open"},
    {"mesh.sdf", "--sdf"},
    {"mesh.mode", "--mode"},
    {"mesh.order", "--order"},
    {"mesh.maxMemoryBytes", "--max-memory"},
    {"mesh.allowEmpty", "--allow-empty"},
    {"improve.warpAlpha", "--warp"},
    {"improve.relaxPasses", "--relax"},
    {"improve.relaxShift", "--relax-shift"},
    {"fe.axis", "--axis"},
    {"fe.bandMm", "--band"},
    {"fe.material", "--material"},
    {"fe.boneMaterials", "--bone-materials"},
    {"fe.bone.bins", "--bins"},
    {"fe.labelMaterials", "--label-material"},
    {"fe.loadCase", "--deck"},
    {"fe.displacementMm", "--displacement"},
    {"fe.angleDeg", "--angle"},
    {"fe.solver", "--solver"},
    {"output.dialect", "--dialect"},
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

std::string
commandLineMessage(const std::exception& error)
{
    const auto* worded = dynamic_cast<const ErrorText*>(&error);
    return worded ? spellParameters(worded->text(), optionName) : error.what();
}

}  // namespace vdbmesh::cli
