#!/usr/bin/python3
"""Renders the boundary of fe-run results (.vtu) coloured by von Mises stress, side by side,
for docs/fe-validation.md. Needs Debian's python3-matplotlib and python3-meshio (documentation
only; vdbmesh never needs Python).

    scripts/render_von_mises.py OUT.png LABEL=RESULTS.vtu [LABEL=RESULTS.vtu ...] [--max MPA]
"""
import sys
from collections import Counter

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

# Corner faces of each cell type (quadratic cells by their corners), outward for VTK's order.
FACES = {
    "tetra": [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)],
    "tetra10": [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)],
    "hexahedron": [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)],
    "hexahedron20": [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)],
    "pyramid": [(0, 3, 2, 1), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)],
    "pyramid13": [(0, 3, 2, 1), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)],
}


def boundary(mesh):
    """Faces used by exactly one cell, as tuples of node indices."""
    count, faces = Counter(), {}
    for block in mesh.cells:
        for cell in block.data:
            for f in FACES[block.type]:
                nodes = tuple(int(cell[i]) for i in f)
                key = tuple(sorted(set(nodes)))
                count[key] += 1
                faces[key] = nodes
    return [faces[k] for k, n in count.items() if n == 1]


def main():
    args = sys.argv[1:]
    top = None
    if "--max" in args:
        i = args.index("--max")
        top = float(args[i + 1])
        del args[i : i + 2]
    out, panels = args[0], [a.split("=", 1) for a in args[1:]]
    meshes = [(label, meshio.read(path)) for label, path in panels]
    if top is None:
        top = max(np.percentile(m.point_data["von_mises"], 98) for _, m in meshes)
    fig = plt.figure(figsize=(5 * len(meshes), 4.5), dpi=110)
    for k, (label, mesh) in enumerate(meshes):
        ax = fig.add_subplot(1, len(meshes), k + 1, projection="3d")
        p, vm = mesh.points, mesh.point_data["von_mises"]
        faces = boundary(mesh)
        polys = [p[list(f)] for f in faces]
        colour = np.array([vm[list(f)].mean() for f in faces])
        coll = Poly3DCollection(polys, cmap="jet", edgecolor="none")
        coll.set_array(np.clip(colour, 0, top))
        coll.set_clim(0, top)
        ax.add_collection3d(coll)
        lo, hi = p.min(axis=0), p.max(axis=0)
        c, r = (lo + hi) / 2, (hi - lo).max() / 2
        ax.set_xlim(c[0] - r, c[0] + r)
        ax.set_ylim(c[1] - r, c[1] + r)
        ax.set_zlim(c[2] - r, c[2] + r)
        ax.view_init(elev=15, azim=-60)
        ax.set_box_aspect((1, 1, 1), zoom=1.6)
        ax.set_axis_off()
        ax.set_title(f"{label}\n{sum(len(b.data) for b in mesh.cells)} elements")
    fig.colorbar(coll, ax=fig.axes, shrink=0.6, label="von Mises stress (MPa)")
    fig.savefig(out, bbox_inches="tight")


if __name__ == "__main__":
    main()
