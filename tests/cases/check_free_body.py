#!/usr/bin/python3
"""Free spinning and translating body: linear momentum conserved to 1e-12 relative, angular
momentum to --angular-tol (1e-10: leapfrog conserves it exactly in exact arithmetic; an
explicit Runge-Kutta method conserves linear invariants only, so its tolerance follows rtol).
With --compare-leapfrog (for the ARKODE run) the same deck is also run with the leapfrog and
the final kinetic and total energies must agree to 1e-4 of the initial kinetic energy.
With gravity in the deck, p(t) - M g t must stay constant instead (M = density x box volume).
usage: check_free_body.py OUT [--angular-tol X] [--compare-leapfrog]"""
import argparse
import os
import subprocess

import numpy as np

import caselib as cl

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--angular-tol", type=float, default=1e-10)
ap.add_argument("--compare-leapfrog", action="store_true")
a = ap.parse_args()
d = cl.deck(a.out)
g = np.array(d.get("gravity", [0.0, 0.0, 0.0]), dtype=float)
p = cl.probes(a.out, "momentum")
P = np.stack([p[k] for k in p if k.startswith("p_")], axis=1)
if np.any(g != 0):
    # gravity: the body's momentum grows as M g t exactly (internal forces cancel pairwise)
    b = d["bodies"][0]
    box = b["geometry"][0]["box"]
    M = b["material"]["density"] * np.prod(np.array(box["max"]) - np.array(box["min"]))
    P = P - M * np.outer(p["t"], g)
    print(f"info: gravity {g}, body mass {M:.6g} kg: checking p(t) - M g t")
L = np.stack([p[k] for k in p if k.startswith("L_")], axis=1)
steps = len(p["t"]) - 1
cl.check("steps probed", steps, steps >= 1000, ">= 1000")
dp = np.max(np.linalg.norm(P - P[0], axis=1)) / np.linalg.norm(P[0])
dl = np.max(np.linalg.norm(L - L[0], axis=1)) / np.linalg.norm(L[0])
cl.check("max |p(t) - p(0)| / |p(0)|", dp, dp < 1e-12, "< 1e-12")
if np.any(g != 0):
    print(f"info: angular momentum about the origin changes under gravity's torque ({dl:.3g}); not checked")
else:
    cl.check("max |L(t) - L(0)| / |L(0)|", dl, dl < a.angular_tol, f"< {a.angular_tol:g}")
e = cl.probes(a.out, "energy")
ek = e["kinetic"]
cl.check("kinetic energy stays finite and positive", ek.min(), np.all(np.isfinite(ek)) and ek.min() > 0,
         "> 0")
print(f"info: total energy change (viscosity and hourglass dissipate) {(e['total'][-1] - e['total'][0]) / ek[0]:.6g} "
      "of the initial kinetic energy")
if a.compare_leapfrog:
    ref = a.out + "_leapfrog"
    subprocess.run([os.environ["FSI_SPHFSI"], "run", os.environ["FSI_DECK"], "--out", ref, "--quiet",
                    "--overwrite"], check=True)  # a rerun in the same build folder
    r = cl.probes(ref, "energy")
    for k in ["kinetic", "total"]:
        diff = abs(e[k][-1] - r[k][-1]) / ek[0]
        cl.check(f"final {k} energy, ARKODE vs leapfrog (/ initial kinetic)", diff, diff < 1e-4, "< 1e-4")
cl.done()
