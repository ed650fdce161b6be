/// @file inside_rule.h
/// @brief The one classification rule (docs/design.md §2): a corner is inside when value >= iso.
#pragma once

namespace vdbmesh {

/// @brief CT bone is bright: inside when the value reaches the isovalue (ties are inside).
inline bool
isInside(float value, double iso)
{
    return double(value) >= iso;
}

}  // namespace vdbmesh
