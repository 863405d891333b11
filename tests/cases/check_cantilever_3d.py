#!/usr/bin/python3
"""3D cantilever under large deflection (seed fig. 10): no numerical fracture, and the peak tip
deflection converges with refinement.
The harness has run the deck at the coarsest spacing into OUT; this script runs the finer
spacings given with --refine (same deck, FSI_SPHFSI / FSI_DECK from run_case.sh) and asserts:
no broken bond and largest stretch < 20% in every run; the peak tip deflection differences
between successive resolutions shrink (|d2| < |d1|), and the finest two agree within 3%.
Prints the observed order log(|d1|/|d2|)/log(r) for refinement ratio r.
usage: check_cantilever_3d.py OUT --refine DP2 DP3"""
import argparse
import math
import os
import subprocess
import sys

import numpy as np

import caselib as cl

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--refine", type=float, nargs=2, required=True)
a = ap.parse_args()
runs = [a.out]
for dp in a.refine:
    out = f"{a.out}_dp{dp:g}"
    subprocess.run([os.environ["FSI_SPHFSI"], "run", os.environ["FSI_DECK"], "--out", out, "--quiet",
                    "--set", f"bodies.0.spacing={dp}", "--set", "output.snapshot_interval=0"],
                   check=True)
    runs.append(out)
peaks, dps = [], []
for out in runs:
    d = cl.deck(out)
    dps.append(d["bodies"][0]["spacing"])
    tip = cl.probes(out, "tip")
    b = cl.probes(out, "bonds")
    k = int(np.argmax(tip["u_z"]))
    peaks.append(tip["u_z"][k])
    print(f"info: dp = {dps[-1]:g}: peak tip u_z = {tip['u_z'][k]:.6f} m at t = {tip['t'][k]:.4e} s, "
          f"max stretch {b['max_stretch'].max():.4f}")
    cl.check(f"broken bonds (dp {dps[-1]:g})", b["broken"][-1], b["broken"][-1] == 0, "0")
    cl.check(f"largest bond stretch (dp {dps[-1]:g})", b["max_stretch"].max(), b["max_stretch"].max() < 0.2,
             "< 0.2")
    cl.check(f"peak is inside the run (dp {dps[-1]:g})", k, 0 < k < len(tip["t"]) - 1, "interior")
d1, d2 = peaks[1] - peaks[0], peaks[2] - peaks[1]
cl.check("|peak(dp3) - peak(dp2)| / |peak(dp2) - peak(dp1)|", abs(d2) / abs(d1), abs(d2) < abs(d1), "< 1")
rel = abs(d2) / abs(peaks[2])
cl.check("finest two peaks differ by", rel, rel < 0.03, "< 3%")
r = dps[0] / dps[1]
if d1 != 0 and d2 != 0 and abs(dps[0] / dps[1] - dps[1] / dps[2]) < 1e-6:
    print(f"info: observed order {math.log(abs(d1) / abs(d2)) / math.log(r):.2f} (ratio {r:g})")
cl.done()
