#!/usr/bin/python3
"""Reads a .vdb of `vdbmesh mesh --grids` with OpenVDB's Python binding and prints, as JSON,
what the grids hold next to what it recomputes from the "scan" grid on its own (numpy): the
inside voxels and each cell's marching-cubes case.

Usage: read_vdb_grids.py FILE.vdb ISO"""
import collections
import json
import sys

import numpy as np
import pyopenvdb as vdb


def main(path, iso):
    names = [g.name for g in vdb.readAllGridMetadata(path)]
    scan = vdb.read(path, "scan")
    inside = vdb.read(path, "inside")
    cases = vdb.read(path, "cell_case")
    histogram = collections.Counter()
    for item in cases.citerOnValues():
        histogram[int(item.value)] += item.count
    # The scan densely, one voxel of background around it so boundary cells see outside corners.
    lo, hi = scan.evalActiveVoxelBoundingBox()
    lo = tuple(v - 1 for v in lo)
    shape = tuple(h - l + 2 for l, h in zip(lo, hi))
    values = np.full(shape, scan.background, dtype=np.float32)
    scan.copyToArray(values, ijk=lo)
    corner = values >= iso
    case = np.zeros(tuple(s - 1 for s in shape), dtype=np.int32)
    for k in range(8):
        dx, dy, dz = k & 1, (k >> 1) & 1, (k >> 2) & 1
        case |= corner[dx:dx + shape[0] - 1, dy:dy + shape[1] - 1, dz:dz + shape[2] - 1].astype(np.int32) << k
    print(json.dumps({
        "grids": names,
        "voxel_size": list(scan.transform.voxelSize()),
        "inside_active": int(inside.activeVoxelCount()),
        "inside_recomputed": int(corner.sum()),
        "full_cells": histogram[255],
        "cut_cells": sum(n for c, n in histogram.items() if c != 255),
        "full_recomputed": int((case == 255).sum()),
        "cut_recomputed": int(((case != 0) & (case != 255)).sum()),
    }))


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]))
