#!/usr/bin/python3
"""Hydrostatic tank: after settling (time average over the last quarter of the run) the pressure
probed one spacing above the bottom equals the column's weight per unit width times the depth
fraction, (g M / W)(H - y)/H, within 2% (g M / W = rho0 g H to 0.5%: the Tait start is denser at
depth); the mass is constant to 1e-12, and no fluid
particle has crossed a wall (all stay inside the tank's inner box at the end).
usage: check_hydrostatic_tank.py OUT"""
import glob
import os
import sys

import h5py
import numpy as np

import caselib as cl

out = sys.argv[1]
d = cl.deck(out)
fl = [b for b in d["bodies"] if b.get("kind") == "fluid"][0]
wl = [b for b in d["bodies"] if b.get("kind") == "wall"][0]
rho0, dp = fl["material"]["density"], fl["spacing"]
g = abs(d["gravity"][1])
box = fl["geometry"][0]["box"]
H = box["max"][1] - box["min"][1]
pb = [p for p in d["probes"] if p["name"] == "bottom"][0]
yb = pb["point"][1]
p = cl.probes(out, "bottom")
m = cl.probes(out, "mass")["mass"]
# the weight of the column per unit base (width in 2D, area in 3D; the Tait start is slightly
# denser than rho0 at depth)
dim = d["dimension"]
W = np.prod([box["max"][k] - box["min"][k] for k in range(dim) if k != 1])
q = g * m[0] / W
late = p["t"] >= 0.75 * p["t"][-1]
ratio = np.mean(p["p"][late]) / (q * (H - yb) / H)
cl.check("bottom pressure / (g M / W) (H - y) / H (last quarter)", ratio, abs(ratio - 1) < 0.02,
         "1 within 2%")
print(f"info: bottom probe {np.mean(p['p'][late]):.6g} Pa at y = {yb:g} m; rho0 g H = {rho0 * g * H:.6g} Pa, "
      f"g M / W = {q:.6g} Pa")
drift = (m.max() - m.min()) / m[0]
cl.check("mass drift", drift, drift < 1e-12, "< 1e-12")
snaps = sorted(glob.glob(os.path.join(out, "snapshots", "*.h5")))
ratios = []
for fn in snaps:
    with h5py.File(fn, "r") as f:
        t = f.attrs["time"]
        x = f[f"{fl['name']}/position"][:]
        xw = f[f"{wl['name']}/position"][:]
        pw = f[f"{wl['name']}/pressure"][:]
    mid = (np.abs(xw[:, 1] - (box["min"][1] - 0.5 * dp)) < 1e-9) & \
          (np.abs(xw[:, 0] - 0.5 * (box["min"][0] + box["max"][0])) < 0.25 * (box["max"][0] - box["min"][0]))
    if t >= 0.75 * d["solver"]["end_time"] * (1 - 1e-9):
        ratios.append(np.mean(pw[mid]) / (rho0 * g * (H + 0.5 * dp)))
inside = np.all((x[:, 0] > box["min"][0]) & (x[:, 0] < box["max"][0]) & (x[:, 1] > box["min"][1]))
if dim == 3:
    inside = inside and np.all((x[:, 2] > box["min"][2]) & (x[:, 2] < box["max"][2]))
cl.check("fluid particles inside the tank at the end", float(inside), inside, "all")
rw = float(np.mean(ratios)) * rho0 * g * H / q
print(f"info: first wall layer pressure / ((g M / W)(H + dp/2)/H), mean of {len(ratios)} late "
      f"snapshots: {rw:.4f} (instantaneous values: acoustic ringing remains)")
cl.done()
