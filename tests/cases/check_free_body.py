#!/usr/bin/python3
"""Free spinning and translating body: linear momentum conserved to 1e-12 relative, angular
momentum to 1e-10 relative, over the run (every step is probed).
usage: check_free_body.py OUT"""
import sys

import numpy as np

import caselib as cl

out = sys.argv[1]
p = cl.probes(out, "momentum")
names = [k for k in p if k.startswith("p_")]
lnames = [k for k in p if k.startswith("L_")]
P = np.stack([p[k] for k in names], axis=1)
L = np.stack([p[k] for k in lnames], axis=1)
steps = len(p["t"]) - 1
cl.check("steps probed", steps, steps >= 1000, ">= 1000")
dp = np.max(np.linalg.norm(P - P[0], axis=1)) / np.linalg.norm(P[0])
dl = np.max(np.linalg.norm(L - L[0], axis=1)) / np.linalg.norm(L[0])
cl.check("max |p(t) - p(0)| / |p(0)|", dp, dp < 1e-12, "< 1e-12")
cl.check("max |L(t) - L(0)| / |L(0)|", dl, dl < 1e-10, "< 1e-10")
e = cl.probes(out, "energy")
ek = e["kinetic"]
cl.check("kinetic energy stays finite and positive", ek.min(), np.all(np.isfinite(ek)) and ek.min() > 0,
         "> 0")
cl.done()
