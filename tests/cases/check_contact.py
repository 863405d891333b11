#!/usr/bin/python3
"""Pinball contact benchmarks (1D wave theory; cases/README.md contact), 2D plane-strain strips, c = sqrt(E'/rho),
E' = E / (1 - nu^2).
--case wall   strip on a rigid wall: contact duration (first to last probe row with an active
              pair, widened by one row each side) within 5 % of 2L/c; rebound velocity (momentum /
              mass at the end) within 5 % of -v0; max penetration <= 1 % of dp (--max-pen)
--case bars   striker onto an identical strip at rest: duration within 5 % of 2L/c; the striker
              keeps <= 5 % of v0 and the target leaves within 5 % of v0; total momentum conserved
              to 1e-12 relative
--case slide  block on an incline (the plane y = 0, gravity tilted by theta): the acceleration
              along the plane, a least-squares slope of v_x over t > 0.25 t_end, within 3 % of
              g (sin theta - mu cos theta)
--case stick  tan theta < mu: the block's speed stays below 1e-3 of the frictionless slide's
              final speed g sin theta t_end
--case rings  two rings (bodies left, right) colliding: no bond broken (bonds probes), each ring
              ends moving away from the other, total momentum conserved to 1e-12 of one ring's
--case sliding  long frictionless slide of a block on a held particle strip: the block slides
              >= 10 spacings and the largest penetration over the run stays <= 1e-3 dp (no
              progressive penetration); prints the effective friction of the pinball bumps
--case fragments  a strip torn apart whose fragments meet again: bonds broke, and over every
              snapshot no two particles come closer than 0.5 dp (no interpenetration)
Prints the energy lost and the contact work.
usage: check_contact.py OUT --case wall|bars|slide|stick|rings|sliding|fragments [--max-pen 0.01]"""
import argparse
import os
import sys

import numpy as np

import caselib as cl

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--case", choices=["wall", "bars", "slide", "stick", "rings", "sliding", "fragments"], required=True)
ap.add_argument("--max-pen", type=float, default=0.01)
a = ap.parse_args()
d = cl.deck(a.out)
b0 = d["bodies"][0]
E, nu, rho = b0["material"]["young"], b0["material"]["poisson"], b0["material"]["density"]
c = np.sqrt(E / (1 - nu * nu) / rho)
if a.case == "fragments":
    import glob

    import h5py

    dpf = d["bodies"][0]["spacing"]
    nb = int(np.max(cl.probes(a.out, "bonds")["broken"]))
    worst, tw, ns = np.inf, 0.0, 0
    for fn in sorted(glob.glob(os.path.join(a.out, "snapshots", "*.h5"))):
        with h5py.File(fn, "r") as f:
            g = f[list(f.keys())[0]]
            x, t = g["position"][:, :2], f.attrs["time"]
        dd = np.sqrt(((x[:, None, :] - x[None, :, :]) ** 2).sum(-1))
        np.fill_diagonal(dd, np.inf)
        ns += 1
        if dd.min() < worst:
            worst, tw = dd.min(), t
    ct = cl.probes(a.out, "contact")
    print(f"info: {nb} bonds broken; {ns} snapshots; closest particles {worst / dpf:.4f} dp at "
          f"t = {tw:.4g} s; most active pairs {int(np.max(ct['active']))}")
    cl.check("broken bonds", nb, nb > 0, "> 0 (the strip fractures)")
    cl.check("closest two particles / dp", worst / dpf, ns > 5 and worst >= 0.5 * dpf,
             ">= 0.5 (no interpenetration)")
    cl.done()
    sys.exit(0)
if a.case == "sliding":
    blk = [b for b in d["bodies"] if b["name"] == "block"][0]
    dpb = blk["spacing"]
    ct, tip, mo = cl.probes(a.out, "contact"), cl.probes(a.out, "tip"), cl.probes(a.out, "momentum")
    bb = blk["geometry"][0]["box"]
    M = blk["material"]["density"] * (bb["max"][0] - bb["min"][0]) * (bb["max"][1] - bb["min"][1])
    gx, gy = d["gravity"][0], d["gravity"][1]
    t, v = mo["t"], mo["p_x"] / M
    sel = t > 0.2 * t[-1]
    acc = np.polyfit(t[sel], v[sel], 1)[0]
    print(f"info: slid {tip['u_x'][-1] / dpb:.1f} dp; acceleration {acc:.4g} m/s^2 against "
          f"{gx:.4g} frictionless: effective friction of the pinball bumps {(gx - acc) / -gy:.3f}; "
          f"largest solver sweeps {int(np.max(ct['iterations']))}")
    pen = np.max(ct["max_penetration"]) / dpb
    cl.check("slide / dp", tip["u_x"][-1] / dpb, tip["u_x"][-1] >= 10 * dpb, ">= 10")
    cl.check("max penetration / dp over the slide", pen, pen <= 1e-3, "<= 1e-3")
    cl.done()
    sys.exit(0)
if a.case == "rings":
    ml, mr = cl.probes(a.out, "momentum_left"), cl.probes(a.out, "momentum_right")
    el, er = cl.probes(a.out, "energy_left"), cl.probes(a.out, "energy_right")
    bl, br = cl.probes(a.out, "bonds_left"), cl.probes(a.out, "bonds_right")
    p0 = abs(ml["p_x"][0])
    dev = max(np.max(np.abs(ml["p_x"] + mr["p_x"])), np.max(np.abs(ml["p_y"] + mr["p_y"]))) / p0
    E0 = el["total"][0] + er["total"][0]
    E1 = el["total"][-1] + er["total"][-1]
    ct = cl.probes(a.out, "contact")
    act = np.where(ct["active"] > 0)[0]
    print(f"info: rebound p_x left/p0 {ml['p_x'][-1] / p0:.4f}, right {mr['p_x'][-1] / p0:.4f}; "
          f"energy end/start {E1 / E0:.4f}; largest stretch {max(bl['max_stretch'].max(), br['max_stretch'].max()):.4f}; "
          f"contact from t = {ct['t'][act[0]]:.3e} to {ct['t'][act[-1]]:.3e} s; "
          f"mirror asymmetry max |p_y left|/p0 {np.max(np.abs(ml['p_y'])) / p0:.3e}")
    nb = int(max(bl["broken"].max(), br["broken"].max()))
    cl.check("broken bonds", nb, nb == 0, "0 (no numerical fracture)")
    cl.check("rebound: p_x left / p0 at the end", ml["p_x"][-1] / p0,
             ml["p_x"][-1] < 0 and mr["p_x"][-1] > 0, "< 0 (and right > 0)")
    cl.check("max |P(t)| / p0", dev, dev <= 1e-12, "<= 1e-12")
    cl.done()
    sys.exit(0)
box = b0["geometry"][0]["box"]
L = box["max"][0] - box["min"][0]
H = box["max"][1] - box["min"][1]
dp = b0["spacing"]
mass = rho * L * H
if a.case in ("slide", "stick"):
    gx, gy = d["gravity"][0], d["gravity"][1]
    g, th = np.hypot(gx, gy), np.arctan2(gx, -gy)
    mu = d["contact"]["friction"]
    m = cl.probes(a.out, "momentum")
    t, v = m["t"], m["p_x"] / mass
    ct = cl.probes(a.out, "contact")
    print(f"info: theta {np.degrees(th):.3f} deg, mu {mu}, max penetration "
          f"{np.max(ct['max_penetration']) / dp:.3e} dp, final v_x {v[-1]:.6g} m/s")
    if a.case == "slide":
        sel = t > 0.25 * t[-1]
        acc = np.polyfit(t[sel], v[sel], 1)[0]
        ref = g * (np.sin(th) - mu * np.cos(th))
        cl.check("a / (g (sin theta - mu cos theta))", acc / ref, abs(acc / ref - 1) <= 0.03,
                 "1 within 3%")
    else:
        vmax = np.max(np.abs(v)) / (g * np.sin(th) * t[-1])
        cl.check("max |v_x| / (g sin theta t_end)", vmax, np.tan(th) < mu and vmax < 1e-3,
                 "< 1e-3 (sticks; tan theta < mu)")
    cl.done()
    sys.exit(0)
v0 = float(b0["initial"]["velocity"][0])
ct = cl.probes(a.out, "contact")
t = ct["t"]
act = np.where(ct["active"] > 0)[0]
dur = t[min(act[-1] + 1, len(t) - 1)] - t[max(act[0] - 1, 0)] if len(act) else 0.0
dur_err = dur / (2 * L / c) - 1
pen = np.max(ct["max_penetration"]) / dp
print(f"info: duration {dur:.5e} s vs 2L/c = {2 * L / c:.5e} s; max penetration {pen:.3e} dp; "
      f"contact work {ct['work'][-1]:.4g} J/m; mean force while active "
      f"{np.mean(ct['f_x'][act]) if len(act) else 0:.4g} N/m (1D: rho c v0 H = {rho * c * v0 * H:.4g})")
cl.check("contact duration / (2L/c) - 1", dur_err, abs(dur_err) <= 0.05, "within 5%")
if a.case == "wall":
    m = cl.probes(a.out, "momentum")
    vr = m["p_x"][-1] / mass / v0
    e = cl.probes(a.out, "energy")
    print(f"info: energy lost {1 - e['total'][-1] / e['total'][0]:.4%} of the initial")
    cl.check("rebound velocity / v0", vr, abs(vr + 1) <= 0.05, "-1 within 5%")
    cl.check("max penetration / dp", pen, pen <= a.max_pen, f"<= {a.max_pen}")
else:
    s, tg = cl.probes(a.out, "striker"), cl.probes(a.out, "target")
    P = s["p_x"] + tg["p_x"]
    dev = np.max(np.abs(P - P[0])) / abs(P[0])
    vs, vt = s["p_x"][-1] / mass / v0, tg["p_x"][-1] / mass / v0
    cl.check("striker velocity / v0 at the end", vs, abs(vs) <= 0.05, "0 within 5%")
    cl.check("target velocity / v0 at the end", vt, abs(vt - 1) <= 0.05, "1 within 5%")
    cl.check("max |P(t) - P(0)| / |P(0)|", dev, dev <= 1e-12, "<= 1e-12")
cl.done()
