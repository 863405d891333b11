#!/usr/bin/python3
"""One perturbed particle under 3 GPa initial tension (seed fig. 11): in TLSPH the perturbation
decays. Asserts: the kicked particle's transverse displacement never exceeds its initial value
(no growth) and over the last half of the run stays below 25% of it (decay: the energy radiates
into the strip); the total energy (kinetic + strain incl. S0:E + hourglass) is conserved to 5%.
usage: check_perturbed_bar.py OUT"""
import sys

import numpy as np

import caselib as cl

out = sys.argv[1]
d = cl.deck(out)
u0 = abs(d["bodies"][0]["initial"]["perturb"]["displacement"][1])
p = cl.probes(out, "kicked")
t, u = p["t"], p["u_y"]
late = t >= 0.5 * t[-1]
growth = np.max(np.abs(u[1:])) / u0
decay = np.max(np.abs(u[late])) / u0
cl.check("max |u_y| / u0 after t = 0", growth, growth <= 1.0 + 1e-9, "<= 1 (no growth)")
cl.check("max |u_y| / u0 over the last half", decay, decay < 0.25, "< 0.25 (decays)")
e = cl.probes(out, "energy")
drift = np.max(np.abs(e["total"] - e["total"][0])) / abs(e["total"][0])
cl.check("max |E(t) - E(0)| / E(0)", drift, drift < 0.05, "< 0.05")
cl.done()
