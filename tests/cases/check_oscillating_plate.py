#!/usr/bin/python3
"""Oscillating cantilever plate (Gray, Monaghan & Swift 2001; cases/README.md).

Everything is taken from the run's resolved deck: E, nu, rho of body 0, the plate box
(thickness H = y extent), the clamp (x_c = x max of the region of the first constraint), the free
length L = x max of the plate - x_c, and V_f from the initial v_y expression (its value at the tip,
x = x_c + L, is V_f c0 with c0 = sqrt(K / rho)).

--mode period (small amplitude, default deck V_f = 0.001):
  T from the first 6 zero crossings of the tip u_y (3 periods; linear interpolation between
  probe rows, least-squares slope of crossing time vs index); asserts |T / T_thin - 1| <= --tol
  (3 %), T_thin = 2 pi / omega, omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), k = 1.875 / L; and the
  3rd positive peak of u_y (parabolic interpolation) >= --min-amp (95 %) of the first.
--mode stability (large amplitude V_f = 0.05):
  asserts no broken bond (bonds probe, critical_stretch > 0 needed), all tip values finite, tip
  |u_y| <= --max-tip x L over the run (1: an inextensible cantilever's tip cannot move further;
  the healthy run reaches 0.55 L) and no later peak above the first by more than 5 %, and
  max_t |E_total(t) - E_total(0)| / E_kinetic(0) <= --energy-tol; reports max bond stretch.
Both modes print every measured number (period from extrema too, energy drift, amplitudes) and,
if scipy is present, the 2D plane-strain continuum period (tools/plate_modes.py) for reference.
Both modes first assert that the lattice fits the plate box (box / spacing integer in x and y),
else the tip overhangs and L is not the free length.
usage: check_oscillating_plate.py OUT [--mode period|stability] [--tol 0.03] [--min-amp 0.95]
                                      [--energy-tol 0.001] [--max-tip 1.0]
"""
import argparse
import math
import os
import sys

import numpy as np

import caselib as cl

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import plate_modes  # noqa: E402


def deck_expr(expr, x, y=0.0, z=0.0, t=0.0):
    """Evaluate an expression of the deck (docs/deck.md; the functions the case uses)."""
    ns = {n: getattr(math, n) for n in ("sin", "cos", "tan", "sinh", "cosh", "tanh", "exp",
                                         "sqrt", "log")}
    ns.update(abs=abs, step=lambda s: 0.0 if s < 0 else 1.0, x=x, y=y, z=z, t=t)
    return float(eval(str(expr).replace("^", "**"), {"__builtins__": {}}, ns))


def half_cycle_peaks(t, u, tc):
    """(time, value) of the extremum of u in each half-cycle [0, tc0], [tc0, tc1], ... (the last
    one only if closed by a crossing), refined by a parabola through the 3 rows around it."""
    bounds = np.concatenate(([0.0], tc))
    out = []
    for lo, hi in zip(bounds[:-1], bounds[1:]):
        idx = np.where((t > lo) & (t < hi))[0]
        if len(idx) < 3:
            continue
        i = idx[np.argmax(np.abs(u[idx]))]
        if i == 0 or i == len(u) - 1:
            continue
        a, b, c = u[i - 1], u[i], u[i + 1]
        den = a - 2 * b + c
        d = 0.5 * (a - c) / den if den != 0 else 0.0
        out.append((t[i] + d * (t[i + 1] - t[i]), b - 0.25 * (a - c) * d))
    return out


ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--mode", choices=["period", "stability"], default="period")
ap.add_argument("--tol", type=float, default=0.03)
ap.add_argument("--min-amp", type=float, default=0.95)
ap.add_argument("--energy-tol", type=float, default=1e-3)
ap.add_argument("--max-tip", type=float, default=1.0)
a = ap.parse_args()

d = cl.deck(a.out)
b = d["bodies"][0]
box = b["geometry"][0]["box"]
E, nu, rho, H, L, xc = cl.cantilever(d)
K = E / (3 * (1 - 2 * nu))
c0 = math.sqrt(K / rho)
Vf = deck_expr(b["initial"]["velocity"][1], xc + L) / c0
T_thin = plate_modes.thin_plate_period(L, H, E, nu, rho)
omega = 2 * math.pi / T_thin
print(f"info: dp = {b['spacing']} m, h_factor = {b['h_factor']}, kernel = {b['kernel']}, "
      f"hourglass = {b['hourglass']}, integrator = {d['solver']['integrator']}")
print(f"info: L = {L:.6g} m, H = {H:.6g} m, E = {E:.6g} Pa, nu = {nu:.6g}, rho = {rho:.6g}, "
      f"c0 = sqrt(K/rho) = {c0:.6g} m/s, V_f = {Vf:.6g} (tip v0 = {Vf * c0:.6g} m/s)")
print(f"info: thin-plate T = {T_thin:.6f} s, linear amplitude V_f c0 / omega = "
      f"{Vf * c0 / omega:.6g} m")
try:
    T_fe = plate_modes.fe_period(L, H, E, nu, rho)
    print(f"info: 2D plane-strain continuum (Q9 FE 160x16) T = {T_fe:.6f} s "
          f"({100 * (T_fe / T_thin - 1):+.3f} % vs thin plate)")
except ImportError:
    T_fe = None

tip = cl.probes(a.out, "tip")
t, u = tip["t"], tip["u_y"]
finite = bool(np.all(np.isfinite(u)) and np.all(np.isfinite(tip["u_x"])))
tc = cl.zero_crossings(t, u, 0.1 * T_thin)
n_cross = min(len(tc), 6)
T = cl.crossing_period(tc, 6)
ext = half_cycle_peaks(t, u, tc)
maxima = [e for e in ext if e[1] > 0]
minima = [e for e in ext if e[1] < 0]
ne = min(len(ext), 6)
T_ext = 2 * np.polyfit(np.arange(ne), [e[0] for e in ext[:ne]], 1)[0] if ne >= 2 else float("nan")
print(f"info: tip zero crossings used = {n_cross} at t = " + ", ".join(f"{x:.5f}" for x in tc[:6]))
print(f"info: period from extrema ({ne}) = {T_ext:.6f} s ({100 * (T_ext / T_thin - 1):+.3f} %)")
if T_fe:
    print(f"info: T_sph / T_fe - 1 = {100 * (T / T_fe - 1):+.3f} %")
for k, (tm, um) in enumerate(maxima[:4]):
    print(f"info: positive peak {k + 1}: t = {tm:.5f} s, u_y = {um:.6e} m")
for k, (tm, um) in enumerate(minima[:4]):
    print(f"info: negative peak {k + 1}: t = {tm:.5f} s, u_y = {um:.6e} m")
amp_ratio = maxima[2][1] / maxima[0][1] if len(maxima) >= 3 else float("nan")

en = cl.probes(a.out, "energy")
K0 = en["kinetic"][0]
drift_end = (en["total"][-1] - en["total"][0]) / K0
drift_max = np.max(np.abs(en["total"] - en["total"][0])) / K0
print(f"info: E_kinetic(0) = {K0:.6e} J/m, (E_total(end) - E_total(0)) / E_kinetic(0) = "
      f"{drift_end:.3e} (t_end = {en['t'][-1]:.4g} s), max |dE_total| / E_kinetic(0) = "
      f"{drift_max:.3e}, max E_hourglass / E_kinetic(0) = {en['hourglass'].max() / K0:.3e}")
bonds = cl.probes(a.out, "bonds")
broken = int(bonds["broken"][-1])
smax = float(np.max(bonds["max_stretch"]))
crit = (b.get("fracture") or {}).get("critical_stretch", 0) or 0
print(f"info: broken bonds = {broken}, max bond stretch over the run = {smax:.4e} "
      f"(critical_stretch = {crit})")

dp = b["spacing"]
fit = max(abs(n - round(n)) for n in ((box["max"][0] - box["min"][0]) / dp, H / dp))
cl.check("lattice misfit (box / spacing - nearest integer)", fit, fit < 1e-6, "0")
cl.check("tip probe finite", float(finite), finite, "1")
if a.mode == "period":
    err = T / T_thin - 1
    cl.check("period T from tip u_y zero crossings [s]", T, n_cross == 6, "6 crossings in the run")
    cl.check("T / T_thin - 1", err, abs(err) <= a.tol, f"|.| <= {a.tol}")
    cl.check("3rd / 1st positive tip peak", amp_ratio, amp_ratio >= a.min_amp, f">= {a.min_amp}")
else:
    umax = float(np.max(np.abs(u)))
    first = maxima[0][1] if maxima else float("nan")
    later = max([m[1] for m in maxima[1:]] + [-mn[1] for mn in minima], default=float("nan"))
    print(f"info: period (nonlinear, V_f = {Vf:.3g}) = {T:.6f} s ({100 * (T / T_thin - 1):+.3f} % "
          f"vs thin plate), 3rd / 1st positive peak = {amp_ratio:.4f}")
    cl.check("broken bonds", broken, broken == 0, "0")
    lim = crit if crit > 0 else 0.5  # without fracture: a torn or unstable run stretches 50 %
    cl.check("max bond stretch", smax, 0 <= smax < lim,
             f"in [0, {lim:g}) (critical_stretch, else 0.5)")
    cl.check("max |tip u_y| / L", umax / L, umax <= a.max_tip * L, f"<= {a.max_tip}")
    cl.check("largest later tip excursion / first peak", later / first, later <= 1.05 * first,
             "<= 1.05")
    cl.check("max |E_total(t) - E_total(0)| / E_kinetic(0)", drift_max,
             drift_max <= a.energy_tol, f"<= {a.energy_tol}")
cl.done()
