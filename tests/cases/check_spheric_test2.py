#!/usr/bin/python3
"""SPHERIC Test 2 (Kleefsman et al. 2005): 3D dam break against a box, pressure at P1 and P3 on
the box's upstream face. T = t sqrt(g/H), P = p/(rho0 g H), H = the column height.
Asserts what the physics fixes: the fluid mass is constant to 1e-12; no fluid particle escaped:
in every snapshot none has passed the first particle layer behind a tank wall or box surface
(penetration < 1 dp; the deepest penetration is reported, 0.16 dp and 0.32 dp at the ctest's
dp = 0.05, 0.58 dp and 0.64 dp at dp = 0.025, where a few particles sit between first-layer
wall particles); the surge front (largest fluid x + dp/2) never outruns the shallow-water
(Ritter) speed 2 sqrt(g H) (averaged over 0.25 in T); and the impact at P1 (the first time
P1 >= 0.5 rho0 g H; the experiment crosses 0.5 at T = 1.673 in its steep rise) arrives inside
[T_Ritter, T_exp + ARRIVAL_LATE]: no earlier than a front leaving the column at the Ritter speed
reaches the box face, and at most 0.25 after the experiment. Measured lag (cases/README.md,
spheric_test2): +0.212 at dp = 0.05, +0.189 at dp = 0.025 (alpha = 0.02; the lag is the
artificial viscosity's friction on the no-slip floor: +0.059 at alpha = 0.005, and alpha = 0.1
never reaches 0.5 by T = 2.11, which fails the band).
Reports (does not assert) the P1 and P3 peaks and their times against the experiment, raw and
after a moving average over about 10 ms (the raw WCSPH impact peak is an acoustic spike).
usage: check_spheric_test2.py OUT [--png FILE [--compare OUT2 ...]]   (--compare: more runs on the plot)"""
import argparse
import glob
import os

import h5py
import numpy as np

import caselib as cl

ARRIVAL_LEVEL = 0.5  # P1 threshold defining the impact arrival [rho0 g H]
ARRIVAL_LATE = 0.25  # allowed lag behind the experiment's arrival [T]

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--png")
ap.add_argument("--compare", action="append", default=[], help="another run to draw on the plot")
a = ap.parse_args()
d = cl.deck(a.out)
fl = [b for b in d["bodies"] if b.get("kind") == "fluid"][0]
wl = [b for b in d["bodies"] if b.get("kind") == "wall"][0]
rho0, dp = fl["material"]["density"], fl["spacing"]
g = abs(d["gravity"][2])
col = fl["geometry"][0]["box"]
H = col["max"][2] - col["min"][2]
Ts = np.sqrt(g / H)       # T = Ts t
Ps = 1.0 / (rho0 * g * H)  # P = Ps p
outer, inner, obst = (s["box"] for s in wl["geometry"])
assert wl["geometry"][1].get("subtract") and not wl["geometry"][2].get("subtract"), \
    "wall geometry: outer box, inner box (subtract), obstacle box"
tol = 1e-9 * dp


def lattice(ax):
    """The wall lattice coordinates along axis ax (origin: outer lower corner + dp/2)."""
    o = outer["min"][ax] + 0.5 * dp
    return o + dp * np.arange(int(np.ceil((outer["max"][ax] - o) / dp)) + 2)


# wall surfaces as the particles see them: half a spacing off the first particle layer
tank_lo, tank_hi, box_lo, box_hi = [], [], [], []
for ax in range(3):
    q = lattice(ax)
    tank_lo.append(q[q < inner["min"][ax] - tol].max() + 0.5 * dp)
    tank_hi.append(q[q > inner["max"][ax] + tol].min() - 0.5 * dp)
    qb = q[(q >= obst["min"][ax] - tol) & (q <= obst["max"][ax] + tol)]
    box_lo.append(qb.min() - 0.5 * dp)
    box_hi.append(qb.max() + 0.5 * dp)
tank_lo, tank_hi, box_lo, box_hi = map(np.array, (tank_lo, tank_hi, box_lo, box_hi))
face = box_lo[0]
print(f"info: dp = {dp:g}, H = {H:g}; particle surfaces: tank {tank_lo} .. {tank_hi}, "
      f"box {box_lo} .. {box_hi} (upstream face x = {face:g})")

m = cl.probes(a.out, "mass")["mass"]
drift = (m.max() - m.min()) / m[0]
cl.check("mass drift", drift, drift < 1e-12, "< 1e-12")

snaps = sorted(glob.glob(os.path.join(a.out, "snapshots", "*.h5")))
pen_tank, pen_box = 0.0, 0.0
for fn in snaps:
    with h5py.File(fn, "r") as h:
        x = h[f"{fl['name']}/position"][:]
    pen_tank = max(pen_tank, float(np.max(np.maximum(tank_lo - x, x - tank_hi))))
    depth = np.min(np.concatenate([x - box_lo, box_hi - x], axis=1), axis=1)
    pen_box = max(pen_box, float(depth.max()))
pen_tank, pen_box = max(pen_tank, 0.0) / dp, max(pen_box, 0.0) / dp
cl.check(f"deepest fluid particle behind a tank wall surface, {len(snaps)} snapshots [dp]", pen_tank,
         len(snaps) > 1 and pen_tank < 1.0, "< 1: none through the first wall layer, none escaped")
cl.check("deepest fluid particle inside the box obstacle [dp]", pen_box, len(snaps) > 1 and pen_box < 1.0,
         "< 1: none through the box's first layer")

f = cl.probes(a.out, "front")
T = Ts * f["t"]
X = f["front"] + 0.5 * dp
Tg = np.arange(0.0, T[-1], 0.25)
speed = np.diff(np.interp(Tg, T, X)) / (0.25 / Ts) / (2 * np.sqrt(g * H))
cl.check("max front speed / 2 sqrt(g H) (Ritter bound 1)", speed.max(), speed.max() <= 1.0, "<= 1")

ref = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "spheric_test2", "reference")
exp = {k: np.loadtxt(os.path.join(ref, f"pysph_kleefsman_2005_exp_{k.upper()}.csv"), delimiter=",", skiprows=1)
       for k in ("p1", "p3")}


def first_crossing(t, p, level):
    """First time p reaches level, linearly interpolated between samples (nan if never)."""
    k = np.nonzero(p >= level)[0]
    if len(k) == 0:
        return float("nan")
    k = k[0]
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (level - p[k - 1]) * (t[k] - t[k - 1]) / (p[k] - p[k - 1]))


# a front leaving the column's end (X at t = 0) at the Ritter speed 2 sqrt(g H) reaches the face at
# t = (face - X0) / (2 sqrt(g H)), T = (face - X0) / (2 H)
t_ritter = (face - X[0]) / (2 * H)
sim = {k: cl.probes(a.out, k) for k in ("p1", "p3")}
Te = first_crossing(exp["p1"][:, 0], exp["p1"][:, 1], ARRIVAL_LEVEL)
Tp = first_crossing(Ts * sim["p1"]["t"], Ps * sim["p1"]["p"], ARRIVAL_LEVEL)
cl.check(f"P1 impact arrival T (P1 >= {ARRIVAL_LEVEL}; experiment {Te:.3f}, Ritter {t_ritter:.3f})",
         Tp, t_ritter <= Tp <= Te + ARRIVAL_LATE, f"in [{t_ritter:.3f}, {Te + ARRIVAL_LATE:.3f}]")
for k in ("p1", "p3"):
    ts, ps = Ts * sim[k]["t"], Ps * sim[k]["p"]
    i, j = int(np.argmax(ps)), int(np.argmax(exp[k][:, 1]))
    te, pe = exp[k][j, 0], exp[k][j, 1]
    print(f"info: {k.upper()} peak P = {ps[i]:.3f} at T = {ts[i]:.3f}; "
          f"experiment {pe:.3f} at T = {te:.3f}: peak {100 * (ps[i] / pe - 1):+.1f}%, time {ts[i] - te:+.3f} "
          f"({100 * (ts[i] / te - 1):+.1f}%)")
    nw = max(1, int(round(0.01 / np.median(np.diff(sim[k]["t"])))))  # samples in ~10 ms
    pm = np.convolve(ps, np.ones(nw) / nw, mode="same")
    i = int(np.argmax(pm))
    print(f"info: {k.upper()} peak of the {nw}-sample moving average ({1e3 * nw * np.median(np.diff(sim[k]['t'])):.1f} ms) "
          f"P = {pm[i]:.3f} at T = {ts[i]:.3f} ({100 * (pm[i] / pe - 1):+.1f}%, time {ts[i] - te:+.3f})")
    # after the impact transient (T >= 3): the experimental samples against the simulation there
    late = (exp[k][:, 0] >= 3.0) & (exp[k][:, 0] <= ts[-1])
    if late.sum() > 2:
        sv = np.interp(exp[k][late, 0], ts, ps)
        print(f"info: {k.upper()} from T = 3, {late.sum()} experimental samples to T = {exp[k][late, 0][-1]:.2f}: "
              f"mean P sim {sv.mean():.3f} vs exp {exp[k][late, 1].mean():.3f}, "
              f"rms difference {np.sqrt(np.mean((sv - exp[k][late, 1]) ** 2)):.3f}")

if a.png:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(2, 2, figsize=(11, 6.5), gridspec_kw={"width_ratios": [1.6, 1]})
    for row, k, z in zip(axs, ("p1", "p3"), (0.021, 0.101)):
        ts, ps = Ts * sim[k]["t"], Ps * sim[k]["p"]
        nw = max(1, int(round(0.01 / np.median(np.diff(sim[k]["t"])))))
        pm = np.convolve(ps, np.ones(nw) / nw, mode="same")
        for ax, zoom in zip(row, (False, True)):
            for c, other in enumerate(a.compare):
                od = cl.deck(other)
                odp = [b for b in od["bodies"] if b.get("kind") == "fluid"][0]["spacing"]
                op = cl.probes(other, k)
                ax.plot(Ts * op["t"], Ps * op["p"], lw=0.6, color=f"C{c + 2}", alpha=0.8,
                        label=f"sphfsi WCSPH, dp = {odp:g} m (H/dp = {H / odp:.0f})")
            ax.plot(ts, ps, lw=0.7, color="C0", label=f"sphfsi WCSPH, dp = {dp:g} m (H/dp = {H / dp:.0f})")
            if zoom:
                ax.plot(ts, pm, lw=1.2, color="C1", label=f"same, {nw}-sample (~10 ms) moving average")
            ax.plot(exp[k][:, 0], exp[k][:, 1], "k.-", ms=4, lw=0.8, label="Kleefsman et al. 2005 (experiment)")
            ax.axvline(t_ritter, color="k", ls=":", lw=0.8, label="Ritter front at the box face")
            ax.grid(alpha=0.3)
            ax.set_xlim((1.0, 3.0) if zoom else (0, max(ts[-1], 1.0)))
            ax.set_title(f"{k.upper()}: upstream box face, z = {z} m" + (" (impact)" if zoom else ""), fontsize=10)
            if not zoom:
                ax.set_ylabel("P = p / (rho g H)")
            ax.legend(fontsize=7)
    for ax in axs[1]:
        ax.set_xlabel("T = t sqrt(g / H)")
    fig.suptitle("SPHERIC Test 2: 3D dam break against a box", fontsize=11)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)
cl.done()
