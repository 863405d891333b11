#!/usr/bin/python3
"""J2 bar pulled beyond yield: the mid-length stress follows uniaxial-stress J2 with linear
hardening. The strain is measured between two interior probes (a, b), away from the end
layers. Reference in the formulation's own finite-strain terms (additive split of the
Green-Lagrange strain): stretch l = 1 + eps, E11 = (l^2 - 1)/2, S11 = sigma_y + H alpha with
alpha = (E E11 - sigma_y)/(E + H), lateral Green strain E22 = -nu S11/E - alpha/2, Cauchy
sigma11 = l S11 / (1 + 2 E22). Asserts |sigma_xx / sigma_ref - 1| < 3% over the plastic range
(eps > 2 eps_y) and that the strain reaches 5 eps_y.
usage: check_plastic_bar.py OUT"""
import sys

import numpy as np

import caselib as cl

out = sys.argv[1]
d = cl.deck(out)
m = d["bodies"][0]["material"]
E, nu, sy, H = m["young"], m["poisson"], m["yield"], m["hardening"]
pa, pb = [p for p in d["probes"] if p["name"] in ("a", "b")]
a, b, s = cl.probes(out, "a"), cl.probes(out, "b"), cl.probes(out, "mid")
dp = d["bodies"][0]["spacing"]
# the probe points are lattice points (centres at (k + 1/2) dp)
Xa = (np.floor(pa["point"][0] / dp) + 0.5) * dp
Xb = (np.floor(pb["point"][0] / dp) + 0.5) * dp
eps = (b["u_x"] - a["u_x"]) / (Xb - Xa)
lam = 1 + eps
E11 = 0.5 * (lam ** 2 - 1)
alpha = np.maximum(0, (E * E11 - sy) / (E + H))
S11 = np.where(alpha > 0, sy + H * alpha, E * E11)
E22 = -nu * S11 / E - 0.5 * alpha
ref = lam * S11 / (1 + 2 * E22)
ey = sy / E
plastic = eps > 2 * ey
cl.check("final strain / yield strain", eps[-1] / ey, eps[-1] > 5 * ey, "> 5")
err = np.max(np.abs(s["s_xx"][plastic] / ref[plastic] - 1))
cl.check("max |sigma_xx / sigma_ref - 1| in the plastic range", err, err < 0.03, "< 0.03")
print(f"info: at eps = {eps[-1]:.5f}: sigma_xx = {s['s_xx'][-1]:.5e} Pa, reference {ref[-1]:.5e} Pa, "
      f"von Mises {s['von_mises'][-1]:.5e} Pa")
cl.done()
