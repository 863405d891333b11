#!/usr/bin/python3
"""tools/plot_coupled.py - figures of the fluid-structure coupling cases (cases/README.md).
usage: tools/plot_coupled.py gate|plate|obstacle OUT [OUT2 ...] [--labels "a;b"] [--png FILE]
       [--ylim LO,HI (plate, um)]
gate:  the free end's u_x and u_y against time with the experiment (Antoci et al. 2007) and the
       published numerical curves (cases/elastic_gate/reference/); every run OUT is one line.
obstacle: the top's u_x against time with the published numerical curves
       (cases/elastic_obstacle/reference/).
plate: the mid-span deflection against time with the static solution q L^4 / (384 D) read from
       the resolved deck (self-weight included), and the fluid force on the plate over the
       column's weight."""
import argparse
import glob
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "cases"))
import caselib as cl  # noqa: E402

REF = os.path.join(HERE, "..", "cases", "elastic_gate", "reference")


def gate(runs, labels, png):
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    names = {"khayyer_2018_isph_sph": "Khayyer et al. 2018 (ISPH-SPH)",
             "yang_2012_sph_fem": "Yang et al. 2012 (SPH-FEM)",
             "ng_2020_sph_vcpm_alpha_1": "Ng et al. 2020 (SPH-VCPM)"}
    for k, comp in enumerate(["x", "y"]):
        for key, lab in names.items():
            f = glob.glob(os.path.join(REF, f"*_{comp}_displacement_{key}.csv"))
            if f:
                d = np.loadtxt(f[0], delimiter=",")
                ax[k].plot(d[:, 0], d[:, 1] * 1e3, "--", lw=1, label=lab)
        f = glob.glob(os.path.join(REF, f"*_{comp}_displacement_antoci_2007_experiment.csv"))
        d = np.loadtxt(f[0], delimiter=",")
        ax[k].plot(d[:, 0], d[:, 1] * 1e3, "ko", label="experiment (Antoci et al. 2007)")
        for out, lab in zip(runs, labels):
            tip = cl.probes(out, "tip")
            ax[k].plot(tip["t"], tip["u_" + comp] * 1e3, lw=2, label=lab)
        ax[k].set_xlabel("t [s]")
        ax[k].set_ylabel(f"free-end u_{comp} [mm]")
        ax[k].grid(alpha=0.3)
    ax[0].legend(fontsize=8)
    ax[0].set_title("dam break through an elastic gate: horizontal")
    ax[1].set_title("vertical (upward)")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")


def obstacle(runs, labels, png):
    ref = os.path.join(HERE, "..", "cases", "elastic_obstacle", "reference")
    names = {"idelsohn_2008_pfrem": "Idelsohn et al. 2008 (PFEM)",
             "bogaers_2016_qn_ls": "Bogaers et al. 2016 (QN-LS)",
             "liu_2013_sph": "Liu et al. 2013 (SPH)",
             "sun_2019_mps_dem": "Sun et al. 2019 (MPS-DEM)"}
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for key, lab in names.items():
        f = glob.glob(os.path.join(ref, f"*_x_displacement_{key}.csv"))
        if f:
            d = np.loadtxt(f[0], delimiter=",")
            ax.plot(d[:, 0], d[:, 1] * 1e3, "--", lw=1, label=lab)
    for out, lab in zip(runs, labels):
        tip = cl.probes(out, "tip")
        ax.plot(tip["t"], tip["u_x"] * 1e3, lw=2, label=lab)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("top u_x [mm]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("dam break on an elastic obstacle (Walhorn et al. 2005)")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")


def plate(runs, labels, png, ylim=None):
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    w = None
    for out, lab in zip(runs, labels):
        d = cl.deck(out)
        g = abs(d["gravity"][1])
        fl = [b for b in d["bodies"] if b.get("kind") == "fluid"][0]
        so = [b for b in d["bodies"] if b.get("kind", "tlsph_solid") == "tlsph_solid"][0]
        mat = so["material"]
        box, fbox = so["geometry"][0]["box"], fl["geometry"][0]["box"]
        t = box["max"][1] - box["min"][1]
        L, H = fbox["max"][0] - fbox["min"][0], fbox["max"][1] - fbox["min"][1]
        D = mat["young"] * t ** 3 / (12 * (1 - mat["poisson"] ** 2))
        w = g * (fl["material"]["density"] * H + mat["density"] * t) * L ** 4 / (384 * D)
        mid, cp = cl.probes(out, "mid"), cl.probes(out, "coupling")
        m = cl.probes(out, "mass")["mass"][0]
        ax[0].plot(mid["t"], -mid["u_y"] * 1e6, lw=1, label=lab)
        ax[1].plot(cp["t"], -cp["f_y"] / (g * m), lw=1, label=lab)
    ax[0].axhline(w * 1e6, color="k", ls="--", label="q L^4 / (384 D)")
    ax[0].axhspan(0.95 * w * 1e6, 1.05 * w * 1e6, color="k", alpha=0.08, label="5 % band")
    # the continuum (plane strain, face-clamped, cases/hydrostatic_plate/plate_fe.edp)
    ax[0].axhline(1.0300 * w * 1e6, color="tab:gray", ls=":", label="finite elements (1.030)")
    ax[0].set_ylabel("mid-span deflection [um]")
    ax[0].set_ylim(*(ylim or (0.7 * w * 1e6, 1.4 * w * 1e6)))  # (the first ringing goes beyond)
    ax[1].axhline(1, color="k", ls="--", label="column weight")
    ax[1].set_ylabel("fluid force on the plate / fluid weight")
    for a in ax:
        a.set_xlabel("t [s]")
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    ax[0].set_title("hydrostatic water column on an elastic plate")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", choices=["gate", "plate", "obstacle"])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--labels", default=None, help="labels separated by ;")
    ap.add_argument("--png", default=None)
    ap.add_argument("--ylim", default=None, help="plate: the deflection axis LO,HI [um]")
    a = ap.parse_args()
    labels = a.labels.split(";") if a.labels else ["sphfsi " + os.path.basename(r.rstrip("/"))
                                                    for r in a.runs]
    png = a.png or os.path.join(a.runs[0], f"{a.case}.png")
    if a.case == "plate":
        plate(a.runs, labels, png, [float(v) for v in a.ylim.split(",")] if a.ylim else None)
    else:
        {"gate": gate, "obstacle": obstacle}[a.case](a.runs, labels, png)


if __name__ == "__main__":
    main()
