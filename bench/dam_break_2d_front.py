#!/usr/bin/python3
"""2D dam break surge front, sphfsi and PySPH side by side against Martin & Moyce (1952), with one
front definition for both codes: Z = (largest fluid x + dx/2 - x_s) / a, where x_s is the wall
surface as the particles see it (the first wall particle layer + dx/2) and a = Z's unit, the
initial column width measured the same way (so Z(0) = 1); T = n t sqrt(g / a), n^2 = 2.
PySPH: its output files (pysph.solver.utils.load); sphfsi: the run's front probe and deck.
usage: dam_break_2d_front.py --pysph DIR[:label] ... --sphfsi OUT[:label] ... [--png FILE] [--csv DIR]"""
import argparse
import glob
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "cases"))
import caselib as cl  # noqa: E402

G, N = 9.81, np.sqrt(2.0)
ZQ = [1.5, 2.0, 2.5, 3.0]


def pysph_front(d):
    from pysph.solver.utils import load
    files = sorted(glob.glob(os.path.join(d, "*_[0-9]*.hdf5")) + glob.glob(os.path.join(d, "*_[0-9]*.npz")),
                   key=lambda f: int(f.rsplit("_", 1)[1].split(".")[0]))
    t, xm = [], []
    xs = dx = None
    for f in files:
        data = load(f)
        fl = data["arrays"]["fluid"]
        if xs is None:
            b = data["arrays"]["boundary"]
            dx = float(np.median(np.diff(np.unique(np.round(fl.x, 9)))))
            # the innermost layer of the left wall: boundary particles beside the column
            side = (b.y > 0.5) & (b.y < 1.5) & (b.x < 0.5)
            xs = float(b.x[side].max()) + 0.5 * dx
        t.append(float(data["solver_data"]["t"]))
        xm.append(float(fl.x.max()))
    t, xf = np.array(t), np.array(xm) + 0.5 * dx
    return t, xf, xs, dx


def sphfsi_front(out):
    d = cl.deck(out)
    fl = [b for b in d["bodies"] if b.get("kind") == "fluid"][0]
    dx = fl["spacing"]
    p = cl.probes(out, "front")
    # sphfsi's wall lattice is built so that the surface is the fluid box's face (x = min x)
    return p["t"], p["front"] + 0.5 * dx, fl["geometry"][0]["box"]["min"][0], dx


ap = argparse.ArgumentParser()
ap.add_argument("--pysph", action="append", default=[])
ap.add_argument("--sphfsi", action="append", default=[])
ap.add_argument("--png")
ap.add_argument("--csv", help="write T,Z per run into this folder")
a = ap.parse_args()
ref = os.path.join(HERE, "..", "cases", "dam_break_2d", "reference")
mm = np.loadtxt(os.path.join(ref, "pysph_martin_moyce_1952_n2_a2.25in.csv"), delimiter=",", skiprows=1)
mm1 = np.loadtxt(os.path.join(ref, "pysph_martin_moyce_1952_n2_a1.125in.csv"), delimiter=",", skiprows=1)
runs = []
for kind, items in (("pysph", a.pysph), ("sphfsi", a.sphfsi)):
    for it in items:
        path, _, label = it.partition(":")
        t, xf, xs, dx = (pysph_front if kind == "pysph" else sphfsi_front)(path)
        A = xf[0] - xs
        T, Z = N * t * np.sqrt(G / A), (xf - xs) / A
        runs.append((label or f"{kind} {path}", T, Z))
        print(f"{label or path}: dx = {dx:g}, wall surface x = {xs:g}, a = {A:g} m, {len(t)} samples to T = {T[-1]:.2f}")
        if a.csv:
            os.makedirs(a.csv, exist_ok=True)
            np.savetxt(os.path.join(a.csv, (label or kind).replace(" ", "_").replace(",", "") + ".csv"),
                       np.stack([T, Z], 1), delimiter=",", header="T,Z", comments="", fmt="%.6g")
print("| Z | T Martin & Moyce | " + " | ".join(r[0] for r in runs) + " |")
print("|---|---|" + "---|" * len(runs))
for zq in ZQ:
    tm = np.interp(zq, mm[:, 1], mm[:, 0])
    cells = []
    for _, T, Z in runs:
        k = np.nonzero(Z >= zq)[0]
        ts = np.interp(zq, Z[: k[0] + 1], T[: k[0] + 1]) if len(k) else float("nan")
        cells.append(f"{ts:.3f} ({100 * (ts / tm - 1):+.1f}%)")
    print(f"| {zq} | {tm:.3f} | " + " | ".join(cells) + " |")
if a.png:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.4))
    for k, (label, T, Z) in enumerate(runs):
        ax.plot(T, Z, lw=1.3, label=label)
    ax.plot(mm[:, 0], mm[:, 1], "ks", label="Martin & Moyce 1952, a = 2.25 in")
    ax.plot(mm1[:, 0], mm1[:, 1], "k^", mfc="none", label="Martin & Moyce 1952, a = 1.125 in")
    ax.plot([0, 1.5], [1, 4], "k:", lw=1, label="Ritter bound dZ/dT = 2")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(1, 4.2)
    ax.set_xlabel("T = n t sqrt(g/a)")
    ax.set_ylabel("Z = (front - wall surface) / a")
    ax.set_title("2D dam break, n^2 = 2: surge front, sphfsi and PySPH (front = max x + dx/2)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)
