#!/usr/bin/python3
"""2D dam break (n^2 = 2): surge front Z = z/a against T = n t sqrt(g/a).
Asserts what holds: mass constant to 1e-12; the front never outruns the shallow-water (Ritter)
bound dZ/dT <= 2 (averaged over 0.25 in T); the front reaches the far wall (Z >= 3.9 by the
end); no fluid particle reaches the first wall layer (penetration behind the wall surface
< dp/2, reported); the arrival times at Z = 1.5, 2, 2.5, 3 within --band (default 5 %) of
Koshizuka & Oka's MPS computation of the same collapse (incompressible, instantaneous release).
Reports (does not assert) the deviation from the experiments, Martin & Moyce (a = 2.25 in) and
Koshizuka & Oka: the computed fronts (sphfsi, MPS, PySPH) all run ahead of them (see
cases/README.md, where the missed 5 % band against Martin & Moyce is recorded).
usage: check_dam_break_2d.py OUT [--png FILE] [--band FRACTION]"""
import argparse
import glob
import os

import h5py
import numpy as np

import caselib as cl

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--png")
ap.add_argument("--band", type=float, default=0.05)
a = ap.parse_args()
d = cl.deck(a.out)
fl = [b for b in d["bodies"] if b.get("kind") == "fluid"][0]
box = fl["geometry"][0]["box"]
A = box["max"][0] - box["min"][0]
n = np.sqrt((box["max"][1] - box["min"][1]) / A)
g = abs(d["gravity"][1])
dp = fl["spacing"]
f = cl.probes(a.out, "front")
T = n * f["t"] * np.sqrt(g / A)
Z = (f["front"] + 0.5 * dp - box["min"][0]) / A
m = cl.probes(a.out, "mass")["mass"]
cl.check("mass drift", (m.max() - m.min()) / m[0], (m.max() - m.min()) / m[0] < 1e-12, "< 1e-12")
Tg = np.arange(0.25, T[-1], 0.25)
speed = np.diff(np.interp(Tg, T, Z)) / 0.25
cl.check("max front speed dZ/dT (Ritter bound 2)", speed.max(), speed.max() <= 2.0, "<= 2")
cl.check("final front Z", Z[-1], Z[-1] >= 3.9, ">= 3.9")
last = sorted(glob.glob(os.path.join(a.out, "snapshots", "*.h5")))[-1]
with h5py.File(last, "r") as h:
    x = h[f"{fl['name']}/position"][:]
# the wall surface is x = 0, y = 0, x = 4a; its first particle layer lies dp/2 behind it
pen = max(-x[:, 0].min(), -x[:, 1].min(), x[:, 0].max() - 4 * A, 0.0) / dp
cl.check("deepest penetration behind a wall surface [dp]", pen, pen < 0.5,
         "< 0.5: no particle reaches the first wall layer")
ref = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "dam_break_2d", "reference")
mm = np.loadtxt(os.path.join(ref, "pysph_martin_moyce_1952_n2_a2.25in.csv"),
                delimiter=",", skiprows=1)
mps = np.loadtxt(os.path.join(ref, "pysph_koshizuka_oka_1996_mps.csv"), delimiter=",", skiprows=1)
worst = 0.0
for Zq in [1.5, 2.0, 2.5, 3.0]:
    ts, tm = np.interp(Zq, Z, T), np.interp(Zq, mm[:, 1], mm[:, 0])
    tc = np.interp(Zq, mps[:, 1], mps[:, 0])
    worst = max(worst, abs(ts / tc - 1))
    print(f"info: Z = {Zq}: T_sphfsi = {ts:.3f}, T_MPS = {tc:.3f} ({100 * (ts / tc - 1):+.1f}%), "
          f"T_Martin-Moyce = {tm:.3f} ({100 * (ts / tm - 1):+.1f}%)")
cl.check("largest |T / T_MPS - 1| at Z = 1.5 .. 3 (Koshizuka & Oka's MPS)", worst, worst <= a.band,
         f"<= {a.band:g}")
if a.png:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.plot(T, Z, label=f"sphfsi WCSPH, dp = a/{A / dp:.0f}")
    ax.plot(mm[:, 0], mm[:, 1], "ks", label="Martin & Moyce 1952, a = 2.25 in")
    mm1 = np.loadtxt(os.path.join(ref, "pysph_martin_moyce_1952_n2_a1.125in.csv"),
                     delimiter=",", skiprows=1)
    ax.plot(mm1[:, 0], mm1[:, 1], "k^", mfc="none", label="Martin & Moyce 1952, a = 1.125 in")
    kop = os.path.join(ref, "pysph_koshizuka_oka_1996_exp.csv")
    if os.path.exists(kop):
        k = np.loadtxt(kop, delimiter=",", skiprows=1)
        ax.plot(k[:, 0], k[:, 1], "rx", label="Koshizuka & Oka 1996, experiment (PySPH table)")
    ax.plot(mps[:, 0], mps[:, 1], "g--", lw=1.2, label="Koshizuka & Oka 1996, MPS computation")
    ax.plot([0, 1.5], [1, 4], "k:", lw=1, label="Ritter bound dZ/dT = 2")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(1, 4.2)
    ax.set_xlabel("T = n t sqrt(g/a)")
    ax.set_ylabel("Z = z / a")
    ax.set_title("2D dam break, n^2 = 2: surge front")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)
cl.done()
