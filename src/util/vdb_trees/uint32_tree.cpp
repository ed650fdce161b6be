// UInt32Tree and UInt32Grid, compiled once (vdb_trees.h says why); one file per tree so that
// they compile side by side.
#include "vdbmesh/util/vdb_trees.h"

VDBMESH_VDB_TREE_CLASSES(, UInt32Tree)
