#!/usr/bin/env python3
"""The pictures of cvtmesh-bench table3, table4, tables12 and quick.

usage: plots.py RESULT.json OUT_DIR

For the flat box of tables12, flatbox_energy.png (Fig. 6): the exact method's
energy against time at the target p, dots where the eq. (6) preconditioner was
refreshed, its final energy, and the hierarchical energies before and after the
junction re-optimisation as levels.

For each case of Tables III and IV:
- CASE_energy.png: energy against time for every method (Fig. 6). The methods
  that optimise in the VOI draw their history (the Levy-Liu one scaled by its
  final continuous over its own energy, as the bench compares them); ticks mark
  the iterations after which the eq. (6) preconditioner was refreshed; the
  hierarchical method, which has no global energy until it ends, is a point.
- CASE_METHOD_section.png: the final mesh cut by the horizontal plane through
  the VOI's centre, cells coloured by volume and by shape ratio (Figs. 8-11).
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
import numpy as np  # noqa: E402
import vtk  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402


def energy_plot(case, out_dir):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for label, m in case["methods"].items():
        if m["method"] == "hierarchical":
            ax.plot([m["wall_seconds"]], [m["energy_lp"]], "o", label=f"{label} (end)")
            continue
        with open(m["report"]) as f:
            report = json.load(f)
        history = report["history"]
        if not history:
            continue
        scale = m["energy_lp"] / m["energy"]
        outside = m["wall_seconds"] - history[-1]["seconds"]
        # From the first descent stage at the target p: Lloyd and lower p minimise other energies.
        rows = [h for h in history if h["stage"] == "descent" and h["p"] == report["p"]]
        t = [outside + h["seconds"] for h in rows]
        e = [scale * h["energy"] for h in rows]
        (line,) = ax.plot(t, e, label=label)
        refreshed = [(ti, ei) for ti, ei, h in zip(t, e, rows) if h.get("refreshed")]
        if refreshed:
            ax.plot(*zip(*refreshed), "|", color=line.get_color(), markersize=6)
    target = case["equal_energy"]["target_energy_lp"]
    ax.axhline(target, color="grey", linestyle=":", label="within 0.5% of the lowest")
    ax.set_xlabel("seconds")
    ax.set_ylabel(f"continuous Lp-CVT energy, p = {case['p']}")
    ax.set_yscale("log")
    ax.set_title(f"{case['case']}: energy against time")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, f"{case['case']}_energy.png"), dpi=120)
    plt.close(fig)


def section(mesh_path):
    """Polygons of the cut by z = centre, with their cells' volume and shape ratio."""
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(mesh_path)
    reader.Update()
    grid = reader.GetOutput()
    lo_hi = grid.GetBounds()
    plane = vtk.vtkPlane()
    plane.SetOrigin(0.5 * (lo_hi[0] + lo_hi[1]), 0.5 * (lo_hi[2] + lo_hi[3]), 0.5 * (lo_hi[4] + lo_hi[5]))
    plane.SetNormal(0, 0, 1)
    cutter = vtk.vtkCutter()
    cutter.SetCutFunction(plane)
    cutter.SetInputData(grid)
    cutter.Update()
    cut = cutter.GetOutput()
    points = vtk_to_numpy(cut.GetPoints().GetData())
    polygons = []
    ids = vtk.vtkIdList()
    for c in range(cut.GetNumberOfCells()):
        cut.GetCellPoints(c, ids)
        polygons.append(points[[ids.GetId(k) for k in range(ids.GetNumberOfIds())], :2])
    data = cut.GetCellData()
    volume = vtk_to_numpy(data.GetArray("volume"))
    shape = vtk_to_numpy(data.GetArray("shape_ratio"))
    return polygons, volume, shape, lo_hi


def section_plot(case, label, m, out_dir):
    polygons, volume, shape, b = section(m["mesh"])
    fig, axes = plt.subplots(1, 2, figsize=(11, 5))
    for ax, values, name in ((axes[0], volume, "cell volume"), (axes[1], shape, "shape ratio")):
        pc = PolyCollection(polygons, array=values, cmap="viridis", edgecolors="k", linewidths=0.1)
        ax.add_collection(pc)
        ax.set_xlim(b[0], b[1])
        ax.set_ylim(b[2], b[3])
        ax.set_aspect("equal")
        ax.set_title(f"{case['case']}, {label}: {name}")
        fig.colorbar(pc, ax=ax, shrink=0.8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, f"{case['case']}_{label}_section.png"), dpi=120)
    plt.close(fig)


def flatbox_plot(flat, out_dir):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    history = flat["exact_history"]
    t = [h["seconds"] for h in history]
    e = [h["energy"] for h in history]
    ax.plot(t, e, color="tab:blue", label="exact")
    refreshed = [(ti, ei) for ti, ei, h in zip(t, e, history) if h["refreshed"]]
    if refreshed:
        ax.plot(*zip(*refreshed), ".", color="tab:red", markersize=4, label="preconditioner refreshed")
    ax.axhline(flat["exact"]["energy"], color="tab:orange", label="exact, final")
    ax.axhline(flat["hierarchical_after"]["energy"], color="tab:green", label="hierarchical, after")
    ax.axhline(flat["hierarchical_before"]["energy"], color="tab:purple", linestyle="--", label="hierarchical, before")
    ax.set_xlabel("seconds since the exact solve started")
    ax.set_ylabel(f"Lp-CVT energy, p = {flat['p']}")
    ax.set_yscale("log")
    ax.set_title(f"flat box, N = {flat['seeds']}: energies (Fig. 6)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "flatbox_energy.png"), dpi=120)
    plt.close(fig)


def main():
    result_path, out_dir = sys.argv[1], sys.argv[2]
    with open(result_path) as f:
        result = json.load(f)
    flat = result.get("tables12") or (result if result.get("benchmark") == "tables12" else None)
    if flat:
        flatbox_plot(flat, out_dir)
    tables = [result[k] for k in ("table3", "table4") if k in result] or ([result] if "cases" in result else [])
    for table in tables:
        for case in table["cases"]:
            energy_plot(case, out_dir)
            for label, m in case["methods"].items():
                section_plot(case, label, m, out_dir)


if __name__ == "__main__":
    main()
