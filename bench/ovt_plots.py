#!/usr/bin/env python3
"""The pictures of cvtmesh-bench ovt.

usage: ovt_plots.py OVT.json OUT_DIR

- ovt_fig4.png: the approximation error ||f - f_d||_L1 against N for g1, g2,
  g3, log-log, with the N^(-2/3) slope of eq. (21) for reference (Fig. 4).
- ovt_fig10.png: the median interior shape ratio against the aspect a of
  f = a^2 x^2 + y^2 + z^2, with the line ratio = a (Fig. 10).
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    result = json.load(open(sys.argv[1]))
    out_dir = sys.argv[2]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for name, rate in result["fig4"].items():
        n = [r["seeds"] for r in rate["runs"]]
        e = [r["error_L1"] for r in rate["runs"]]
        ax.loglog(n, e, "o-", label="%s (slope %.3f)" % (name, rate["slope"]))
        ax.loglog(n, [e[0] * (x / n[0]) ** (-2.0 / 3.0) for x in n], "k:", lw=0.8)
    ax.set_xlabel("N")
    ax.set_ylabel("||f - f_d||_L1")
    ax.set_title("OVT approximation error (dotted: N^(-2/3))")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "ovt_fig4.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(5, 4.5))
    a = [r["a"] for r in result["fig10"]]
    m = [r["median_interior_shape_ratio"] for r in result["fig10"]]
    ax.plot(a, a, "k:", label="ratio = a")
    ax.plot(a, m, "o-", label="median interior cell")
    ax.set_xlabel("a in f = a^2 x^2 + y^2 + z^2")
    ax.set_ylabel("shape ratio")
    ax.set_title("OVT cell anisotropy in the unit ball")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "ovt_fig10.png"), dpi=120)


if __name__ == "__main__":
    main()
