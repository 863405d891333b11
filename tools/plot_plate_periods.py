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


def run(out):
    """(spacing, E, nu, rho, H, L, hourglass label, T_2D, tip probe) of a plate_periods run."""
    d = cl.deck(out)
    b = d["bodies"][0]
    E, nu, rho, H, L, _ = cl.cantilever(d)
    label = f"{b.get('hourglass_form', 'central')} {b['hourglass']:g}"
    return (b["spacing"], E, nu, rho, H, L, label, plate_modes.continuum_period(L, H, E, nu, rho),
            cl.probes(out, "tip"))


def plot_convergence(runs, ax):
    """T / T_2D - 1 against H / dp, a line per hourglass setting (T as check_plate_period)."""
    lines = {}
    for dp, E, nu, rho, H, L, label, T2, tip in runs:
        T = cl.crossing_period(cl.zero_crossings(tip["t"], tip["u_y"], 0.1 * T2), 4)
        lines.setdefault(label, []).append((H / dp, 100 * (T / T2 - 1)))
    for label, pts in lines.items():
        pts.sort()
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=f"hourglass {label}")
    ns = np.array(sorted({p[0] for pts in lines.values() for p in pts}))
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


def plot_tips(runs, ax):
    """Each run's tip u_y / its largest against t / T_2D, with sin(2 pi t / T_2D)."""
    s = np.linspace(0, 2.15, 400)
    ax.plot(s, np.sin(2 * np.pi * s), "k--", lw=1, label="continuum period T_2D")
    for dp, E, nu, rho, H, L, label, T2, tip in runs:
        ax.plot(tip["t"] / T2, tip["u_y"] / np.max(np.abs(tip["u_y"])), lw=1.2,
                label=f"L/H = {L / H:.3g}, nu = {nu:g}, H/dp = {H / dp:.3g}, {label}")
    ax.set_xlabel("t / T_2D")
    ax.set_ylabel("tip u_y / max")
    ax.set_title("cantilever plate periods (sphfsi TLSPH, defaults) vs the plane-strain continuum")
    ax.grid(alpha=0.3)


runs = [run(out) for out in a.out]
fig, ax = plt.subplots(figsize=(6, 4.5) if a.convergence else (8, 4.5))
(plot_convergence if a.convergence else plot_tips)(runs, ax)
ax.legend(fontsize=7, loc="upper right" if a.convergence else "lower left")
fig.tight_layout()
fig.savefig(a.png, dpi=120)
