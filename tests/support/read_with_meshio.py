#!/usr/bin/python3
"""Reads mesh files with meshio (an independent reader) and prints, as JSON, per file: cell
counts by meshio type, the points' bounding box, the volume a closed surface encloses
(divergence theorem; positive when its faces point out), and each cell block's connectivity
digest, so tests can compare files written in different formats.

Usage: read_with_meshio.py FILE..."""
import hashlib
import json
import sys

import meshio
import numpy as np


def enclosed_volume(mesh):
    volume = 0.0
    for block in mesh.cells:
        corners = {"triangle": [[0, 1, 2]], "quad": [[0, 1, 2], [0, 2, 3]]}.get(block.type, [])
        for tri in corners:
            p = mesh.points[block.data[:, tri]]
            volume += np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2])).sum() / 6.0
    return volume


def summary(path):
    mesh = meshio.read(path)
    return {
        "cells": {block.type: int(len(block.data)) for block in mesh.cells},
        "points": int(len(mesh.points)),
        "min": mesh.points.min(axis=0).tolist(),
        "max": mesh.points.max(axis=0).tolist(),
        "enclosed_volume": float(enclosed_volume(mesh)),
        "connectivity_sha1": {block.type: hashlib.sha1(np.ascontiguousarray(block.data, dtype=np.int64).tobytes()).hexdigest()
                              for block in mesh.cells},
    }


if __name__ == "__main__":
    print(json.dumps({path: summary(path) for path in sys.argv[1:]}))
