#!/usr/bin/python3
"""Oscillating cantilever plate in the seed study (seed fig. 8 and 10, section 3.3).
The bonds probe watches the pairs that were neighbours at the start (UL: they carry no force;
TLSPH: the real bonds); a pair stretched beyond the deck's critical stretch counts as broken.
--expect fracture  numerical fracture: at least one pair broken, or a pair stretched beyond it
                   (large bending with plain UL, seed fig. 10)
--expect intact    no pair broken over the run, every tip value finite (TLSPH, or UL with
                   artificial stress, section 3.3)
--expect damped    the tip amplitude decays: the last complete positive peak of u_y is below
                   --max-ratio of the first (conservative smoothing, seed fig. 8); the ratio is
                   printed, to be compared with TLSPH's (oscillating_plate_period: >= 0.95)
Every mode prints the peak ratio, the broken count and the largest stretch.
usage: check_seed_plate.py OUT --expect MODE [--max-ratio R]"""
import argparse

import numpy as np

import caselib as cl

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--expect", choices=["fracture", "intact", "damped"], required=True)
ap.add_argument("--max-ratio", type=float, default=0.8)
a = ap.parse_args()

tip = cl.probes(a.out, "tip")
t, u = tip["t"], tip["u_y"]
b = cl.probes(a.out, "bonds")
broken, stretch = b["broken"], b["max_stretch"]
crit = cl.deck(a.out)["bodies"][0]["fracture"]["critical_stretch"]
# positive peaks: local maxima of u_y above 10% of the largest
k = np.where((u[1:-1] > u[:-2]) & (u[1:-1] >= u[2:]) & (u[1:-1] > 0.1 * np.max(u)))[0] + 1
peaks = u[k]
ratio = peaks[-1] / peaks[0] if len(peaks) >= 2 else float("nan")
print(f"info: {len(peaks)} positive tip peaks, last/first = {ratio:.4f} "
      f"(t = {t[k[0]] if len(k) else 0:.4f} .. {t[k[-1]] if len(k) else 0:.4f} s); "
      f"broken pairs at the end {int(broken[-1])}, max over the run {int(np.max(broken))}; "
      f"largest stretch {np.max(stretch):.4g} (critical {crit})")
if a.expect == "fracture":
    fr = np.max(broken) > 0 or np.max(stretch) > crit
    first = t[np.argmax((broken > 0) | (stretch > crit))] if fr else float("nan")
    print(f"info: first fracture at t = {first:.4g} s")
    cl.check("pairs beyond the critical stretch", int(np.max(broken)), fr, "> 0 (fractures)")
elif a.expect == "intact":
    cl.check("pairs beyond the critical stretch", int(np.max(broken)), np.max(broken) == 0, "0")
    cl.check("tip finite", bool(np.all(np.isfinite(u))), bool(np.all(np.isfinite(u))), "True")
else:
    cl.check("pairs beyond the critical stretch", int(np.max(broken)), np.max(broken) == 0, "0")
    cl.check("last / first positive tip peak", ratio, len(peaks) >= 2 and ratio < a.max_ratio,
             f"< {a.max_ratio} (damped)")
cl.done()
