#!/usr/bin/python3
"""Tip deflection of plate_periods runs against the plane-strain continuum period.

usage: plot_plate_periods.py OUT... --png FILE
Each run's tip u_y (normalised by its first peak) against t / T_2D, T_2D from tools/plate_modes.py
for the run's resolved deck (as check_plate_period.py); the continuum's sin(2 pi t / T_2D) dashed.
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "tests", "cases"))
import caselib as cl  # noqa: E402
import plate_modes  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("out", nargs="+")
ap.add_argument("--png", required=True)
a = ap.parse_args()
fig, ax = plt.subplots(figsize=(8, 4.5))
s = np.linspace(0, 2.15, 400)
ax.plot(s, np.sin(2 * np.pi * s), "k--", lw=1, label="continuum period T_2D")
for out in a.out:
    d = cl.deck(out)
    b = d["bodies"][0]
    E, nu, rho, H, L, _ = cl.cantilever(d)
    T = plate_modes.fe_period(L, H, E, nu, rho, nx=max(8, int(round(8 * L / H))), ny=8)
    tip = cl.probes(out, "tip")
    u = tip["u_y"] / np.max(np.abs(tip["u_y"]))
    ax.plot(tip["t"] / T, u, lw=1.2,
            label=f"L/H = {L / H:.3g}, nu = {nu:g}, H/dp = {H / b['spacing']:.3g}, "
                  f"{b.get('hourglass_form', 'central')} {b['hourglass']:g}")
ax.set_xlabel("t / T_2D")
ax.set_ylabel("tip u_y / max")
ax.set_title("cantilever plate periods (sphfsi TLSPH, defaults) vs the plane-strain continuum")
ax.legend(fontsize=7, loc="lower left")
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(a.png, dpi=120)
