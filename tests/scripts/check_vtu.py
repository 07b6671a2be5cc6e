#!/usr/bin/env python3
"""Reads a cvtmesh VTU with VTK itself and checks it: no VTK warnings or
errors, the expected cell count, polyhedral cells whose volumes sum to the
expected volume (from the face stream VTK parsed, and by VTK's own
vtkCellSizeFilter, which must agree with the mesh's `volume` array), and the
documented cell arrays.

usage: check_vtu.py mesh.vtu [--cells N] [--volume V] [--arrays a,b,c]
"""
import argparse
import sys

import numpy as np
import vtk
from vtk.util import numpy_support


class ErrorObserver:
    def __init__(self):
        self.messages = []

    def __call__(self, obj, event):
        self.messages.append(event)


def check_cell_sizes(grid, volume, problems):
    """vtkCellSizeFilter's volumes: positive, summing to volume, equal to the mesh's `volume` array."""
    sizes = vtk.vtkCellSizeFilter()
    sizes.SetInputData(grid)
    sizes.ComputeVertexCountOff()
    sizes.ComputeLengthOff()
    sizes.ComputeAreaOff()
    sizes.ComputeVolumeOn()
    sizes.Update()
    vtk_volume = numpy_support.vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Volume"))
    if (vtk_volume <= 0).any():
        problems.append(f"vtkCellSizeFilter gives {(vtk_volume <= 0).sum()} cells a non-positive volume")
    # VTK's polyhedron volume is an approximation where a cell has two vertices
    # very close together (1.3e-5 apart in a cell of size 0.15 moved its volume
    # by 1e-6 relative; an edge of 2.5e-6 in a cell of 0.0036 by 2e-6, and the
    # sum over 300 cells by 1.4e-8), while the face stream's exact sum, checked
    # to 1e-8 below, matches the mesh's: its sum gets the per-cell tolerance.
    if volume is not None and abs(vtk_volume.sum() - volume) > 1e-5 * volume:
        problems.append(f"vtkCellSizeFilter volumes sum to {vtk_volume.sum()!r}, expected {volume!r}")
    ours = cd_volume(grid)
    if ours is not None:
        diff = (np.abs(ours - vtk_volume) / ours).max()
        if diff > 1e-5:
            problems.append(f"vtkCellSizeFilter and the mesh's volume array differ by up to {diff!r} relative")


def cd_volume(grid):
    """The mesh's own `volume` cell array, or None."""
    arr = grid.GetCellData().GetArray("volume")
    return None if arr is None else numpy_support.vtk_to_numpy(arr)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("path")
    ap.add_argument("--cells", type=int)
    ap.add_argument("--volume", type=float)
    ap.add_argument("--arrays", default="")
    ap.add_argument("--convex", action="store_true",
                    help="also require every cell to be convex (a convex VOI gives convex cells)")
    a = ap.parse_args()

    out = vtk.vtkStringOutputWindow()
    vtk.vtkOutputWindow.SetInstance(out)
    reader = vtk.vtkXMLUnstructuredGridReader()
    obs = ErrorObserver()
    reader.AddObserver("ErrorEvent", obs)
    reader.AddObserver("WarningEvent", obs)
    reader.SetFileName(a.path)
    reader.Update()
    grid = reader.GetOutput()
    problems = []
    if obs.messages or out.GetOutput().strip():
        problems.append("VTK reported: " + out.GetOutput().strip()[:500])
    n = grid.GetNumberOfCells()
    if a.cells is not None and n != a.cells:
        problems.append(f"{n} cells, expected {a.cells}")
    for c in range(n):
        if grid.GetCellType(c) != vtk.VTK_POLYHEDRON:
            problems.append(f"cell {c} is not a polyhedron")
            break
    # Volumes from the face stream as VTK parsed it (divergence theorem): each
    # cell's faces must be oriented outwards for its volume to be positive.
    pts = numpy_support.vtk_to_numpy(grid.GetPoints().GetData())
    stream = numpy_support.vtk_to_numpy(grid.GetFaces())
    where = numpy_support.vtk_to_numpy(grid.GetFaceLocations())
    total = 0.0
    ours = cd_volume(grid)
    for c in range(n):
        k = where[c]
        nfaces = stream[k]
        k += 1
        vol = 0.0
        loops = []
        for _ in range(nfaces):
            m = stream[k]
            loop = pts[stream[k + 1:k + 1 + m]]
            loops.append(loop)
            k += 1 + m
        # Relative to one of the cell's points: from the origin, the terms of a
        # small cell far from it cancel (1e-10 relative at a million cells of
        # the unit cube), and the sum would fail the comparison below.
        base = loops[0][0] if loops else np.zeros(3)
        for loop in loops:
            q = loop - base
            for j in range(1, len(q) - 1):
                vol += np.dot(q[0], np.cross(q[j], q[j + 1])) / 6.0
        if a.convex:
            # No vertex of the cell beyond any of its face planes (outward normals).
            allp = np.concatenate(loops)
            size = np.ptp(allp, axis=0).max()
            for loop in loops:
                normal = sum(np.cross(loop[j], loop[(j + 1) % len(loop)]) for j in range(len(loop)))
                normal /= np.linalg.norm(normal)
                if ((allp - loop[0]) @ normal).max() > 1e-9 * size:
                    problems.append(f"cell {c} is not convex, or a face is oriented inwards")
                    break
        if vol <= 0:
            problems.append(f"cell {c} has volume {vol} (faces not oriented outwards)")
            break
        if ours is not None and abs(vol - ours[c]) > 1e-10 * ours[c]:
            problems.append(f"cell {c}: volume {vol!r} from its faces, {ours[c]!r} in the volume array")
            break
        total += vol
    if a.volume is not None and abs(total - a.volume) > 1e-8 * a.volume:
        problems.append(f"VTK volumes sum to {total!r}, expected {a.volume!r}")
    # VTK's own measure of each polyhedron (Verdict module). Only for convex
    # cells: VTK 9.1 gets the volume of a cell wrapped around a concave
    # boundary wrong (0.17% too much on the torus, where the face stream gives
    # the exact sum).
    if a.convex:
        check_cell_sizes(grid, a.volume, problems)

    cd = grid.GetCellData()
    for name in filter(None, a.arrays.split(",")):
        arr = cd.GetArray(name)
        if arr is None or arr.GetNumberOfTuples() != n:
            problems.append(f"cell array {name} missing or of the wrong size")
    if out.GetOutput().strip() and not any(p.startswith("VTK reported") for p in problems):
        problems.append("VTK reported: " + out.GetOutput().strip()[:500])
    if problems:
        print("\n".join(problems))
        return 1
    print(f"ok: {n} polyhedra, volume {total:.17g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
