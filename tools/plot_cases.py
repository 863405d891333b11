#!/usr/bin/python3
"""PNG plots of the TLSPH validation cases from finished runs (see cases/README.md).

usage: plot_cases.py bar OUT.png RUN [RUN ...]          tip u_x vs the exact 1D ramp response
       plot_cases.py perturbed OUT.png RUN              kicked particle u_y and energy
       plot_cases.py momentum OUT.png RUN               momentum drift per step
       plot_cases.py notched OUT.png RUN                damage map + broken bonds vs time
       plot_cases.py cantilever OUT.png RUN [RUN ...]   tip u_z at several spacings
"""
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "cases"))
import caselib as cl  # noqa: E402


def bar(png, runs):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for k, out in enumerate(runs):
        d = cl.deck(out)
        b = d["bodies"][0]
        E, rho, dp = b["material"]["young"], b["material"]["density"], b["spacing"]
        t0 = b["loads"][0]["value"][0]
        L = b["geometry"][0]["box"]["max"][0] - b["geometry"][0]["box"]["min"][0]
        Lp, tr = L - dp, d["solver"]["end_time"]
        us, c = t0 * Lp / E, np.sqrt(E / rho)
        p = cl.probes(out, "tip")
        t = p["t"]
        ax.plot(t * 1e3, p["u_x"] / us, label=f"TLSPH dp = {dp:g} m")
        if k == len(runs) - 1:
            n = np.arange(1, 400)
            w = (2 * n - 1) * np.pi * c / (2 * Lp)
            ex = t / tr - (8 / ((2 * n - 1) ** 2 * np.pi ** 2) / (w * tr) * np.sin(np.outer(t, w))).sum(1)
            ax.plot(t * 1e3, ex, "k--", lw=1, label="exact 1D ramp response")
            ax.plot(t * 1e3, t / tr, "k:", lw=1, label="quasi-static t0 L'/E (t/tr)")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("end displacement / (t0 L' / E)")
    ax.set_title("steel bar, linear traction ramp (seed fig. 3)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def perturbed(png, runs):
    out = runs[0]
    d = cl.deck(out)
    u0 = abs(d["bodies"][0]["initial"]["perturb"]["displacement"][1])
    p = cl.probes(out, "kicked")
    e = cl.probes(out, "energy")
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    a1.plot(p["t"] * 1e3, p["u_y"] / u0)
    a1.set_ylabel("kicked particle u_y / u0")
    a1.set_title("perturbed particle under 3 GPa initial tension, TLSPH (seed fig. 11)")
    a1.grid(alpha=0.3)
    for k in ["kinetic", "strain", "total"]:
        a2.plot(e["t"] * 1e3, e[k], label=k)
    a2.set_xlabel("t [ms]")
    a2.set_ylabel("energy [J/m]")
    a2.grid(alpha=0.3)
    a2.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def momentum(png, runs):
    p = cl.probes(runs[0], "momentum")
    P = np.stack([p[k] for k in p if k.startswith("p_")], 1)
    L = np.stack([p[k] for k in p if k.startswith("L_")], 1)
    fig, ax = plt.subplots(figsize=(7, 4))
    step = np.arange(len(p["t"]))
    ax.semilogy(step[1:], np.linalg.norm(P - P[0], axis=1)[1:] / np.linalg.norm(P[0]) + 1e-18, label="|p - p0| / |p0|")
    ax.semilogy(step[1:], np.linalg.norm(L - L[0], axis=1)[1:] / np.linalg.norm(L[0]) + 1e-18, label="|L - L0| / |L0|")
    ax.axhline(1e-12, color="C0", ls=":", lw=1)
    ax.axhline(1e-10, color="C1", ls=":", lw=1)
    ax.set_xlabel("step")
    ax.set_ylabel("relative drift")
    ax.set_title("free spinning + translating body: momentum conservation")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def notched(png, runs):
    out = runs[0]
    last = sorted(glob.glob(os.path.join(out, "snapshots", "*.h5")))[-1]
    with h5py.File(last, "r") as f:
        x = f["strip/position"][:]
        dmg = f["strip/damage"][:]
    b = cl.probes(out, "bonds")
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6))
    sc = a1.scatter(x[:, 0], x[:, 1], c=dmg, s=3, cmap="inferno_r", vmin=0, vmax=1)
    fig.colorbar(sc, ax=a1, label="damage")
    a1.set_aspect("equal")
    a1.set_xlim(-0.01, 0.21)
    a1.set_ylim(-0.01, 0.05)
    away = np.sum((x[:, 0] < -0.01) | (x[:, 0] > 0.21) | (x[:, 1] < -0.01) | (x[:, 1] > 0.05))
    a1.set_title(f"notched strip, final state (deformed; {away} detached particles out of view)")
    a2.plot(b["t"] * 1e3, b["broken"])
    a2.set_xlabel("t [ms]")
    a2.set_ylabel("broken bonds")
    a2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def cantilever(png, runs):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for out in runs:
        d = cl.deck(out)
        p = cl.probes(out, "tip")
        ax.plot(p["t"] * 1e3, p["u_z"], label=f"dp = {d['bodies'][0]['spacing']:.4g} m")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("tip u_z [m]")
    ax.set_title("3D cantilever, v_z = 100 (x/L)^2 m/s: convergence with refinement")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    globals()[sys.argv[1]](sys.argv[2], sys.argv[3:])
