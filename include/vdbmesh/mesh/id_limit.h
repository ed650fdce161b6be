/// @file id_limit.h
/// @brief How many nodes and elements a mesh may have: ids are 32-bit in memory and in every
/// format written (docs/design.md, "Counts and ids"); some formats allow fewer.
#pragma once

#include <cstdint>
#include <string>

namespace vdbmesh {

/// @brief The most nodes, and the most elements, of one mesh: 2^31 - 1, what a signed 32-bit
/// id holds (CalculiX's labels, VTK's and ParaView's readers, the Python module's arrays).
constexpr std::uint64_t kMaxMeshIds = 2147483647;

/// @brief A limit on the node and the element count, and what sets it (for messages).
struct IdLimit
{
    std::uint64_t most = kMaxMeshIds;
    std::string setBy = "vdbmesh's 32-bit ids";
};

/// @brief Throws UsageError when `nodes` or `elements` exceed `limit` (or kMaxMeshIds, if
/// that is lower): the message has the counts, the limit and what sets it.
void requireIdsWithin(std::uint64_t nodes, std::uint64_t elements, const IdLimit& limit);

}  // namespace vdbmesh
