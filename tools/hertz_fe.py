#!/usr/bin/python3
"""Finite-element reference for the Hertz impact (cases/contact/hertz_fe/hertz_fe.edp, FreeFem++).

Runs the axisymmetric linear-elastic impact for each speed and mesh size, takes the contact force
as the momentum's rate over 250 us windows (the penalty's node chatter averages out; the largest
raw penalty sum is printed too), the contact time as first to last step with a penalty force, and
writes one CSV row per run with both against Hertz's quasi-static formulas (Johnson, Contact Mechanics, 1985).
usage: hertz_fe.py OUT.csv [--speeds 0.8 0.2] [--hc 8e-4 4e-4 2e-4] [--pen 1e10]
Needs FreeFem++ (apt-get install freefem++)."""
import argparse
import os
import re
import subprocess
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
EDP = os.path.join(HERE, "..", "cases", "contact", "hertz_fe", "hertz_fe.edp")
R, E, NU, RHO = 0.05, 1.0e6, 0.3, 1000.0   # the deck's values (cases/contact/hertz.yml)


def hertz(v):
    es = E / (1 - NU**2)
    m = RHO * 4 / 3 * np.pi * R**3
    d = (15 * m * v**2 / (16 * es * np.sqrt(R)))**0.4
    return m, d, 4 / 3 * es * np.sqrt(R) * d**1.5, 2.94328 * d / v


def run(v, hc, pen, tmp):
    out = os.path.join(tmp, f"fe_{v}_{hc}.txt")
    r = subprocess.run(["FreeFem++", "-nw", "-v", "0", EDP, "-speed", str(v), "-hc", str(hc),
                        "-pen", str(pen), "-out", out], capture_output=True, text=True, check=True)
    tc = float(re.search(r"t_c ([0-9.eE+-]+)", r.stdout).group(1))
    t, f, p = np.loadtxt(out).T
    n = max(1, int(round(2.5e-4 / (t[1] - t[0]))))
    fm = np.max((p[n:] - p[:-n]) / (t[n:] - t[:-n]))
    m, dh, fh, th = hertz(v)
    return dict(speed=v, hc=hc, pen=pen, delta_over_R=dh / R, F_max=fm, F_max_hertz=fh,
                F_ratio=fm / fh, F_raw_ratio=f.max() / fh, t_c=tc, t_c_hertz=th, t_c_ratio=tc / th,
                rebound=p[-1] / (m * v))  # exit momentum / impact momentum


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("--speeds", type=float, nargs="+", default=[0.8, 0.4, 0.2, 0.1])
    ap.add_argument("--hc", type=float, nargs="+", default=[8e-4, 4e-4, 2e-4])
    ap.add_argument("--pen", type=float, default=1e10)
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for v in a.speeds:
            for hc in a.hc:
                rows.append(run(v, hc, a.pen, tmp))
                r = rows[-1]
                print(f"speed {v} hc {hc}: F_max / Hertz {r['F_ratio']:.4f} (raw {r['F_raw_ratio']:.4f}), "
                      f"t_c / Hertz {r['t_c_ratio']:.4f}, rebound {r['rebound']:.4f}", flush=True)
    keys = list(rows[0])
    with open(a.csv, "w") as fo:
        fo.write("# tools/hertz_fe.py: FreeFem++ axisymmetric linear-elastic impact "
                 "(cases/contact/hertz_fe/hertz_fe.edp) against quasi-static Hertz\n")
        fo.write(",".join(keys) + "\n")
        for r in rows:
            fo.write(",".join(f"{r[k]:.6g}" for k in keys) + "\n")


if __name__ == "__main__":
    main()
