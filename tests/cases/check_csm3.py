#!/usr/bin/python3
"""Turek & Hron's CSM3 (cases/csm3, cases/README.md csm3): an elastic flag on a rigid cylinder
swinging under gravity, point A's displacement against FeatFlow's finite elements
(cases/csm3/reference: mesh level 4, time step 0.005 s).

From the run's tip probe (point A) over the run: the minima of u_y (the flag's lowest positions,
found at least 0.3 s apart) and u_x at them. Asserted, each within --tol (3 %) of the same
quantity of the reference over the same time: u_y at the first minimum (-0.1296 m at 0.455 s);
the half period, from the first downward to the next upward crossing of the level halfway between
the reference's extremes (2 x 0.4575 s); and, when the run holds two minima, the period between
them (0.915 s). u_x at the first minimum (-0.0293 m) and the second minimum's u_y are printed. The energy balance (kinetic + strain + hourglass - work of
gravity) stays within --energy-tol (1 %) of the largest kinetic energy.
usage: check_csm3.py OUT [--tol 0.03] [--energy-tol 0.01]
"""
import argparse
import os

import numpy as np

import caselib as cl

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--tol", type=float, default=0.03)
ap.add_argument("--energy-tol", type=float, default=0.01)
a = ap.parse_args()

ref = np.genfromtxt(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases",
                                 "csm3", "reference", "featflow_csm3_l4_t0p005.csv"),
                    delimiter=",", names=True)


def minima(t, y, gap):
    """Times and indices of the local minima of y at least @gap apart (the lowest in each run)."""
    idx = [i for i in range(1, len(y) - 1) if y[i] <= y[i - 1] and y[i] < y[i + 1]]
    out = []
    for i in idx:
        if out and t[i] - t[out[-1]] < gap:
            if y[i] < y[out[-1]]:
                out[-1] = i
        else:
            out.append(i)
    return out


d = cl.deck(a.out)
b = d["bodies"][0]
tip = cl.probes(a.out, "tip")
t, ux, uy = tip["t"], tip["u_x"], tip["u_y"]
end = t[-1]
keep = ref["time"] <= end + 1e-9
rt, rux, ruy = ref["time"][keep], ref["Ux"][keep], ref["Uy"][keep]
mi, rmi = minima(t, uy, 0.3), minima(rt, ruy, 0.3)
print(f"info: dp = {b['spacing']} m ({0.02 / b['spacing']:.3g} particles through the flag), "
      f"h_factor {b['h_factor']}, gradient {b.get('gradient')}, hourglass {b['hourglass']}; "
      f"run to {end:.3f} s")
print("info: u_y minima " + ", ".join(f"{uy[i]:.5f} m at {t[i]:.3f} s" for i in mi)
      + "; reference " + ", ".join(f"{ruy[i]:.5f} m at {rt[i]:.3f} s" for i in rmi))
cl.check("u_y of point A at its first minimum / the reference's", uy[mi[0]] / ruy[rmi[0]] if mi
         else float("nan"), bool(mi) and abs(uy[mi[0]] / ruy[rmi[0]] - 1) <= a.tol,
         f"1 within {a.tol:g}")
if mi:
    print(f"info: its time {t[mi[0]]:.4f} s, the reference's {rt[rmi[0]]:.4f} s")
    print(f"info: u_x of point A there {ux[mi[0]]:.5f} m = {ux[mi[0]] / rux[rmi[0]]:.4f} of the "
          f"reference's (not asserted: cases/README.md csm3, what falls short)")
level = 0.5 * (ruy.min() + ruy.max())


def half_period(t, y):
    """Time from the first downward crossing of @level to the next upward one (interpolated)."""
    dn = np.nonzero((y[:-1] > level) & (y[1:] <= level))[0]
    if not len(dn):
        return float("nan")
    up = np.nonzero((y[:-1] < level) & (y[1:] >= level) & (np.arange(len(y) - 1) > dn[0]))[0]
    if not len(up):
        return float("nan")

    def at(i):
        return t[i] + (level - y[i]) * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
    return at(up[0]) - at(dn[0])


Th, Thr = half_period(t, uy), half_period(rt, ruy)
cl.check(f"half period, u_y crossing {level:.4f} m down then up, / the reference's {Thr:.4f} s",
         Th / Thr, abs(Th / Thr - 1) <= a.tol, f"1 within {a.tol:g}")
if len(rmi) >= 2:
    T = t[mi[1]] - t[mi[0]] if len(mi) >= 2 else float("nan")
    Tr = rt[rmi[1]] - rt[rmi[0]]
    cl.check(f"period from the first two u_y minima / the reference's {Tr:.3f} s", T / Tr,
             len(mi) >= 2 and abs(T / Tr - 1) <= a.tol, f"1 within {a.tol:g}")
    if len(mi) >= 2:
        print(f"info: second minimum u_y {uy[mi[1]]:.5f} m = {uy[mi[1]] / ruy[rmi[1]]:.4f} of the "
              f"reference's")
en = cl.probes(a.out, "energy")
Kmax = float(np.max(en["kinetic"]))
bal = en["total"] - en["total"][0]
drift = float(np.max(np.abs(bal)) / Kmax)
cl.check("energy balance, max |E_total(t) - E_total(0)| / max E_kinetic", drift,
         drift <= a.energy_tol, f"<= {a.energy_tol:g}")
cl.done()
