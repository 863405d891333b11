#!/usr/bin/python3
"""Point A's displacement in Turek & Hron's CSM3 runs against FeatFlow's (cases/csm3).

usage: plot_csm3.py OUT... --png FILE
u_x and u_y of the tip probe of each run (labelled by its particles through the flag) against
the reference of cases/csm3/reference over the longest run's time.
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "tests", "cases"))
import caselib as cl  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("out", nargs="+")
ap.add_argument("--png", required=True)
a = ap.parse_args()

ref = np.genfromtxt(os.path.join(here, "..", "cases", "csm3", "reference",
                                 "featflow_csm3_l4_t0p005.csv"), delimiter=",", names=True)
fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
end = 0.0
for out in a.out:
    b = cl.deck(out)["bodies"][0]
    tip = cl.probes(out, "tip")
    end = max(end, tip["t"][-1])
    lab = f"sphfsi, {0.02 / b['spacing']:.0f} particles through the flag"
    ax[0].plot(tip["t"], tip["u_x"], label=lab)
    ax[1].plot(tip["t"], tip["u_y"], label=lab)
keep = ref["time"] <= end
for k, c in enumerate(("Ux", "Uy")):
    ax[k].plot(ref["time"][keep], ref[c][keep], "k--", label="FeatFlow (FE, level 4)")
    ax[k].set_ylabel(f"point A u_{c[1]} [m]")
    ax[k].grid(alpha=0.3)
ax[1].set_xlabel("t [s]")
ax[0].legend(fontsize=8)
ax[0].set_title("Turek-Hron CSM3: flag under gravity, default TLSPH settings")
fig.tight_layout()
fig.savefig(a.png, dpi=110)
print(a.png)
