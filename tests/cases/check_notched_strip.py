#!/usr/bin/python3
"""Notched strip pulled apart: the crack starts at the notch and runs across the ligament there.
Asserts: bonds break (probe); in the first snapshot with damage every damaged particle lies
within 5 spacings of the notch tip; at the end every damaged particle lies within 8 spacings of
the notch plane and the damage spans the ligament (bottom edge to notch tip); after separation
the pulled end carries on average < 5% of the peak reaction (elastic ringing remains).
usage: check_notched_strip.py OUT"""
import glob
import os
import sys

import h5py
import numpy as np

import caselib as cl

out = sys.argv[1]
d = cl.deck(out)
b = d["bodies"][0]
dp = b["spacing"]
notch = b["geometry"][1]["box"]
xn = 0.5 * (notch["min"][0] + notch["max"][0])
yt = notch["min"][1]
bonds = cl.probes(out, "bonds")
cl.check("broken bonds at the end", bonds["broken"][-1], bonds["broken"][-1] > 0, "> 0")
snaps = sorted(glob.glob(os.path.join(out, "snapshots", "*.h5")))
first = None
for fn in snaps:
    with h5py.File(fn, "r") as f:
        X = f["strip/position"][:] - f["strip/displacement"][:]
        dmg = f["strip/damage"][:]
    if first is None and np.any(dmg > 0):
        first = (X[dmg > 0], fn)
    last = (X, dmg)
with h5py.File(snaps[-1], "r") as f:
    speed = np.linalg.norm(f["strip/velocity"][:], axis=1)
    det = f["strip/damage"][:] >= 1
print(f"info: {det.sum()} fully detached particles, fastest {speed[det].max() if det.any() else 0:.3g} m/s "
      f"(intact material: {speed[~det].max():.3g} m/s)")
Xd, fn = first
r0 = np.max(np.hypot(Xd[:, 0] - xn, Xd[:, 1] - yt)) / dp
cl.check("first damage: max distance from the notch tip [dp]", r0, r0 <= 5, "<= 5")
X, dmg = last
m = dmg > 0
spread = np.max(np.abs(X[m, 0] - xn)) / dp
cl.check("final damage: max distance from the notch plane [dp]", spread, spread <= 8, "<= 8")
ymin, ymax = X[m, 1].min(), X[m, 1].max()
cl.check("crack reaches the bottom edge: min y of damage [dp]", ymin / dp, ymin <= 1.0 * dp, "<= 1")
cl.check("crack reaches the notch tip: max y of damage [dp below tip]", (yt - ymax) / dp,
         ymax >= yt - 2 * dp, "<= 2")
r = cl.probes(out, "reaction")
rx = r["r_x"]
late = r["t"] >= 2.0 / 3.0 * r["t"][-1]
ratio = abs(np.mean(rx[late])) / np.abs(rx).max()
cl.check("mean end reaction over the last third / peak", ratio, ratio < 0.05, "< 0.05")
cl.done()
