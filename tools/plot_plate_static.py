#!/usr/bin/python3
"""The dry hydrostatic plate's mid-span deflection against theory (cases/hydrostatic_plate).

usage: plot_plate_static.py OUT... --png FILE
-u_y of the mid probe over time for each run (labelled by its particles through the plate),
with the thin-plate q L^4 / (384 D) and the plane-strain continuum's 1.030 of it (FreeFem++,
cases/hydrostatic_plate/plate_fe.edp) as lines; q, D and L from caselib.clamped_strip, as
tests/cases/check_plate_static.py.
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "tests", "cases"))
import caselib as cl  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("out", nargs="+")
ap.add_argument("--png", required=True)
a = ap.parse_args()

fig, ax = plt.subplots(figsize=(8, 4.5))
w = None
for out in a.out:
    d = cl.deck(out)
    b = d["bodies"][0]
    _, t, _, _, w = cl.clamped_strip(d)
    mid = cl.probes(out, "mid")
    ax.plot(mid["t"] * 1e3, -mid["u_y"] * 1e6, label=f"sphfsi, {t / b['spacing']:.0f} particles through t")
ax.axhline(w * 1e6, color="k", ls="--", label="thin plate q L^4 / (384 D)")
ax.axhline(1.030 * w * 1e6, color="k", ls=":", label="plane-strain continuum (FreeFem++ P2)")
ax.axhspan(1.030 * w * 0.95e6, 1.030 * w * 1.05e6, color="0.9", label="the test's band (5 %)")
ax.set_xlabel("t [ms]")
ax.set_ylabel("mid-span deflection [um]")
ax.set_title("clamped aluminium plate under the water column's static load, default settings")
ax.legend(fontsize=8, loc="lower right")
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(a.png, dpi=110)
print(a.png)
