#!/usr/bin/python3
"""Cantilever plate period against the plane-strain continuum (cases/plate_periods, cases/README.md).

From the run's resolved deck: E, nu, rho of body 0, the plate box (thickness H = its y extent),
the clamp line x_c = x max of the first constraint's region (a particle column lies on it) and
the free length L = x max of the box - x_c. Reference: the first period T_2D of the 2D
plane-strain continuum of the L x H strip clamped on x = x_c (tools/plate_modes.py, Q9 elements,
8 through H and 8 per H along L; converged to about 0.05 %), which holds shear and rotary inertia;
the thin-plate (Euler-Bernoulli) period is printed beside it. T from the first 4 zero crossings of
the tip u_y (two periods; least-squares slope of crossing time against index).
Asserts |T / T_2D - 1| <= --tol (2 %), the 2nd positive tip peak >= 0.95 of the 1st, and
max |E_total(t) - E_total(0)| <= --energy-tol (1e-3) of E_kinetic(0).
usage: check_plate_period.py OUT [--tol 0.02] [--energy-tol 1e-3]
"""
import argparse
import os
import sys

import numpy as np

import caselib as cl

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import plate_modes  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--tol", type=float, default=0.02)
ap.add_argument("--energy-tol", type=float, default=1e-3)
a = ap.parse_args()

d = cl.deck(a.out)
b = d["bodies"][0]
E, nu, rho, H, L, xc = cl.cantilever(d)
dp = b["spacing"]
LH = L / H
T_2d = plate_modes.continuum_period(L, H, E, nu, rho)
T_thin = plate_modes.thin_plate_period(L, H, E, nu, rho)
print(f"info: L = {L:.6g} m, H = {H:.6g} m (L/H = {LH:.4g}, H/dp = {H / dp:.4g}), E = {E:.6g} Pa, "
      f"nu = {nu:.6g}, rho = {rho:.6g}; h_factor = {b['h_factor']}, gradient = "
      f"{b.get('gradient')}, hourglass = {b['hourglass']} ({b.get('hourglass_form')})")
print(f"info: T_2D (plane-strain continuum) = {T_2d:.6f} s, T_thin = {T_thin:.6f} s "
      f"(T_2D / T_thin - 1 = {100 * (T_2d / T_thin - 1):+.3f} %)")

tip = cl.probes(a.out, "tip")
t, u = tip["t"], tip["u_y"]
keep = cl.zero_crossings(t, u, 0.1 * T_2d)
n = min(len(keep), 4)
T = cl.crossing_period(keep, 4)
print("info: tip zero crossings at t = " + ", ".join(f"{x:.5f}" for x in keep[:n]))
print(f"info: T = {T:.6f} s: {100 * (T / T_2d - 1):+.3f} % vs T_2D, "
      f"{100 * (T / T_thin - 1):+.3f} % vs T_thin")
pk = [np.max(u[(t > 0) & (t < keep[0])])] if len(keep) else []
if len(keep) >= 3:
    pk.append(np.max(u[(t > keep[1]) & (t < keep[2])]))
ratio = pk[1] / pk[0] if len(pk) == 2 else float("nan")
en = cl.probes(a.out, "energy")
K0 = en["kinetic"][0]
drift = float(np.max(np.abs(en["total"] - en["total"][0])) / K0)
print(f"info: max E_hourglass / E_kinetic(0) = {en['hourglass'].max() / K0:.3e}")

cl.check("tip zero crossings", n, n == 4, "4 (two periods)")
cl.check("T / T_2D - 1", T / T_2d - 1, abs(T / T_2d - 1) <= a.tol, f"|.| <= {a.tol}")
cl.check("2nd / 1st positive tip peak", ratio, ratio >= 0.95, ">= 0.95")
cl.check("max |E_total(t) - E_total(0)| / E_kinetic(0)", drift, drift <= a.energy_tol,
         f"<= {a.energy_tol}")
cl.done()
