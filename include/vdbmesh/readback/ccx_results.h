/// @file ccx_results.h
/// @brief Reads what CalculiX writes: the .dat printout (*NODE PRINT reaction forces,
/// *EL PRINT integration-point stresses) and the nodal results of the ASCII .frd file
/// (displacements, extrapolated stresses, forces). Only the last time step is kept.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vdbmesh {

/// @brief Per-node vectors of one *NODE PRINT block (e.g. RF for set SUPERIOR).
struct CcxNodeVectors
{
    std::vector<std::uint64_t> nodes;
    std::vector<double> values;  ///< 3 per node
};

/// @brief Integration-point stresses of one *EL PRINT block: xx, yy, zz, xy, xz, yz.
struct CcxPointStresses
{
    std::vector<std::uint64_t> elements;
    std::vector<int> points;
    std::vector<double> values;  ///< 6 per point
};

struct CcxDat
{
    std::map<std::string, CcxNodeVectors> forces;      ///< by upper-case set name
    std::map<std::string, CcxPointStresses> stresses;  ///< by upper-case set name
};

/// @throw InputError naming the file when it is missing or a value line is malformed.
CcxDat readCcxDat(const std::string& path);

/// @brief One nodal field of the .frd (DISP: 3 components, STRESS: xx, yy, zz, xy, yz, zx,
/// FORC: 3), with the node ids it is given at.
struct FrdField
{
    std::string name;
    int components = 0;
    std::vector<std::string> componentNames;
    std::vector<std::uint64_t> nodes;
    std::vector<double> values;  ///< `components` per node
};

/// @brief The last step's nodal fields, by name.
/// @throw InputError naming the file when it is missing, binary or malformed.
std::map<std::string, FrdField> readFrdNodalResults(const std::string& path);

}  // namespace vdbmesh
