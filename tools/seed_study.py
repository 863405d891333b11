#!/usr/bin/python3
"""tools/seed_study.py - figures and table of the seed study from the runs of
cases/seed_study/run_study.sh (docs/seed_study.md).
usage: tools/seed_study.py OUT [--png-dir cases/seed_study]
Writes seed_fig3_bar.png, seed_fig5_11_perturbed.png, seed_fig8_plate.png, seed_fig10_large.png
and prints (and writes OUT/table.md) one line per run with its measured numbers."""
import argparse
import glob
import os

import sys

import h5py
import matplotlib
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "cases"))
import caselib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def probes(run, name):
    f = os.path.join(run, "probes", name + ".csv")
    return np.genfromtxt(f, delimiter=",", names=True) if os.path.exists(f) else None


def deck(run):
    return caselib.deck(run)


def bar_numbers(run):
    d = deck(run)
    b = d["bodies"][0]
    dp = b["spacing"]
    L = b["geometry"][0]["box"]["max"][0] - b["geometry"][0]["box"]["min"][0]
    E = b["material"]["young"]
    if d["dimension"] == 2:  # plane-strain strip, lateral edges free
        E /= 1 - b["material"]["poisson"] ** 2
    us = b["loads"][0]["value"][0] * (L - dp) / E
    tr = d["solver"]["end_time"]
    p = probes(run, "tip")
    t, u = p["t"], p["u_x"]
    m = t >= 0.5 * tr
    A = np.dot(u[m], t[m] / tr) / np.dot(t[m] / tr, t[m] / tr) / us
    bo = probes(run, "bonds")
    smax = np.max(bo["max_stretch"]) if bo is not None else float("nan")
    nb = int(np.max(bo["broken"])) if bo is not None else 0
    return dict(t=t / tr, u=u / us, A=A, end=u[-1] / us, smax=smax, broken=nb, dp=dp)


def bar_row(name, run, r):
    """The table row of bar run @name (folder @run, numbers @r from bar_numbers)."""
    return (f"| {name} | {label(run)} | dp {r['dp']} | A = {r['A']:.4f}, u(tr)/u_s = "
            f"{r['end']:.4f}, max stretch {r['smax']:.3g}, pairs > crit {r['broken']} |")


def peaks(t, u):
    k = np.where((u[1:-1] > u[:-2]) & (u[1:-1] >= u[2:]) & (u[1:-1] > 0.1 * np.max(u)))[0] + 1
    return t[k], u[k]


def label(run):
    d = deck(run)
    b = d["bodies"][0]
    kind = b.get("kind", "tlsph_solid")
    if kind == "ul_solid":
        s = b.get("stabilisation", {}).get("type", "none")
        extra = ""
        if s == "conservative_smoothing":
            extra = f" alpha {b['stabilisation']['alpha']}"
        if s == "artificial_stress":
            extra = f" eta {b['stabilisation']['eta']}"
        if b.get("stabilisation", {}).get("corrected_gradient", False):
            extra += " + corrected gradient"
        av = b.get("viscosity", {}).get("alpha", 0)
        return f"UL {s.replace('_', ' ')}{extra}" + (f", AV {av}" if av else "")
    return "TLSPH"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--png-dir", default="cases/seed_study")
    a = ap.parse_args()
    R = lambda n: os.path.join(a.out, n)  # noqa: E731
    have = lambda n: os.path.exists(os.path.join(R(n), "probes"))  # noqa: E731
    rows = []

    # fig. 3/4 and 7: bar
    fig, ax = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for k, (suffix, title) in enumerate([("", "dp = 0.02 m (5 across)"),
                                         ("_fine", "dp = 0.01 m (10 across)")]):
        for n in ["bar_tlsph", "bar_ul_none", "bar_ul_cs", "bar_ul_as", "bar_ul_cg", "bar_ul_sp"]:
            if not have(n + suffix):
                continue
            r = bar_numbers(R(n + suffix))
            ax[k].plot(r["t"], r["u"], label=label(R(n + suffix)))
            rows.append(bar_row(n + suffix, R(n + suffix), r))
        ax[k].plot([0, 1], [0, 1], "k--", lw=1, label="quasi-static t0 L'/E t/tr")
        ax[k].set_title(title)
        ax[k].set_xlabel("t / tr")
        ax[k].grid(alpha=0.3)
    ax[0].set_ylabel("end displacement / (t0 L' / E)")
    ax[0].legend(fontsize=8)
    ax[1].legend(fontsize=8)
    fig.suptitle("seed fig. 3/4, 7: steel bar under a linear traction ramp")
    fig.tight_layout()
    fig.savefig(os.path.join(a.png_dir, "seed_fig3_bar.png"), dpi=110)

    # fig. 3 at 20 across: plain UL on the 3D bar, dp = 0.005 (80,000 particles, 2 ranks)
    if have("bar_ul_none_xfine"):
        r = bar_numbers(R("bar_ul_none_xfine"))
        fig, ax = plt.subplots(1, 2, figsize=(11, 4))
        ax[0].plot(r["t"], r["u"], label=f"UL none, dp 0.005: u(tr)/u_s = {r['end']:.1f}")
        ax[0].plot([0, 1], [0, 1], "k--", lw=1, label="quasi-static t0 L'/E t/tr")
        ax[0].set_ylabel("end displacement / (t0 L' / E)")
        bo = probes(R("bar_ul_none_xfine"), "bonds")
        tr = deck(R("bar_ul_none_xfine"))["solver"]["end_time"]
        ax[1].plot(bo["t"] / tr, bo["max_stretch"], label="largest stretch of the initial pairs")
        ax[1].axhline(0.5, color="r", lw=1, ls=":", label="fracture threshold 0.5")
        ax[1].set_ylabel("stretch")
        for k in range(2):
            ax[k].set_xlabel("t / tr")
            ax[k].grid(alpha=0.3)
            ax[k].legend(fontsize=8)
        fig.suptitle("seed fig. 3: 3D steel bar, plain UL at 20 particles across")
        fig.tight_layout()
        fig.savefig(os.path.join(a.png_dir, "seed_fig3_bar_20across.png"), dpi=110)
        rows.append(bar_row("bar_ul_none_xfine", R("bar_ul_none_xfine"), r))

    # fig. 7: conservative smoothing on the corrected-gradient UL, 3D bar and plane-strain strip
    # at 10 across (the instability's resolution)
    sets = [(["bar_ul_cg_fine", "bar_ul_cgcs_fine"], "3D bar, dp = 0.01 m (10 across)"),
            (["bar_ul_none_2d", "bar_ul_cs_2d", "bar_ul_cg_2d", "bar_ul_cgcs_2d"],
             "plane-strain strip, dp = 0.01 m (10 across)")]
    if any(have(n) for ns, _ in sets for n in ns):
        fig, ax = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
        for k, (names, title) in enumerate(sets):
            for n in names:
                if not have(n):
                    continue
                r = bar_numbers(R(n))
                ax[k].plot(r["t"], r["u"], label=f"{label(R(n))}: A = {r['A']:.3f}")
                if not any(row.startswith(f"| {n} |") for row in rows):
                    rows.append(bar_row(n, R(n), r))
            ax[k].plot([0, 1], [0, 1], "k--", lw=1, label="quasi-static")
            ax[k].set_title(title)
            ax[k].set_xlabel("t / tr")
            ax[k].grid(alpha=0.3)
            ax[k].legend(fontsize=8)
        ax[0].set_ylabel("end displacement / (t0 L' / E), E' in 2D")
        ax[0].set_ylim(0, 4)
        fig.suptitle("seed fig. 7: conservative smoothing on the corrected-gradient UL solid")
        fig.tight_layout()
        fig.savefig(os.path.join(a.png_dir, "seed_fig7_bar.png"), dpi=110)

    # fig. 5 and 11: perturbed particle
    fig, ax = plt.subplots(figsize=(7, 4))
    for n in ["pert_ul_tension", "pert_ul_compression", "pert_ul_sp_tension",
              "pert_ul_sp_compression", "pert_tlsph_tension", "pert_tlsph_compression"]:
        if not have(n):
            continue
        d = deck(R(n))
        u0 = abs(d["bodies"][0]["initial"]["perturb"]["displacement"][1])
        p = probes(R(n), "kicked")
        e = probes(R(n), "energy")
        ax.semilogy(p["t"] * 1e3, np.abs(p["u_y"]) / u0 + 1e-6, label=n.replace("pert_", ""),
                    lw=1)
        g = np.max(np.abs(p["u_y"][1:])) / u0
        late = np.max(np.abs(p["u_y"][p["t"] >= 0.5 * p["t"][-1]])) / u0
        drift = np.max(np.abs(e["total"] - e["total"][0])) / abs(e["total"][0])
        rows.append(f"| {n} | {label(R(n))} | dp 0.005 | max |u_y|/u0 = {g:.3g}, last half "
                    f"{late:.3g}, max |E - E0|/E0 = {drift:.3g} |")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("|u_y| / u0 of the kicked particle")
    ax.set_title("seed fig. 5 / 11: one perturbed particle, initial stress +-3 GPa")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(os.path.join(a.png_dir, "seed_fig5_11_perturbed.png"), dpi=110)

    # fig. 8: small-amplitude plate
    fig, ax = plt.subplots(figsize=(8, 4))
    for n in ["plate_tlsph", "plate_ul_none", "plate_ul_cs"]:
        if not have(n):
            continue
        p = probes(R(n), "tip")
        ax.plot(p["t"], p["u_y"] * 1e3, label=label(R(n)))
        tp, up = peaks(p["t"], p["u_y"])
        ratio = up[-1] / up[0] if len(up) >= 2 else float("nan")
        rows.append(f"| {n} | {label(R(n))} | dp 0.002, h 1.3 dp | {len(up)} positive tip peaks,"
                    f" last/first = {ratio:.4f} (t {tp[-1] if len(tp) else 0:.3f} s) |")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("tip u_y [mm]")
    ax.set_title("seed fig. 8: free bending, V_f = 0.001 (dp = H/10, h = 1.3 dp)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(a.png_dir, "seed_fig8_plate.png"), dpi=110)

    # fig. 10 and section 3.3: large bending
    large = ["large_tlsph", "large_ul_none", "large_ul_none_av", "large_ul_sp",
             "large_ul_as03_noav"] + \
        [f"large_ul_as{e}_dp{dp}" for dp in ("002", "004") for e in ("03", "05", "08")]
    for n in large:
        if not have(n):
            continue
        bo = probes(R(n), "bonds")
        br = bo["broken"]
        first = bo["t"][np.argmax(br > 0)] if np.max(br) > 0 else float("nan")
        log = open(R(n) + ".log").read() if os.path.exists(R(n) + ".log") else ""
        fail = [ln for ln in log.splitlines() if ln.startswith("numerical failure")]
        stop = " (stopped: " + fail[0][19:110] + ")" if fail else ""
        dp = deck(R(n))["bodies"][0]["spacing"]
        rows.append(f"| {n} | {label(R(n))} | dp {dp} | to t = {bo['t'][-1]:.3f} s: pairs > 0.5 "
                    f"stretch max {int(np.max(br))} (first at t = {first:.4g} s), largest "
                    f"stretch {np.max(bo['max_stretch']):.3g}{stop} |")
    show = [n for n in ["large_tlsph", "large_ul_none", "large_ul_as03_dp002"] if have(n)]
    times = [0.05, 0.125, 0.2]
    if show:
        fig, ax = plt.subplots(len(show), len(times), figsize=(12, 3.2 * len(show)),
                               squeeze=False)
        for i, n in enumerate(show):
            snaps = sorted(glob.glob(os.path.join(R(n), "snapshots", "*.h5")))
            st = []
            for s in snaps:
                with h5py.File(s, "r") as f:
                    st.append((f.attrs["time"], s))
            for j, tt in enumerate(times):
                if not st:
                    continue
                ts, s = min(st, key=lambda q: abs(q[0] - tt))
                with h5py.File(s, "r") as f:
                    g = f[list(f.keys())[0]]
                    x, vm = g["position"][:], g["von_mises"][:]
                ax[i][j].scatter(x[:, 0], x[:, 1], s=1, c=vm, cmap="viridis")
                ax[i][j].set_aspect("equal")
                ax[i][j].set_xlim(-0.06, 0.22)
                ax[i][j].set_ylim(-0.2, 0.25)
                ax[i][j].set_title(f"{label(R(n))}, t = {ts:.3f} s", fontsize=9)
        fig.suptitle("seed fig. 10 / section 3.3: large bending V_f = 0.05 (colour: von Mises)")
        fig.tight_layout()
        fig.savefig(os.path.join(a.png_dir, "seed_fig10_large.png"), dpi=100)

    table = "| run | model | resolution | measured |\n|---|---|---|---|\n" + "\n".join(rows)
    print(table)
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write(table + "\n")


if __name__ == "__main__":
    main()
