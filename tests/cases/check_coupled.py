#!/usr/bin/python3
"""Fluid-structure coupling cases (BENCHMARKS.md 5 and 6). Every case also checks, from the
coupling probe, that no fluid particle came within --min-gap solid spacings of an interior solid
particle (one not on the body's surface layer) over the whole run: none got inside the body
beyond its surface layer (a particle between the first and second layers is within about
0.7 dp of the second); and the fluid mass is constant to 1e-12.
--case plate  hydrostatic water column on a clamped elastic plate: the mean mid-span deflection
              over the second half of the run against w = q L^4 / (384 D), q = g (rho_f H +
              rho_s t), D = E t^3 / (12 (1 - nu^2)) (plane strain), within --band; the mean fluid
              force on the plate within 2 % of the column's weight (the side walls carry the rest)
--case gate   dam break through an elastic gate: the free end's peak u_x within --band of the
              experiment's 0.0464 m, and its time within 15 % of the published numerical curves'
              peak time (0.115-0.120 s; the experiment's 0.16 s is reported, not asserted)
usage: check_coupled.py OUT --case plate|gate [--band 0.05] [--min-gap 0.75]"""
import argparse
import os
import sys

import numpy as np

import caselib as cl

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--case", choices=["plate", "gate"], required=True)
ap.add_argument("--band", type=float, default=0.05)
ap.add_argument("--min-gap", type=float, default=0.75)
a = ap.parse_args()
d = cl.deck(a.out)
g = abs(d["gravity"][1])
fl = [b for b in d["bodies"] if b.get("kind") == "fluid"][0]
so = [b for b in d["bodies"] if b.get("kind", "tlsph_solid") == "tlsph_solid"][0]
cp = cl.probes(a.out, "coupling")
gap = cp["min_gap_inner"][1:]
gap = gap[gap >= 0]
cl.check("closest fluid particle to an interior solid particle over the run [solid dp]",
         float(gap.min()), gap.min() >= a.min_gap, f">= {a.min_gap}")
g0 = cp["min_gap"][1:]
print(f"info: closest fluid particle to any solid particle {g0[g0 >= 0].min():.3f} solid dp "
      f"(surface layer; Adami walls let free-surface particles sit inside the half spacing)")
m = cl.probes(a.out, "mass")["mass"]
cl.check("fluid mass drift", (m.max() - m.min()) / m[0], (m.max() - m.min()) / m[0] < 1e-12,
         "< 1e-12")
print(f"info: solid substeps per fluid step {int(cp['substeps'][1:].min())} .. "
      f"{int(cp['substeps'][1:].max())}")

if a.case == "plate":
    mat = so["material"]
    E, nu, rho_s = mat["young"], mat["poisson"], mat["density"]
    box = so["geometry"][0]["box"]
    t = box["max"][1] - box["min"][1]
    fbox = fl["geometry"][0]["box"]
    L = fbox["max"][0] - fbox["min"][0]
    H = fbox["max"][1] - fbox["min"][1]
    rho_f = fl["material"]["density"]
    D = E * t ** 3 / (12 * (1 - nu * nu))
    q = g * (rho_f * H + rho_s * t)
    w = q * L ** 4 / (384 * D)
    mid = cl.probes(a.out, "mid")
    late = mid["t"] >= 0.5 * mid["t"][-1]
    wm = -np.mean(mid["u_y"][late])
    cl.check("mean mid-span deflection / (q L^4 / 384 D) (second half)", wm / w,
             abs(wm / w - 1) <= a.band, f"1 within {a.band:g}")
    print(f"info: mean deflection {wm:.5g} m, analytic {w:.5g} m; range over the second half "
          f"{-mid['u_y'][late].max():.4g} .. {-mid['u_y'][late].min():.4g} m")
    fy = -np.mean(cp["f_y"][late])
    W = g * m[0]
    cl.check("mean fluid force on the plate / fluid weight (second half)", fy / W,
             abs(fy / W - 1) <= 0.02, "1 within 2%")
else:
    tip = cl.probes(a.out, "tip")
    i = int(np.argmax(tip["u_x"]))
    ux, tx = tip["u_x"][i], tip["t"][i]
    j = int(np.argmax(tip["u_y"]))
    cl.check("peak free-end u_x / experiment 0.0464 m", ux / 0.0464,
             abs(ux / 0.0464 - 1) <= a.band, f"1 within {a.band:g}")
    cl.check("time of the peak u_x [s] against the numerical curves' 0.115-0.120 s", tx,
             0.115 * 0.85 <= tx <= 0.120 * 1.15, "0.098 .. 0.138")
    print(f"info: peak u_x {ux:.5g} m at t = {tx:.4g} s (experiment 0.0464 m at 0.16 s: "
          f"{100 * (ux / 0.0464 - 1):+.1f} %, {100 * (tx / 0.16 - 1):+.1f} % in time); "
          f"peak u_y {tip['u_y'][j]:.5g} m at {tip['t'][j]:.4g} s (experiment 0.0171 m at 0.16 s)")
cl.done()
