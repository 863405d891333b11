#!/usr/bin/python3
"""The two coupling methods side by side (issue 21, label verification): OUT is a run with
`coupling.method: wall`; the check runs the same resolved deck again with `method: pinball`
($FSI_SPHFSI, into OUT/pinball) and asserts, for both runs, the coupling's invariants (the
action-reaction balance to round-off at every fluid step, the fluid's mass to 1e-12, no fluid
particle within --min-gap solid spacings of an interior solid particle), and that the pinball
run's peak of the probe's component (--probe, --component: the largest magnitude) and its time
are within --band of the wall run's. The two methods share the mirrors' load (docs/coupling.md),
so the band bounds what the multipliers change. No outside reference: label verification.
usage: check_methods.py OUT [--probe tip] [--component u_x] [--band 0.10] [--min-gap 0.75]
       [--no-run]"""
import argparse
import os
import subprocess

import numpy as np
import yaml

import caselib as cl

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--probe", default="tip")
ap.add_argument("--component", default="u_x")
ap.add_argument("--band", type=float, default=0.10)
ap.add_argument("--min-gap", type=float, default=0.75)
ap.add_argument("--no-run", action="store_true", help="check OUT/pinball as it is (no rerun)")
a = ap.parse_args()

d = cl.deck(a.out)
assert d["coupling"]["method"] == "wall", "OUT must be a run with coupling.method wall"
pb = os.path.join(a.out, "pinball")
os.makedirs(pb, exist_ok=True)
d["coupling"]["method"] = "pinball"
with open(os.path.join(pb, "deck.yml"), "w") as f:
    yaml.safe_dump(d, f)
if not a.no_run:
    subprocess.run([os.environ["FSI_SPHFSI"], "run", os.path.join(pb, "deck.yml"), "--out", pb,
                    "--quiet", "--overwrite"], check=True)


def invariants(out, name):
    cl.coupled_invariants(out, a.min_gap, name)
    p = cl.probes(out, a.probe)
    k = int(np.argmax(np.abs(p[a.component])))
    return abs(p[a.component][k]), p["t"][k]


uw, tw = invariants(a.out, "wall")
up, tp = invariants(pb, "pinball")
print(f"info: peak |{a.component}| of probe {a.probe}: wall {uw:.6g} m at {tw:.4f} s, "
      f"pinball {up:.6g} m at {tp:.4f} s")
cl.check(f"pinball / wall peak |{a.component}|", up / uw, abs(up / uw - 1) <= a.band,
         f"1 within {a.band:g}")
cl.check("pinball / wall time of the peak", tp / tw, abs(tp / tw - 1) <= a.band,
         f"1 within {a.band:g}")
cl.done()
