#!/usr/bin/python3
"""Steel bar under a linear traction ramp (seed fig. 3; cases/README.md bar_traction).

The exact 1D response of the loaded end (fixed-free bar, ramp F0 t/tr) is
  u(t) = u_s [t/tr - sum_n 8/((2n-1)^2 pi^2) sin(w_n t)/(w_n tr)],  w_n = (2n-1) pi c / (2L'),
u_s = t0 L'/E, with L' the distance between the roller layer and the loaded layer. The discrete
bar's wave speed differs slightly from c, so the ringing (<= u_s T1/(8 tr)) is not in phase at
t = tr; the check therefore measures the quasi-static end displacement: the least-squares
factor A with u_sph(t) ~ A u_s t/tr over the second half of the ramp, and asserts |A - 1| < 2%.
It also asserts the full time history against the exact series (max error < 5% of u_s) and
prints the raw value at t = tr.
usage: check_bar_traction.py OUT
"""
import sys

import numpy as np

import caselib as cl

out = sys.argv[1]
d = cl.deck(out)
b = d["bodies"][0]
E, rho = b["material"]["young"], b["material"]["density"]
dp = b["spacing"]
load = b["loads"][0]
t0 = load["value"][0]
L = b["geometry"][0]["box"]["max"][0] - b["geometry"][0]["box"]["min"][0]
Lp = L - dp                      # roller layer centre dp/2 to loaded layer centre L - dp/2
tr = d["solver"]["end_time"]
us = t0 * Lp / E
c = np.sqrt(E / rho)

p = cl.probes(out, "tip")
t, u = p["t"], p["u_x"]
n = np.arange(1, 400)
w = (2 * n - 1) * np.pi * c / (2 * Lp)
exact = us * (t / tr - (8 / ((2 * n - 1) ** 2 * np.pi ** 2) / (w * tr) * np.sin(np.outer(t, w))).sum(axis=1))
m = t >= 0.5 * tr
A = np.dot(u[m], t[m] / tr) / np.dot(t[m] / tr, t[m] / tr) / us
cl.check("quasi-static end displacement / analytical", A, abs(A - 1) < 0.02, "1 within 2%")
err = np.max(np.abs(u - exact)) / us
cl.check("max |u - u_exact| / u_static over the ramp", err, err < 0.05, "< 0.05")
print(f"info: u_end(t = tr) = {u[-1]:.6e} m, static analytical {us:.6e} m, ratio {u[-1] / us:.4f}")
cl.done()
