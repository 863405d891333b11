#!/usr/bin/python3
"""A clamped-clamped plate strip under a uniform static load against thin-plate theory
(cases/hydrostatic_plate/hydrostatic_plate_dry.yml, cases/README.md hydrostatic_plate).

From the run's resolved deck: E, nu, rho of body 0, its box (thickness t = the y extent), the
free span L between the clamp lines (x max of the first constraint's region, x min of the second's;
a particle column lies on each), the traction on the top row (its y value at full ramp) and
gravity. Static solution of the strip in cylindrical bending (plane strain):
w = q L^4 / (384 D), q = |traction| + rho g t, D = E t^3 / (12 (1 - nu^2)). The plane-strain
continuum deflects 1.030 of it (shear and the clamps' local compliance: FreeFem++ P2,
cases/hydrostatic_plate/plate_fe.edp), the value asserted within --band (5 %).
The plate's static deflection: the mean of the mid probe's -u_y over whole periods of the
vibration the ramp leaves (undamped: it oscillates about the static value), from its first to its
last upward crossing of the window's mean in the last --window seconds; at least one period.
usage: check_plate_static.py OUT [--band 0.05] [--window 0.015] [--expect 1.030]
"""
import argparse

import numpy as np

import caselib as cl

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--band", type=float, default=0.05)
ap.add_argument("--window", type=float, default=0.015)
ap.add_argument("--expect", type=float, default=1.030)
a = ap.parse_args()

d = cl.deck(a.out)
b = d["bodies"][0]
L, t, q, D, w = cl.clamped_strip(d)
dp = b["spacing"]
print(f"info: L = {L:.6g} m, t = {t:.6g} m ({t / dp:.3g} particles through it), q = {q:.6g} Pa, "
      f"D = {D:.6g} N m; w = q L^4 / (384 D) = {w:.6g} m; h_factor {b['h_factor']}, "
      f"gradient {b.get('gradient')}")

mid = cl.probes(a.out, "mid")
late = mid["t"] >= mid["t"][-1] - a.window
tt, u = mid["t"][late], -mid["u_y"][late]
whole, nper = cl.whole_periods(u)
cl.check("whole periods of the vibration in the window", nper, nper >= 1, ">= 1")
if nper < 1:
    cl.done()
wm = float(np.mean(u[whole]))
amp = float((u[whole].max() - u[whole].min()) / 2)
tw = tt[whole]
print(f"info: {nper} periods of {(tw[-1] - tw[0]) / nper * 1e3:.3f} ms from "
      f"t = {tw[0]:.4f} s, vibration amplitude {amp / wm:.3f} of the mean")
cl.check("static mid-span deflection / (q L^4 / 384 D), against the plane-strain continuum's "
         f"{a.expect:g}", wm / w, abs(wm / w / a.expect - 1) <= a.band,
         f"{a.expect:g} within {a.band:g}")
print(f"info: mean deflection {wm:.6g} m; / the continuum's {wm / (a.expect * w):.4f}")
cl.done()
