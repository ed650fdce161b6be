#!/usr/bin/python3
"""NIfTI files as nibabel writes them, and meshes checked against nibabel's affine (an
independent reader of NIfTI geometry).

Usage:
  nibabel_nifti.py write OUT.nii SHEAR   an int16 volume (0 outside, 400 inside an uneven
      ellipsoid with a bump on one side) whose sform is a VerSe label map's (P-I-R turned 4.6
      degrees, offset -808 mm), qform_code 0, sform_code 2; SHEAR adds that multiple of the
      first voxel axis to the second (0 for none).
  nibabel_nifti.py check NIFTI MESH ISO  prints, as JSON, how far the mesh's nodes (LPS world)
      are, in voxels, from the nearest voxel >= ISO under nibabel's affine, and how many such
      voxels have no node at their centre."""
import json
import sys

import meshio
import nibabel as nib
import numpy as np

VERSE_SFORM = np.array([
    [3.57263722e-02, -2.85262847e-03, 1.99901104e+00, -77.6940231],
    [-9.96186852e-01, 7.95440376e-02, 7.16907680e-02, 218.001541],
    [-7.95951635e-02, -9.96827245e-01, 1.37264692e-07, -808.578003],
    [0, 0, 0, 1]])


def write(path, shear):
    affine = VERSE_SFORM.copy()
    affine[:3, 1] += shear * affine[:3, 0]
    x, y, z = np.meshgrid(np.arange(30), np.arange(26), np.arange(18), indexing="ij")
    inside = ((x - 12) / 9.0) ** 2 + ((y - 12) / 6.0) ** 2 + ((z - 8) / 5.0) ** 2 <= 1
    inside |= (x >= 20) & (x <= 25) & (y >= 11) & (y <= 13) & (z >= 7) & (z <= 9)
    image = nib.Nifti1Image(np.where(inside, 400, 0).astype(np.int16), affine)
    image.set_sform(affine, code=2)
    image.set_qform(None, code=0)
    image.header.set_zooms(np.linalg.norm(affine[:3, :3], axis=0))
    nib.save(image, path)


def check(nifti, mesh_path, iso):
    image = nib.load(nifti)
    values = np.asarray(image.dataobj)
    inside = np.argwhere(values >= iso)
    points = meshio.read(mesh_path).points.astype(float)
    ras = points * np.array([-1.0, -1.0, 1.0])  # ITK's world is LPS, NIfTI's RAS
    index = (np.linalg.inv(image.affine) @ np.c_[ras, np.ones(len(ras))].T).T[:, :3]
    # The nearest inside voxel of each node: among the 27 lattice points around it.
    base = np.rint(index).astype(int)
    inside_set = np.zeros(np.array(values.shape) + 2, bool)
    inside_set[tuple((inside + 1).T)] = True
    nearest = np.full(len(index), np.inf)
    for offset in np.array(np.meshgrid([-1, 0, 1], [-1, 0, 1], [-1, 0, 1])).T.reshape(-1, 3):
        candidate = base + offset
        valid = np.all((candidate >= -1) & (candidate <= np.array(values.shape)), axis=1)
        hit = np.zeros(len(index), bool)
        hit[valid] = inside_set[tuple((candidate[valid] + 1).T)]
        distance = np.linalg.norm(index - candidate, axis=1)
        nearest = np.where(hit, np.minimum(nearest, distance), nearest)
    on_centre = set(map(tuple, base[np.all(np.abs(index - base) < 1e-3, axis=1)]))
    missing = sum(1 for v in map(tuple, inside) if v not in on_centre)
    print(json.dumps({"nodes": len(points), "inside_voxels": len(inside),
                      "farthest_node": float(nearest.max()),
                      "inside_voxels_without_node": missing}))


if __name__ == "__main__":
    if sys.argv[1] == "write":
        write(sys.argv[2], float(sys.argv[3]))
    else:
        check(sys.argv[2], sys.argv[3], float(sys.argv[4]))
