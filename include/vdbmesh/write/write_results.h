/// @file write_results.h
/// @brief Solver results as a VTK XML unstructured grid: the deck's mesh with the .frd's
/// nodal fields (U, S as a symmetric tensor, von Mises, RF), for ParaView or 3D Slicer.
#pragma once

#include "vdbmesh/readback/ccx_results.h"
#include "vdbmesh/readback/inp_deck.h"

#include <map>
#include <string>

namespace vdbmesh {

/// @brief Von Mises stress of xx, yy, zz, xy, yz, zx.
double vonMises(const double* s);

/// @brief Writes `deck`'s nodes and elements (a C3D8 or C3D20 collapsed onto one apex as a
/// pyramid) with the nodal `fields` to `path`, whole or not at all.
/// @throw OutputError naming the file.
void writeResultsVtu(
    const std::string& path, const InpDeck& deck, const std::map<std::string, FrdField>& fields);

}  // namespace vdbmesh
