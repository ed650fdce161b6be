/// @file mesh_files.h
/// @brief Readers of the mesh files vdbmesh writes, written independently of the writers, so
/// that tests check what is on disk.
#pragma once

#include "support/mesh_invariants.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vdbmesh::test {

struct ParsedMesh
{
    CheckMesh mesh;                    ///< 0-based node ids; surfaceNode from NSET=SURFACE
    std::vector<std::string> heading;  ///< .inp *HEADING lines
    std::vector<int> surfaceNodes;     ///< 0-based, from *NSET, NSET=SURFACE
    /// Element sets listed by element id (0-based), e.g. "LABEL_22"; sets of set names are skipped.
    std::map<std::string, std::vector<int>> elementSets;
    std::size_t hexes = 0, tets = 0, pyramids = 0;
};

/// @brief Parses *HEADING, *NODE, *ELEMENT (C3D8, C3D4, C3D5; a C3D8 whose nodes 5-8 are one
/// node is read as a pyramid) and *NSET, NSET=SURFACE (with or without GENERATE).
ParsedMesh readInp(const std::string& path);

/// @brief Parses a VTK XML unstructured grid with raw appended data (UInt64 headers).
ParsedMesh readVtu(const std::string& path);

/// @brief The whole file as bytes.
std::string readBytes(const std::string& path);

}  // namespace vdbmesh::test
