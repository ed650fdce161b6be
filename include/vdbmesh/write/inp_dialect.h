/// @file inp_dialect.h
/// @brief The two readers of an .inp file: ABAQUS and CalculiX differ in the pyramid.
#pragma once

#include <cstdint>
#include <string>

namespace vdbmesh {

enum class InpDialect : std::uint8_t {
    ABAQUS,    ///< pyramids as C3D5
    CALCULIX,  ///< pyramids as collapsed C3D8 (nodes 5-8 at the apex): CalculiX has no C3D5
};

/// @brief "abaqus" / "calculix".
/// @throw UsageError for another name.
InpDialect parseInpDialect(const std::string& name);
const char* inpDialectName(InpDialect dialect);

}  // namespace vdbmesh
