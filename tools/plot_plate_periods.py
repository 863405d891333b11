#!/usr/bin/python3
"""Tip deflection of plate_periods runs against the plane-strain continuum period.

usage: plot_plate_periods.py OUT... --png FILE [--convergence]
Each run's tip u_y (normalised by its first peak) against t / T_2D, T_2D from tools/plate_modes.py
for the run's resolved deck (as check_plate_period.py); the continuum's sin(2 pi t / T_2D) dashed.
--convergence: instead T / T_2D - 1 against H / dp (T from the first 4 tip zero crossings, as the
check), one line per hourglass setting, with first- and second-order slopes.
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
ap.add_argument("--convergence", action="store_true")
a = ap.parse_args()


def period_error(out):
    """(H / dp, T / T_2D - 1, hourglass label) of a run."""
    d = cl.deck(out)
    b = d["bodies"][0]
    E, nu, rho, H, L, _ = cl.cantilever(d)
    T2 = plate_modes.fe_period(L, H, E, nu, rho, nx=max(8, int(round(8 * L / H))), ny=8)
    tip = cl.probes(out, "tip")
    t, u = tip["t"], tip["u_y"]
    k = np.where((u[1:-1] != 0) & (np.sign(u[1:-1]) != np.sign(u[2:])))[0] + 1
    tc = t[k] - u[k] * (t[k + 1] - t[k]) / (u[k + 1] - u[k])
    tc = [x for i, x in enumerate(tc) if i == 0 or x - tc[i - 1] > 0.1 * T2][:4]
    T = 2 * np.polyfit(np.arange(len(tc)), tc, 1)[0]
    return H / b["spacing"], T / T2 - 1, f"{b.get('hourglass_form', 'central')} {b['hourglass']:g}"


if a.convergence:
    runs = {}
    for out in a.out:
        n, err, lab = period_error(out)
        runs.setdefault(lab, []).append((n, 100 * err))
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for lab, pts in runs.items():
        pts.sort()
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=f"hourglass {lab}")
    ns = np.array(sorted({p[0] for pts in runs.values() for p in pts}))
    ax.loglog(ns, 20 / ns, "k:", label="first order")
    ax.loglog(ns, 200 / ns**2, "k--", lw=0.8, label="second order")
    ax.axhline(2, color="r", lw=0.8)
    ax.axhline(5, color="r", lw=0.8, ls="--")
    ax.set_xticks(ns)
    ax.set_xticklabels([f"{x:g}" for x in ns])
    ax.set_xlabel("particles through the thickness H / dp")
    ax.set_ylabel("T / T_2D - 1 [%]")
    ax.set_title("cantilever plate: period error against the continuum")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)
    sys.exit(0)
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
