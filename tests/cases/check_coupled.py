#!/usr/bin/python3
"""Fluid-structure coupling cases (cases/README.md coupled). Every case also checks, from the
coupling probe, that no fluid particle came within --min-gap solid spacings of an interior solid
particle (one not on the body's surface layer) over the whole run: none got inside the body
beyond its surface layer (a particle between the first and second layers is within about
0.7 dp of the second); that the fluid's force on the solids and the solids' on the fluid summed
to zero to round-off (1e-12 of their magnitudes) at every fluid step (column balance,
coupling/coupling.h); and the fluid mass is constant to 1e-12.
--case plate  hydrostatic water column on a clamped elastic plate: the mid-span's motion about its
              mean over the second half no larger than a step response's (std <= mean /
              sqrt(2)); the static mid-span deflection
              (the mean over the second half of the run per mean load, times the static load)
              against w = q L^4 / (384 D), q = g (rho_f H + rho_s t), D = E t^3 / (12 (1 -
              nu^2)) (plane strain), within --band; the mean fluid
              force on the plate within 2 % of the column's weight plus the rate of change of
              its momentum over the window (a momentum probe named momentum);
              (a tlsph_solid plate); an fe_solid plate against the value of its model: beams
              (Euler-Bernoulli) q L^4 / (384 D), quadrilaterals the plane-strain continuum's
              1.0300 of it (FreeFem++ P2, cases/hydrostatic_plate/plate_fe.edp, cases/README.md);
              with --dry the deflection is compared instead with the same TLSPH plate run alone
              under the water's pressure (the check runs it, $FSI_SPHFSI), which separates the
              coupling's error from the solid's discretisation error at that resolution
--case gate   dam break through an elastic gate: the free end's peak u_x within --band of the
              experiment's 0.0464 m (--ref numerical: within the published numerical curves'
              0.0390-0.0427 m widened by --widen, 10 % by default), and its time within 15 % of those curves' peak
              time (0.115-0.120 s; the experiment's 0.16 s is reported, not asserted)
--case obstacle  dam break on an elastic obstacle: the first peak (t <= 0.3 s) of the top's u_x
              within 5 % of the published curves' 0.0450-0.0483 m and its time within 0.01 s
              of their 0.217-0.260 s; after 0.26 s the top within 0.01 m of the curves'
              envelope, and never below -0.005 m while every curve is downstream
--case column3d  3D column onto a flexible plate (no reference): the invariants above, and the
              surge bends the plate's top downstream by more than half a spacing
--case invariants  only the checks common to every case (a short run)
usage: check_coupled.py OUT --case plate|gate|obstacle|column3d|invariants [--band 0.05] [--min-gap 0.75] [--dry]
       [--ref experiment|numerical]"""
import argparse
import glob
import os

import numpy as np

import caselib as cl

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--case", choices=["plate", "gate", "obstacle", "column3d", "invariants"],
                required=True)
ap.add_argument("--band", type=float, default=0.05)
ap.add_argument("--min-gap", type=float, default=0.75)
ap.add_argument("--dry", action="store_true")
ap.add_argument("--ref", choices=["experiment", "numerical"], default="experiment")
ap.add_argument("--widen", type=float, default=0.10)
a = ap.parse_args()
d = cl.deck(a.out)
g = abs(d["gravity"][1])
fl = [b for b in d["bodies"] if b.get("kind") == "fluid"][0]
so = [b for b in d["bodies"] if b.get("kind", "tlsph_solid") in ("tlsph_solid", "fe_solid")][0]
fe = so.get("kind") == "fe_solid"
cp = cl.coupled_invariants(a.out, a.min_gap)
m = cl.probes(a.out, "mass")["mass"]
print(f"info: solid substeps per fluid step {int(cp['substeps'][1:].min())} .. "
      f"{int(cp['substeps'][1:].max())}")

if a.case == "invariants":
    pass  # the gap and the mass above only
elif a.case == "plate":
    mat = so["material"]
    E, nu, rho_s = mat["young"], mat["poisson"], mat["density"]
    if fe and "segment" in so["mesh"]:
        t, model, expect = so["thickness"], "Euler-Bernoulli beams", 1.0
    elif fe:
        r = so["mesh"]["rectangle"]
        t, model, expect = r["max"][1] - r["min"][1], "plane-strain quadrilaterals", 1.0300
    else:
        box = so["geometry"][0]["box"]
        t, model, expect = box["max"][1] - box["min"][1], "TLSPH", 1.0
    fbox = fl["geometry"][0]["box"]
    L = fbox["max"][0] - fbox["min"][0]
    H = fbox["max"][1] - fbox["min"][1]
    rho_f = fl["material"]["density"]
    D = E * t ** 3 / (12 * (1 - nu * nu))
    q = g * (rho_f * H + rho_s * t)
    w = q * L ** 4 / (384 * D)
    mid = cl.probes(a.out, "mid")
    late = mid["t"] >= 0.5 * mid["t"][-1]
    wm = -np.mean(mid["u_y"][late])
    # the column loads the plate at once from rest: an undamped oscillator's step response moves
    # about its mean with a standard deviation of mean / sqrt(2) at most (damping, or the load
    # spread over the column's acoustic transit, lower it); more is a vibration that grew
    sd = float(np.std(mid["u_y"][late]))
    cl.check("mid-span deflection's standard deviation over the second half / its mean", sd / wm,
             sd <= wm / np.sqrt(2), "<= 1/sqrt(2) (a step response; more: the vibration grew)")
    if a.dry:
        # the same plate alone under the water's pressure rho_f g H on its top row (ramped over
        # 10 ms, damped): the solid discretisation's own static answer, so that the ratio
        # measures what the coupling adds (load transfer), not the solid's own error
        import subprocess

        import yaml

        dp = so["spacing"]
        dd = {k: v for k, v in d.items() if k not in ("coupling", "probes", "bodies", "output")}
        sd = dict(so)
        sd["regions"] = dict(so.get("regions", {}))
        sd["regions"]["wetted"] = {"box": {"min": [fbox["min"][0], box["max"][1] - dp],
                                           "max": [fbox["max"][0], box["max"][1] + 0.1 * dp]}}
        sd["loads"] = [{"type": "traction", "region": "wetted", "value": [0, -rho_f * g * H],
                        "ramp": "step(0.01 - t) * t / 0.01 + step(t - 0.01)"}]
        sd["viscosity"] = {"alpha": 1.0, "beta": 0.0}
        dd["bodies"] = [sd]
        dd["solver"] = dict(d["solver"], end_time=0.04)
        dd["output"] = {"snapshot_interval": 0, "probe_interval": 1e-4}
        dd["probes"] = [p for p in d["probes"] if p["name"] == "mid"]
        dry = os.path.join(a.out, "dry")
        os.makedirs(dry, exist_ok=True)
        with open(os.path.join(dry, "dry.yml"), "w") as f:
            yaml.safe_dump(dd, f)
        subprocess.run([os.environ["FSI_SPHFSI"], "run", os.path.join(dry, "dry.yml"), "--out",
                        dry, "--quiet"], check=True)
        dm = cl.probes(dry, "mid")
        wd = -np.mean(dm["u_y"][dm["t"] >= 0.025])
        # compliance (deflection per total load): the plate is far stiffer than the column's
        # acoustic mode, so its deflection follows the load the column puts on it at the time
        # and the ratio of the means does not depend on where the window cuts that oscillation
        fl_mean = -np.mean(cp["f_y"][late])
        ratio = (wm / fl_mean) / (wd / (rho_f * g * H * L))
        cl.check("compliance, coupled / the dry plate under rho_f g H (mean deflection per mean "
                 "load)", ratio, abs(ratio - 1) <= a.band, f"1 within {a.band:g}")
        print(f"info: mean deflection coupled / dry {wm / wd:.4f}")
        print(f"info: dry TLSPH plate {wd:.5g} m = {wd / w:.4f} of the analytic (the solid's "
              f"discretisation error at {round(t / dp)} particles through the thickness)")
        print(f"info: coupled / analytic {wm / w:.4f} (reported; the band is met by the dry ratio)")
    else:
        # the static deflection: the plate follows the load the column puts on it at the time
        # (its own modes are far above the column's acoustic one), so the mean deflection per
        # mean load over the window times the static load q L removes the column's oscillation
        # from the estimate (the plain mean carries the window's mean excess of force)
        ws_ = rho_s * g * t * L
        fl_mean = -np.mean(cp["f_y"][late])
        wst = wm * (rho_f * g * H * L + ws_) / (fl_mean + ws_)
        cl.check(f"static mid-span deflection (mean deflection per mean load x q L, second half) "
                 f"/ (q L^4 / 384 D), {model}", wst / w, abs(wst / w / expect - 1) <= a.band,
                 f"{expect:g} within {a.band:g}")
        print(f"info: plain mean deflection over the second half / (q L^4 / 384 D) {wm / w:.4f}; "
              f"mean fluid force / (rho_f g H L) {fl_mean / (rho_f * g * H * L):.4f}")
    print(f"info: mean deflection {wm:.5g} m, analytic {w:.5g} m; range over the second half "
          f"{-mid['u_y'][late].max():.4g} .. {-mid['u_y'][late].min():.4g} m")
    # the fluid's momentum balance over the window: the plate holds the weight plus the
    # momentum the column gains (the side walls' vertical share is small: it is in the band)
    fy = -np.mean(cp["f_y"][late])
    W = g * m[0]
    mo = cl.probes(a.out, "momentum")
    lm = mo["t"] >= 0.5 * mo["t"][-1]
    dP = (mo["p_y"][lm][-1] - mo["p_y"][lm][0]) / (mo["t"][lm][-1] - mo["t"][lm][0])
    cl.check("mean fluid force on the plate / (fluid weight + dP_y/dt) (second half)",
             fy / (W + dP), abs(fy / (W + dP) - 1) <= 0.02, "1 within 2%")
    print(f"info: mean force / weight {fy / W:.4f} (the column's acoustic oscillation is in it)")
elif a.case == "column3d":
    top = cl.probes(a.out, "top")
    i = int(np.argmax(top["u_x"]))
    dp = so["spacing"]
    cl.check("peak downstream deflection of the plate's top [plate spacings]",
             top["u_x"][i] / dp, top["u_x"][i] > 0.5 * dp, "> 0.5 (the surge bends it)")
    print(f"info: peak top u_x {top['u_x'][i]:.5g} m at t = {top['t'][i]:.4g} s")
elif a.case == "obstacle":
    # the four published curves (cases/elastic_obstacle/reference: t [s], top u_x [m])
    refdir = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases",
                          "elastic_obstacle", "reference")
    refs = [np.loadtxt(f, delimiter=",", skiprows=1)
            for f in sorted(glob.glob(os.path.join(refdir, "*.csv")))]
    tip = cl.probes(a.out, "tip")
    first = tip["t"] <= 0.3
    i = int(np.argmax(tip["u_x"][first]))
    ux, tx = tip["u_x"][i], tip["t"][i]
    lo, hi = 0.04503 * 0.95, 0.04834 * 1.05
    cl.check("first peak of the top's u_x [m] against the references' 0.0450-0.0483 m", ux,
             lo <= ux <= hi, f"{lo:.4f} .. {hi:.4f} (within 5 %)")
    cl.check("its time [s] against the references' 0.217-0.260 s", tx,
             0.207 <= tx <= 0.270, "0.207 .. 0.270 (within 0.01 s)")
    # after the references' last first peak (0.26 s) to the run's end (and their records'):
    # the top within 0.01 m of their envelope, and never upstream (< -0.005 m) while all of
    # them are downstream
    t_end = min(tip["t"][-1], min(r[-1, 0] for r in refs))
    after = (tip["t"] >= 0.26) & (tip["t"] <= t_end)
    ts, us = tip["t"][after], tip["u_x"][after]
    env = np.array([np.interp(ts, r[:, 0], r[:, 1]) for r in refs])
    below, above = np.min(env, axis=0) - us, us - np.max(env, axis=0)
    dev = float(np.max(np.maximum(np.maximum(below, above), 0.0))) if len(ts) else float("nan")
    cl.check(f"largest distance of the top's u_x from the references' envelope, 0.26-{t_end:.2f} s [m]",
             dev, len(ts) > 10 and dev <= 0.01, "<= 0.01")
    down = np.min(env, axis=0) > 0
    worst = float(np.min(us[down])) if down.any() else float("nan")
    cl.check("smallest u_x while every reference is downstream [m]", worst,
             down.any() and worst >= -0.005, ">= -0.005 (never upstream)")
else:
    tip = cl.probes(a.out, "tip")
    i = int(np.argmax(tip["u_x"]))
    ux, tx = tip["u_x"][i], tip["t"][i]
    j = int(np.argmax(tip["u_y"]))
    if a.ref == "numerical":
        lo, hi = 0.0390 * (1 - a.widen), 0.0427 * (1 + a.widen)
        cl.check("peak free-end u_x [m] against the numerical curves' 0.0390-0.0427 m", ux,
                 lo <= ux <= hi, f"{lo:.4f} .. {hi:.4f}")
    else:
        cl.check("peak free-end u_x / experiment 0.0464 m", ux / 0.0464,
                 abs(ux / 0.0464 - 1) <= a.band, f"1 within {a.band:g}")
    cl.check("time of the peak u_x [s] against the numerical curves' 0.115-0.120 s", tx,
             0.115 * 0.85 <= tx <= 0.120 * 1.15, "0.098 .. 0.138")
    print(f"info: peak u_x {ux:.5g} m at t = {tx:.4g} s (experiment 0.0464 m at 0.16 s: "
          f"{100 * (ux / 0.0464 - 1):+.1f} %, {100 * (tx / 0.16 - 1):+.1f} % in time); "
          f"peak u_y {tip['u_y'][j]:.5g} m at {tip['t'][j]:.4g} s (experiment 0.0171 m at 0.16 s)")
cl.done()
