/// @file vdb_trees.h
/// @brief OpenVDB with the grid and tree classes this project uses most compiled once, in
/// src/util/vdb_trees/, instead of in every file that names them: OpenVDB 10 instantiates its
/// tools for the standard trees in libopenvdb but not the Tree and Grid classes themselves,
/// whose virtual functions (and the TBB passes behind them) every translation unit otherwise
/// compiles again: mesh_voxels.cpp took 43 s to compile with GCC -O2, 13 s with these
/// (docs/testing.md). BoolTree, used in two files, is left to them: compiling all of its
/// members once costs more than it saves. Include this instead of <openvdb/openvdb.h>.
#pragma once

#include <openvdb/openvdb.h>

#define VDBMESH_VDB_TREE_CLASSES(prefix, TreeT)                                                    \
    prefix template class openvdb::tree::Tree<openvdb::TreeT::RootNodeType>;                       \
    prefix template class openvdb::Grid<openvdb::TreeT>;

VDBMESH_VDB_TREE_CLASSES(extern, FloatTree)
VDBMESH_VDB_TREE_CLASSES(extern, MaskTree)
VDBMESH_VDB_TREE_CLASSES(extern, UInt32Tree)
