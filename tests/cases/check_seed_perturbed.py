#!/usr/bin/python3
"""One perturbed particle in a strip under initial stress (seed fig. 5 and 11; Swegle et al. 1995).
The kicked particle's transverse displacement u_y starts at u0. Modes:
  --expect grow     the perturbation grows: max |u_y| over the run >= 10 u0 (UL in tension)
  --expect bounded  it never exceeds 1.5 u0 and the energy is conserved to 1e-3 (UL in
                    compression: the Eulerian-kernel scheme is stable there)
  --expect decay    it never exceeds u0 and over the last half stays below 0.25 u0 (TLSPH)
The growth factor is printed in every mode.
usage: check_seed_perturbed.py OUT --expect MODE"""
import sys

import numpy as np

import caselib as cl

out = sys.argv[1]
mode = sys.argv[sys.argv.index("--expect") + 1]
d = cl.deck(out)
u0 = abs(d["bodies"][0]["initial"]["perturb"]["displacement"][1])
p = cl.probes(out, "kicked")
t, u = p["t"], p["u_y"]
growth = np.max(np.abs(u[1:])) / u0
late = np.max(np.abs(u[t >= 0.5 * t[-1]])) / u0
e = cl.probes(out, "energy")
drift = np.max(np.abs(e["total"] - e["total"][0])) / abs(e["total"][0])
print(f"info: max |u_y|/u0 = {growth:.4g}, over the last half {late:.4g}, "
      f"max |E - E0|/E0 = {drift:.3g}")
if mode == "grow":
    cl.check("max |u_y| / u0", growth, growth >= 10, ">= 10 (grows)")
elif mode == "bounded":
    cl.check("max |u_y| / u0", growth, growth <= 1.5, "<= 1.5 (bounded)")
    cl.check("max |E(t) - E(0)| / E(0)", drift, drift < 1e-3, "< 1e-3")
elif mode == "decay":
    cl.check("max |u_y| / u0 after t = 0", growth, growth <= 1.0 + 1e-9, "<= 1 (no growth)")
    cl.check("max |u_y| / u0 over the last half", late, late < 0.25, "< 0.25 (decays)")
else:
    sys.exit(f"unknown mode {mode}")
cl.done()
