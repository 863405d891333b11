#!/usr/bin/python3
"""Plots and numbers for cases/oscillating_plate (see cases/README.md, oscillating_plate).

  plot_plate.py tip OUT [OUT ...] --png FILE [--labels a,b,..]
      tip u_y(t) of each run, with multiples of the thin-plate period T (and of the 2D
      continuum FE period) marked.
  plot_plate.py convergence OUT [OUT ...] --png FILE
      period error |T / T_ref - 1| vs spacing (log-log) against the thin-plate and the 2D FE
      reference, with the observed order between successive spacings; prints a table.
  plot_plate.py noise OUT [OUT ...]
      spurious-mode indicator from the snapshots: for every lattice particle off the outer
      ring, the residual of u (and of v) against the mean of its 4 lattice neighbours, max over
      particles and snapshots, divided by max |u| (|v|) over the run. Smooth fields give
      O(dp^2 / (length scale)^2); checkerboard / hourglass modes give O(amplitude).
Uses the run's deck.resolved.yml and probes/ (tests/cases/caselib.py, tools/plate_modes.py).
"""
import argparse
import glob
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "tests", "cases"))
import plate_modes  # noqa: E402
import probe  # noqa: E402


def load_deck(out):
    import caselib
    return caselib.deck(out)


def plate_params(d):
    b = d["bodies"][0]
    m = b["material"]
    box = b["geometry"][0]["box"]
    xc = b["regions"][b["constraints"][0]["region"]]["box"]["max"][0]
    return dict(L=box["max"][0] - xc, H=box["max"][1] - box["min"][1], E=m["young"],
                nu=m["poisson"], rho=m["density"], dp=b["spacing"])


def period(out, T_thin):
    p = probe.read(os.path.join(out, "probes", "tip.csv"))
    t, u = p["t"], p["u_y"]
    k = np.where((u[1:-1] != 0) & (np.sign(u[1:-1]) != np.sign(u[2:])))[0] + 1
    tc = t[k] - u[k] * (t[k + 1] - t[k]) / (u[k + 1] - u[k])
    keep = []
    for x in tc:
        if not keep or x - keep[-1] > 0.1 * T_thin:
            keep.append(x)
    keep = keep[:6]
    return 2 * np.polyfit(np.arange(len(keep)), keep, 1)[0]


def refs(pp):
    a = (pp["L"], pp["H"], pp["E"], pp["nu"], pp["rho"])
    return plate_modes.thin_plate_period(*a), plate_modes.fe_period(*a)


def cmd_tip(a):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    labels = a.labels.split(",") if a.labels else [os.path.basename(o.rstrip("/")) for o in a.out]
    pp = plate_params(load_deck(a.out[0]))
    T_thin, T_fe = refs(pp)
    fig, ax = plt.subplots(figsize=(9, 3.6))
    tmax = 0
    vel = load_deck(a.out[0])["bodies"][0]["initial"]["velocity"][1]
    tip_v = eval(str(vel).replace("^", "**"), {"__builtins__": {}},
                 dict(sin=np.sin, cos=np.cos, sinh=np.sinh, cosh=np.cosh, exp=np.exp,
                      sqrt=np.sqrt, abs=abs, step=lambda s: float(s >= 0), x=pp["L"], y=0.0,
                      z=0.0, t=0.0))  # the clamp is at x = 0 in the deck
    for out, lab in zip(a.out, labels):
        p = probe.read(os.path.join(out, "probes", "tip.csv"))
        ax.plot(p["t"], 1e3 * p["u_y"], lw=1.2, label=f"{lab}: T = {period(out, T_thin):.4f} s")
        tmax = max(tmax, p["t"][-1])
    tt = np.linspace(0, tmax, 2000)
    w = 2 * np.pi / T_thin
    ax.plot(tt, 1e3 * tip_v / w * np.sin(w * tt), "k--", lw=0.8,
            label="thin plate: v_tip / omega sin(omega t)")
    for n in range(1, int(tmax / T_thin) + 1):
        ax.axvline(n * T_thin, color="k", ls="--", lw=0.8,
                   label=f"n T thin plate ({T_thin:.4f} s)" if n == 1 else None)
        ax.axvline(n * T_fe, color="g", ls=":", lw=0.8,
                   label=f"n T 2D FE ({T_fe:.4f} s)" if n == 1 else None)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("tip u_y [mm]")
    ax.set_xlim(0, tmax)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title(a.title or "oscillating plate: tip deflection", fontsize=9)
    fig.tight_layout()
    fig.savefig(a.png, dpi=a.dpi)
    print(f"wrote {a.png}")


def cmd_convergence(a):
    series = {}
    for out in a.out:
        d = load_deck(out)
        pp = plate_params(d)
        T_thin, T_fe = refs(pp)
        key = (d["bodies"][0]["h_factor"], bool(d["bodies"][0].get("stress_points", False)))
        series.setdefault(key, []).append((pp["dp"], period(out, T_thin), T_thin, T_fe))
    print(f"{'h/dp':>5} {'sp':>3} {'dp':>7} {'H/dp':>5} {'T [s]':>9} {'T/T_thin-1':>11} "
          f"{'T/T_fe-1':>9} {'order thin':>10} {'order fe':>9}")
    for key in sorted(series):
        hf, spts = key
        rows = sorted(series[key], reverse=True)
        series[key] = rows
        prev = None
        for dp, T, Tt, Tf in rows:
            et, ef = T / Tt - 1, T / Tf - 1
            ot = of = float("nan")
            if prev:
                r = np.log(prev[0] / dp)
                ot = np.log(abs(prev[1] / et)) / r
                of = np.log(abs(prev[2] / ef)) / r
            print(f"{hf:5.2g} {'yes' if spts else 'no':>3} {dp:7.4g} {0.02 / dp:5.0f} {T:9.5f} "
                  f"{100 * et:+10.2f}% "
                  f"{100 * ef:+8.2f}% {ot:10.2f} {of:9.2f}")
            prev = (dp, et, ef)
    if not a.png:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 5))
    hfs = sorted({k[0] for k in series})
    for key in sorted(series):
        hf, spts = key
        rows = series[key]
        dp = np.array([r[0] for r in rows])
        et = np.array([abs(r[1] / r[2] - 1) for r in rows])
        ef = np.array([abs(r[1] / r[3] - 1) for r in rows])
        c = f"C{hfs.index(hf) + (2 if spts else 0)}"
        tag = f"h = {hf:g} dp" + (", stress points" if spts else "")
        ax.loglog(dp, 100 * et, "o-" if not spts else "^-", color=c, label=f"{tag}, vs thin plate")
        ax.loglog(dp, 100 * ef, "s--" if not spts else "v--", color=c, mfc="none",
                  label=f"{tag}, vs 2D FE")
    dref = np.array([0.001, 0.005])
    ax.loglog(dref, 1.0 * (dref / 0.001) ** 1, "k:", lw=0.8, label="slope 1")
    ax.loglog(dref, 1.8 * (dref / 0.001) ** 2, "k-.", lw=0.8, label="slope 2")
    ax.axhline(3, color="r", lw=0.8, label="3 % criterion")
    ax.set_xlabel("spacing dp [m]   (H / dp = 20 ... 4)")
    ax.set_ylabel("period error |T / T_ref - 1| [%]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    ax.set_title(a.title or "TLSPH oscillating plate: period convergence", fontsize=9)
    fig.tight_layout()
    fig.savefig(a.png, dpi=a.dpi)
    print(f"wrote {a.png}")


def cmd_noise(a):
    import h5py
    for out in a.out:
        d = load_deck(out)
        b = d["bodies"][0]
        dp = b["spacing"]
        box = b["geometry"][0]["box"]
        res = {"u": [0.0, None], "v": [0.0, None]}
        scale = {"u": 0.0, "v": 0.0}
        files = sorted(glob.glob(os.path.join(out, "snapshots", "*.h5")))
        for fn in files:
            with h5py.File(fn, "r") as f:
                g = f[b["name"]]
                x, u, v = g["position"][:, :2], g["displacement"][:, :2], g["velocity"][:, :2]
                t = f.attrs["time"]
            X = x - u
            ij = np.rint((X - np.array(box["min"]) - 0.5 * dp) / dp).astype(int)
            nx, ny = ij[:, 0].max() + 1, ij[:, 1].max() + 1
            for name, q in (("u", u), ("v", v)):
                A = np.full((nx, ny, 2), np.nan)
                A[ij[:, 0], ij[:, 1]] = q
                scale[name] = max(scale[name], np.nanmax(np.linalg.norm(A, axis=2)))
                r = A[1:-1, 1:-1] - 0.25 * (A[2:, 1:-1] + A[:-2, 1:-1] + A[1:-1, 2:] + A[1:-1, :-2])
                rn = np.linalg.norm(r, axis=2)
                k = np.unravel_index(np.nanargmax(rn), rn.shape)
                if rn[k] > res[name][0]:
                    res[name] = [rn[k], (t, k[0] + 1, k[1] + 1)]
        msg = []
        for name in ("u", "v"):
            val, (t, i, j) = res[name]
            msg.append(f"{name} {val / scale[name]:.3e} (t = {t:.3g} s, column {i}/{nx - 1}, "
                       f"row {j}/{ny - 1})")
        print(f"{out}: {len(files)} snapshots, max 4-neighbour residual / max over the run: "
              + "; ".join(msg))


ap = argparse.ArgumentParser(description=__doc__,
                             formatter_class=argparse.RawDescriptionHelpFormatter)
sub = ap.add_subparsers(dest="cmd", required=True)
for name in ("tip", "convergence", "noise"):
    s = sub.add_parser(name)
    s.add_argument("out", nargs="+")
    s.add_argument("--png")
    s.add_argument("--labels")
    s.add_argument("--title")
    s.add_argument("--dpi", type=int, default=110)
args = ap.parse_args()
{"tip": cmd_tip, "convergence": cmd_convergence, "noise": cmd_noise}[args.cmd](args)
