/// @file hounsfield.h
/// @brief Whether a scan's values are Hounsfield units, from the values alone: what
/// `--bone-materials` needs (its density calibration is per HU) and what `vdbmesh info` tells.
#pragma once

#include <string>
#include <vector>

namespace vdbmesh {

struct HounsfieldVerdict
{
    bool hounsfield = false;
    /// One line on what decided it ("an air mode at -1000 HU", "a 0/1 mask", ...).
    std::string reason;
};

/// @brief CT in HU has air (at least 0.1% of the voxels in -1100..-900) or soft tissue (10% in
/// -150..150, a constant background at one value not counted), and its values lie in
/// -1100..4000 (0.1% may not, and a constant padding at the minimum, such as -2048 or -3024
/// outside the field of view, is not counted). Not HU: a mask of two values, 8-bit grey
/// values (integers in 0..255), a calibrated density masked to the bone (a constant 0
/// background, no air).
HounsfieldVerdict classifyHounsfield(const std::vector<float>& values);

}  // namespace vdbmesh
