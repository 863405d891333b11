#!/usr/bin/python3
"""The elastica runs' loaded point against the elliptic-integral solution (cases/elastica).

usage: plot_elastica.py OUT... --png FILE
For each run the tip probe's -u_y / a and -u_x / a against t / (ramp end), with the elastica's
static values (tools/elastica.py at the run's alpha) as dashed lines; a, P and alpha from
caselib.tip_loaded_strip, as tests/cases/check_elastica.py.
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "tests", "cases"))
import caselib as cl  # noqa: E402
import elastica  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("out", nargs="+")
ap.add_argument("--png", required=True)
a = ap.parse_args()

fig, ax = plt.subplots(figsize=(8, 4.5))
for n, out in enumerate(a.out):
    d = cl.deck(out)
    b = d["bodies"][0]
    _, _, H, span, P, D = cl.tip_loaded_strip(d)
    alpha = P * span ** 2 / D
    v, h = elastica.tip_deflection(alpha)
    tip = cl.probes(out, "tip")
    lab = f"a/H = {span / H:.0f}, {H / b['spacing']:.0f} particles through H"
    c = f"C{n}"
    ax.plot(tip["t"], -tip["u_y"] / span, c, label=f"vertical, {lab}")
    ax.plot(tip["t"], -tip["u_x"] / span, c, ls="-.", label=f"horizontal, {lab}")
    ax.axhline(v, color="k", ls="--", lw=0.8)
    ax.axhline(h, color="k", ls="--", lw=0.8)
ax.text(0.01, v, f"elastica, alpha = {alpha:g}", va="bottom", transform=ax.get_yaxis_transform())
ax.set_xlabel("t [s]")
ax.set_ylabel("displacement of the loaded point / a")
ax.set_title("cantilever under a dead tip load (raised over the first part of the run)")
ax.legend(fontsize=8, loc="center right")
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(a.png, dpi=110)
print(a.png)
