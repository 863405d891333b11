#!/usr/bin/python3
"""tools/plot_contact.py - figures of the contact benchmarks (cases/README.md, issue 4).
usage: tools/plot_contact.py ROOT [--png-dir cases/contact] [--fe FE.txt]
ROOT holds the runs bar_wall, bar_wall_penalty, two_bars, incline, rings, sliding and the Hertz
runs (HERTZ_RUNS) as made by cases/contact/run_all.sh; the Hertz parameters come from each run's
resolved deck. Writes contact_bars.png, contact_friction.png, contact_rings.png,
contact_hertz.png for the runs present; --fe adds the finite-element impact (a series written by
cases/contact/hertz_fe/hertz_fe.edp at the decks' speed: t, penalty force, momentum), its force
the momentum's rate over 250 us as in tools/hertz_fe.py."""
import argparse
import math
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "cases"))
import caselib as cl  # noqa: E402


# Hertz runs of cases/contact/run_all.sh, drawn if present (names of OUT folders under ROOT)
HERTZ_RUNS = ["hertz", "hertz_r20", "hertz_r40", "hertz_shells_linear_r20", "hertz_lattice_r20",
              "hertz_lattice_r40"]


def have(root, n):
    return os.path.exists(os.path.join(root, n, "probes"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("root")
    ap.add_argument("--png-dir", default="cases/contact")
    ap.add_argument("--fe", default=None)
    a = ap.parse_args()
    R = lambda n: os.path.join(a.root, n)  # noqa: E731
    c = math.sqrt(2e11 / (1 - 0.09) / 7800)
    if have(a.root, "bar_wall") and have(a.root, "two_bars"):
        fig, ax = plt.subplots(1, 3, figsize=(15, 4))
        for n, lab in [("bar_wall", "Lagrange multipliers"), ("bar_wall_penalty", "penalty")]:
            if not have(a.root, n):
                continue
            ct, mo = cl.probes(R(n), "contact"), cl.probes(R(n), "momentum")
            ax[0].plot(ct["t"] * 1e3, -ct["f_x"] / 1e6, label=lab)
            ax[1].plot(mo["t"] * 1e3, mo["p_x"] / (7800 * 0.5 * 0.05), label=lab)
        T = 2 * 0.5 / c
        ax[0].plot([0, T * 1e3, T * 1e3], [7800 * c * 0.05 / 1e6] * 2 + [0], "k--", lw=1,
                   label="1D: rho c v0 H for 2L/c")
        ax[0].set_ylabel("wall force [MN/m]")
        ax[1].set_ylabel("mean velocity / v0")
        for k in (0, 1):
            ax[k].set_xlabel("t [ms]")
            ax[k].legend(fontsize=8)
            ax[k].grid(alpha=0.3)
        ax[0].set_title("strip on a rigid wall")
        ax[1].set_title("strip on a rigid wall")
        for n, lab in [("two_bars", "same spacing"), ("redundant", "striker dp/4")]:
            if not have(a.root, n):
                continue
            s, tg = cl.probes(R(n), "striker"), cl.probes(R(n), "target")
            m = 7800 * 0.25 * 0.025
            ax[2].plot(s["t"] * 1e3, s["p_x"] / m, label=f"striker ({lab})")
            ax[2].plot(tg["t"] * 1e3, tg["p_x"] / m, "--", label=f"target ({lab})")
        ax[2].axvline(2 * 0.25 / c * 1e3, color="k", lw=0.8)
        ax[2].set_title("two strips, one at rest (line: 2L/c)")
        ax[2].set_xlabel("t [ms]")
        ax[2].set_ylabel("mean velocity / v0")
        ax[2].legend(fontsize=8)
        ax[2].grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(a.png_dir, "contact_bars.png"), dpi=100)
    if have(a.root, "incline"):
        fig, ax = plt.subplots(figsize=(7, 4))
        for n, mu in [("incline", 0.3), ("incline_stick", 0.7)]:
            if not have(a.root, n):
                continue
            mo = cl.probes(R(n), "momentum")
            ax.plot(mo["t"], mo["p_x"] / (1000 * 0.1 * 0.02), label=f"mu = {mu}")
        t = np.linspace(0, 0.2, 50)
        ax.plot(t, 9.81 * (0.5 - 0.3 * math.sqrt(3) / 2) * t, "k--", lw=1,
                label="g (sin - mu cos) t, mu = 0.3")
        if have(a.root, "sliding"):
            mo = cl.probes(R("sliding"), "momentum")
            ax.plot(mo["t"], mo["p_x"] / (1000 * 0.1 * 0.02), label="frictionless on particles")
            ax.plot(t, 4.905 * t, ":", color="gray", label="g sin t (frictionless)")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("block velocity along the incline [m/s]")
        ax.set_title("block on a 30 deg incline")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(a.png_dir, "contact_friction.png"), dpi=100)
    if have(a.root, "rings"):
        fig, ax = plt.subplots(1, 2, figsize=(11, 4))
        ml, el, er = (cl.probes(R("rings"), n) for n in ("momentum_left", "energy_left",
                                                          "energy_right"))
        ax[0].plot(ml["t"] * 1e3, ml["p_x"] / ml["p_x"][0], label="left ring p_x / p0")
        ax[0].set_xlabel("t [ms]")
        ax[0].legend()
        ax[0].grid(alpha=0.3)
        for k, lab in [("kinetic", "kinetic"), ("strain", "strain"), ("total", "total")]:
            ax[1].plot(el["t"] * 1e3, el[k] + er[k], label=lab)
        ax[1].set_xlabel("t [ms]")
        ax[1].set_ylabel("energy [J/m]")
        ax[1].legend()
        ax[1].grid(alpha=0.3)
        fig.suptitle("colliding rubber rings, TLSPH + LM contact")
        fig.tight_layout()
        fig.savefig(os.path.join(a.png_dir, "contact_rings.png"), dpi=100)
    hz_runs = [n for n in HERTZ_RUNS if have(a.root, n)]
    if hz_runs:
        # Hertz's parameters from each run's resolved deck (caselib.hertz, as check_hertz.py);
        # right: the force against the approach of the centre of mass (momentum probe / m)
        fig, ax = plt.subplots(1, 2, figsize=(13, 4.8))
        for n in hz_runs:
            d = cl.deck(R(n))
            hz = cl.hertz(d)
            b = d["bodies"][0]
            ct, mo = cl.probes(R(n), "contact"), cl.probes(R(n), "momentum")
            t0, t1, _ = cl.contact_span(ct)
            fmax = np.max(np.abs(ct["f_z"]))
            pk = b["geometry"][0]["sphere"].get("packing", "lattice")
            grad = b.get("gradient", "linear")
            lab = (f"{pk}, {grad}, R/{hz['R'] / b['spacing']:.0f}: F_max "
                   f"{fmax / hz['F_max'] - 1:+.1%}, t_c {(t1 - t0) / hz['t_c'] - 1:+.1%}")
            line, = ax[0].plot(ct["t"] * 1e3, ct["f_z"], lw=1.2, label=lab)
            vz = mo["p_z"] / hz["m"]
            app = -np.concatenate([[0], np.cumsum(0.5 * (vz[1:] + vz[:-1]) * np.diff(mo["t"]))])
            sel = mo["t"] <= t1
            ax[1].plot(app[sel] * 1e3, np.interp(mo["t"][sel], ct["t"], ct["f_z"]), lw=1.2,
                       color=line.get_color())
        # quasi-static Hertz history: delta(t) from m delta'' = -k delta^1.5
        k, m, v, tc = hz["k"], hz["m"], hz["v"], hz["t_c"]
        dt = tc / 4000
        tt, dd, vv = [0.0], [0.0], v
        while dd[-1] >= 0 and tt[-1] < 2 * tc:
            vv -= k * max(dd[-1], 0) ** 1.5 / m * dt
            dd.append(dd[-1] + vv * dt)
            tt.append(tt[-1] + dt)
        dd = np.maximum(np.array(dd), 0)
        ax[0].plot(np.array(tt) * 1e3, k * dd ** 1.5, "k--",
                   label=f"Hertz (quasi-static): {hz['F_max']:.1f} N, {tc * 1e3:.2f} ms")
        if a.fe:
            ft, _, fp = np.loadtxt(a.fe).T
            nw = max(1, int(round(2.5e-4 / (ft[1] - ft[0]))))
            tm = 0.5 * (ft[nw:] + ft[:-nw])
            fF = (fp[nw:] - fp[:-nw]) / (ft[nw:] - ft[:-nw])
            ax[0].plot(tm * 1e3, fF, "k-", lw=0.9,
                       label=f"finite elements (linear elastic): {fF.max():.1f} N "
                             f"({fF.max() / hz['F_max'] - 1:+.1%})")
            fapp = -np.concatenate([[0], np.cumsum(0.5 * (fp[1:] + fp[:-1]) / hz["m"] * np.diff(ft))])
            sel = (tm <= tm[np.argmax(fF)] * 2) & (fF > 0)
            ax[1].plot(np.interp(tm[sel], ft, fapp) * 1e3, fF[sel], "k-", lw=0.9,
                       label="finite elements")
        de = np.linspace(0, hz["delta_max"], 100)
        ax[1].plot(de * 1e3, k * de ** 1.5, "k--", label="Hertz: 4/3 E* R^0.5 delta^1.5")
        ax[0].set_xlabel("t [ms]")
        ax[0].set_ylabel("contact force [N]")
        ax[0].set_title(f"elastic sphere on a rigid plane (R = {hz['R']} m, v = {v} m/s)")
        ax[1].set_xlabel("approach of the centre of mass [mm] (until the contact ends)")
        ax[1].set_ylabel("contact force [N]")
        ax[1].set_title("force against approach")
        for q in ax:
            q.legend(fontsize=7)
            q.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(a.png_dir, "contact_hertz.png"), dpi=100)

if __name__ == "__main__":
    main()
