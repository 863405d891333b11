#!/usr/bin/python3
"""Hertz impact (Johnson 1985, cases/contact/hertz.yml): an elastic sphere on a rigid plane.
Asserts the peak contact force (largest f_z of the contact probe) and the contact time
(caselib.contact_span) each within --tol (default 10 %) of quasi-static Hertz computed from the
resolved deck's radius, material and impact speed (caselib.hertz). Prints the rebound speed
(momentum probe / Hertz mass), the energy kept (energy probe), and both numbers against the
finite-element solution of the same impact (cases/contact/hertz_fe/hertz_fe.csv, finest mesh at
the deck's speed, tools/hertz_fe.py) when that file has the speed and the deck its material;
--fe-tol asserts those too.
usage: check_hertz.py OUT [--tol 0.10] [--fe-tol T]"""
import os
import argparse

import numpy as np

import caselib as cl

def fe_reference(d, hz):
    """The finest-mesh row of hertz_fe.csv at the deck's speed, if the deck's sphere is the
    reference's (linear elastic, same R, E, nu, rho); else None."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "contact",
                        "hertz_fe", "hertz_fe.csv")
    mat = d["bodies"][0]["material"]
    if not os.path.exists(path) or mat.get("model") != "linear_elastic":
        return None
    if (hz["R"], mat["young"], mat["poisson"], mat["density"]) != (0.05, 1.0e6, 0.3, 1000):
        return None
    t = np.genfromtxt(path, delimiter=",", names=True, skip_header=1)
    rows = t[np.isclose(t["speed"], hz["v"], rtol=1e-9)]
    if rows.size == 0:
        return None
    r = rows[np.argmin(rows["hc"])]
    return {k: float(r[k]) for k in t.dtype.names}


ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--tol", type=float, default=0.10)
ap.add_argument("--fe-tol", type=float, default=None)
a = ap.parse_args()
d = cl.deck(a.out)
hz = cl.hertz(d)
ct = cl.probes(a.out, "contact")
fmax = float(np.max(np.abs(ct["f_z"])))
t0, t1, gaps = cl.contact_span(ct)
tc = t1 - t0
b = d["bodies"][0]
print(f"info: spacing {b['spacing']} m (R/{hz['R'] / b['spacing']:.0f}), packing "
      f"{b['geometry'][0]['sphere'].get('packing', 'lattice')}; Hertz F_max = {hz['F_max']:.4g} N, "
      f"t_c = {hz['t_c'] * 1e3:.4g} ms, delta_max = {hz['delta_max'] * 1e3:.4g} mm")
print(f"info: measured F_max = {fmax:.4g} N at t = {ct['t'][np.argmax(np.abs(ct['f_z']))] * 1e3:.4g} "
      f"ms; contact {t0 * 1e3:.4g} to {t1 * 1e3:.4g} ms ({gaps} inactive rows inside)")
mo = cl.probes(a.out, "momentum")
if "p_z" in mo:
    print(f"info: rebound p_z / (m v) = {mo['p_z'][-1] / (hz['m'] * hz['v']):.4f} at t = "
          f"{mo['t'][-1] * 1e3:.4g} ms")
try:
    e = cl.probes(a.out, "energy")
    print(f"info: energy at the end / initial = {e['total'][-1] / e['total'][0]:.4f}")
except OSError:
    pass
ef, et = fmax / hz["F_max"] - 1, tc / hz["t_c"] - 1
cl.check("F_max / Hertz - 1", ef, abs(ef) <= a.tol, f"within {a.tol:.0%}")
cl.check("contact time / Hertz - 1", et, abs(et) <= a.tol, f"within {a.tol:.0%}")
fe = fe_reference(d, hz)
if fe is not None:
    gf, gt = fmax / (fe["F_ratio"] * hz["F_max"]) - 1, tc / (fe["t_c_ratio"] * hz["t_c"]) - 1
    print(f"info: finite elements at {fe['speed']} m/s (mesh {fe['hc'] * 1e3:.2g} mm): F_max = "
          f"{fe['F_ratio']:.4f} x Hertz, t_c = {fe['t_c_ratio']:.4f} x Hertz; sphfsi against them: "
          f"F_max {gf:+.2%}, t_c {gt:+.2%}")
    if a.fe_tol is not None:
        cl.check("F_max / finite elements - 1", gf, abs(gf) <= a.fe_tol, f"within {a.fe_tol:.0%}")
        cl.check("contact time / finite elements - 1", gt, abs(gt) <= a.fe_tol,
                 f"within {a.fe_tol:.0%}")
elif a.fe_tol is not None:
    cl.check("finite-element reference for this deck", 0, False, "a row of hertz_fe.csv")
cl.done()
