#!/usr/bin/python3
"""The bending stress at a section one thickness from a cantilever's clamp against beam theory
(cases/elastica/clamp_stress.yml, cases/README.md elastica).

From the run's resolved deck: E, nu, the thickness H (the box's y extent), the loaded point
a = the tip probe's x (the clamp line at x = 0), the load P (the `force` load's y value) and the
stress probes s0, s1, ... on one section x_s (their common x). Each probe's sigma_xx is averaged
over whole periods of the tip's vibration after the ramp (the last --window seconds); a straight
line sigma_xx = s0 + s1 y fitted over the rows gives the section's moment M = s1 I, I = H^3/12
(beam theory: sigma_xx = M y / I for the hogging moment of a downward tip load, the top fibre in
tension; plane strain included), compared with M = P (a - x_s) within --tol (5 %). The midpoint
sum sum sigma_i y_i dp and the fit's largest residual are printed.
usage: check_clamp_stress.py OUT [--tol 0.05] [--window 0.5]
"""
import argparse

import numpy as np

import caselib as cl

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--tol", type=float, default=0.05)
ap.add_argument("--window", type=float, default=0.5)
a = ap.parse_args()

d = cl.deck(a.out)
b = d["bodies"][0]
E, nu, H, span, P, D = cl.tip_loaded_strip(d)
rows = sorted((p for p in d["probes"] if p["type"] == "stress"), key=lambda p: p["point"][1])
xs = rows[0]["point"][0]
M_ref = P * (span - xs)

tip = cl.probes(a.out, "tip")
late = tip["t"] >= tip["t"][-1] - a.window
whole, nper = cl.whole_periods(-tip["u_y"][late])
cl.check("whole periods of the tip's vibration in the window", nper, nper >= 1, ">= 1")
if nper < 1:
    cl.done()
y = np.array([p["point"][1] for p in rows])
sig = np.array([float(np.mean(cl.probes(a.out, p["name"])["s_xx"][late][whole])) for p in rows])
s1, s0 = np.polyfit(y, sig, 1)
I = H ** 3 / 12
M_fit = s1 * I
dp = b["spacing"]
M_sum = float(np.sum(sig * y)) * dp
res = float(np.max(np.abs(sig - (s0 + s1 * y))) / np.max(np.abs(sig)))
print(f"info: section x = {xs:g} m ({xs / H:.3g} H from the clamp), {len(rows)} rows; P = {P:.6g} N/m, "
      f"M = P (a - x) = {M_ref:.6g} N m/m; {nper} periods averaged")
print("info: sigma_xx by row [Pa]: " + ", ".join(f"{v:.4g}" for v in sig))
print(f"info: fit: mean {s0:.4g} Pa (axial), largest residual {res:.3f} of the largest stress; "
      f"midpoint sum sum sigma y dp = {M_sum:.6g} N m/m ({M_sum / M_ref:.4f})")
w_eb = P * span ** 3 / (3 * D)
w_t = w_eb + P * span / (5 / 6 * E / (2 * (1 + nu)) * H)
w = float(np.mean(-tip["u_y"][late][whole]))
print(f"info: tip deflection {w:.5g} m = {w / w_eb:.4f} of P a^3 / (3 D), {w / w_t:.4f} of it with "
      f"Timoshenko's shear (printed, not asserted)")
cl.check("section moment from the fitted sigma_xx slope / P (a - x)", M_fit / M_ref,
         abs(M_fit / M_ref - 1) <= a.tol, f"1 within {a.tol:g}")
cl.done()
