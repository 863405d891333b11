#!/usr/bin/python3
"""Plot columns of a sphfsi probe CSV against time, optionally with reference curves.

usage: plot_probe.py PROBE.csv --columns u_x [u_y ...] --out FIG.png
       [--ref FILE.csv[:label] ...] [--scale S] [--ylabel ...] [--title ...]
Reference files are two-column CSV (t, value), '#' comments allowed.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import probe  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("--columns", nargs="+", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--ref", nargs="*", default=[])
    ap.add_argument("--scale", type=float, default=1.0)
    ap.add_argument("--ylabel", default="")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    d = probe.read(a.csv)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for c in a.columns:
        ax.plot(d["t"], a.scale * d[c], label=f"sphfsi {c}")
    for r in a.ref:
        path, _, label = r.partition(":")
        ref = np.loadtxt(path, delimiter=",", comments="#", ndmin=2)
        ax.plot(ref[:, 0], ref[:, 1], "k--", label=label or os.path.basename(path))
    ax.set_xlabel("t [s]")
    ax.set_ylabel(a.ylabel)
    ax.set_title(a.title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)


if __name__ == "__main__":
    main()
