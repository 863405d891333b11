#!/usr/bin/python3
"""Steel bar under a linear traction ramp in the seed study (seed fig. 3/4 and 7; cases/README.md bar_traction).
A = least-squares factor of the end displacement against the quasi-static u_s t/tr over the
second half of the ramp (as check_bar_traction.py), u_s = t0 L' / E (E / (1 - nu^2) for a
plane-strain strip); the bonds probe counts the
initial neighbour pairs stretched beyond the critical stretch (numerical fracture).
--expect depart   |A - 1| >= 0.2, ten times the TLSPH band (bar_traction: 2 %), or a fracture
--expect within   |A - 1| <= --tol and no fracture
--min-end X       also u(tr) / u_s >= X, or a fracture (the issue's "10x at the end")
usage: check_seed_bar.py OUT --expect MODE [--tol 0.05] [--min-end X]"""
import argparse

import numpy as np

import caselib as cl

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--expect", choices=["depart", "within"], required=True)
ap.add_argument("--tol", type=float, default=0.05)
ap.add_argument("--min-end", type=float, default=None)
a = ap.parse_args()
d = cl.deck(a.out)
b = d["bodies"][0]
dp = b["spacing"]
L = b["geometry"][0]["box"]["max"][0] - b["geometry"][0]["box"]["min"][0]
E = b["material"]["young"]
if d["dimension"] == 2:  # plane-strain strip, lateral edges free: E' = E / (1 - nu^2)
    E /= 1 - b["material"]["poisson"] ** 2
us = b["loads"][0]["value"][0] * (L - dp) / E
tr = d["solver"]["end_time"]
p = cl.probes(a.out, "tip")
t, u = p["t"], p["u_x"]
m = t >= 0.5 * tr
A = np.dot(u[m], t[m] / tr) / np.dot(t[m] / tr, t[m] / tr) / us
bo = cl.probes(a.out, "bonds")
nb = int(np.max(bo["broken"]))
print(f"info: A = {A:.4f}, u(t = tr) / u_s = {u[-1] / us:.4f}, broken pairs {nb}, "
      f"largest stretch {np.max(bo['max_stretch']):.4g}")
if a.expect == "depart":
    cl.check("|A - 1| (or fracture)", abs(A - 1), abs(A - 1) >= 0.2 or nb > 0,
             ">= 0.2 = 10 x the TLSPH band, or broken pairs > 0")
    if a.min_end is not None:
        cl.check("u(tr) / u_s (or fracture)", u[-1] / us, u[-1] / us >= a.min_end or nb > 0,
                 f">= {a.min_end:g}, or broken pairs > 0")
else:
    cl.check("|A - 1|", abs(A - 1), abs(A - 1) <= a.tol, f"<= {a.tol}")
    cl.check("broken pairs", nb, nb == 0, "0")
cl.done()
