#!/usr/bin/env python3
"""The picture of cvtmesh-bench scaling.

usage: scaling_plot.py scaling.json OUT.png

Wall seconds and peak memory against the number of seeds, log-log, each with
its fitted c N^k extended to 10,000,000 seeds, and the convergence issue's
targets at 1,000,000 (15 minutes, 2.5 GiB) marked.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(path, png):
    with open(path) as f:
        result = json.load(f)
    runs = result["runs"]
    n = np.array([r["seeds"] for r in runs], dtype=float)
    series = [
        ("wall_seconds", "wall seconds", np.array([r["wall_seconds"] for r in runs]), 900.0),
        ("peak_rss_mib", "peak memory (MiB)", np.array([r["peak_rss_mib"] for r in runs]), 2560.0),
    ]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    line = np.geomspace(n.min(), 1e7, 50)
    for ax, (key, label, y, target) in zip(axes, series):
        fit = result["fit"][key]
        ax.loglog(n, y, "o", label="measured")
        ax.loglog(line, fit["coefficient"] * line ** fit["exponent"], "--",
                  label="fit: N^%.2f" % fit["exponent"])
        ax.loglog([1e6], [target], "x", color="red", markersize=9, label="target at 1,000,000")
        ax.set_xlabel("seeds")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle("hierarchical method at its defaults: box, constant field, p = 4, %d threads" % result["threads"])
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: scaling_plot.py scaling.json OUT.png")
    main(sys.argv[1], sys.argv[2])
