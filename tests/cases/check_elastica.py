#!/usr/bin/python3
"""A cantilever under a dead tip load in large deflection against the elastica (cases/elastica,
cases/README.md elastica).

From the run's resolved deck: E, nu of body 0, its box (thickness H = the y extent), the loaded
point a = the tip probe's x (the clamp line at x = 0), the load's value P (its y component at
full ramp; a `force` load is the region's total per unit width). The elastica of the plane-strain
strip, D = E H^3 / (12 (1 - nu^2)), alpha = P a^2 / D (tools/elastica.py) gives the loaded
point's vertical and horizontal displacement. The run's: the means of the tip probe's -u_y and
-u_x over whole periods of the vibration left after the ramp (from the first to the last upward
crossing of the window's mean within the last --window seconds). Asserted within --tol (3 %):
the vertical displacement; the horizontal is printed. Also the energy balance within 1 % of the
work of the load.
usage: check_elastica.py OUT [--tol 0.03] [--window 0.5]
"""
import argparse
import os
import sys

import numpy as np

import caselib as cl

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import elastica  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--tol", type=float, default=0.03)
ap.add_argument("--window", type=float, default=0.5)
a = ap.parse_args()

d = cl.deck(a.out)
b = d["bodies"][0]
E, nu, H, span, P, D = cl.tip_loaded_strip(d)
alpha = P * span ** 2 / D
v_ref, h_ref = elastica.tip_deflection(alpha)
print(f"info: a = {span:.6g} m, H = {H:.6g} m (a/H = {span / H:.4g}, H/dp = {H / b['spacing']:.4g}), "
      f"P = {P:.6g} N/m, D = {D:.6g} N m, alpha = P a^2 / D = {alpha:.5g}; elastica: "
      f"{v_ref:.5f} a down, {h_ref:.5f} a in; h_factor {b['h_factor']}, gradient "
      f"{b.get('gradient')}, hourglass {b['hourglass']}")

tip = cl.probes(a.out, "tip")
late = tip["t"] >= tip["t"][-1] - a.window
t, uy, ux = tip["t"][late], -tip["u_y"][late], -tip["u_x"][late]
whole, nper = cl.whole_periods(uy)
cl.check("whole periods of the vibration in the window", nper, nper >= 1, ">= 1")
if nper < 1:
    cl.done()
v, hz = float(np.mean(uy[whole])) / span, float(np.mean(ux[whole])) / span
amp = float(np.ptp(uy[whole])) / 2 / span
print(f"info: {nper} periods from t = {t[whole][0]:.3f} s, vibration amplitude {amp:.4f} a "
      f"({amp / v:.3f} of the deflection)")
cl.check("vertical displacement of the loaded point / the elastica's", v / v_ref,
         abs(v / v_ref - 1) <= a.tol, f"1 within {a.tol:g}")
print(f"info: horizontal displacement {hz:.5f} a = {hz / h_ref:.4f} of the elastica's {h_ref:.5f} a "
      f"(not asserted)")
en = cl.probes(a.out, "energy")
W = float(np.max(np.abs(en["external_work"])))
drift = float(np.max(np.abs(en["total"] - en["total"][0])) / W) if W > 0 else float("nan")
cl.check("energy balance, max |E_total(t) - E_total(0)| / the load's largest work", drift,
         drift <= 0.01, "<= 0.01")
cl.done()
