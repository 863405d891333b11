"""Helpers for case check scripts: read a run's resolved deck and probes, report, assert; the
signal operations applied alike to sphfsi's probe columns and to reference time series
(centred_average, impulse; their self-test is test_caselib.py)."""
import os
import sys

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import probe  # noqa: E402

_failures = []


def _numbers(node):
    """PyYAML follows YAML 1.1, where 2.0e11 is a string; sphfsi reads such scalars as numbers."""
    if isinstance(node, dict):
        return {k: _numbers(v) for k, v in node.items()}
    if isinstance(node, list):
        return [_numbers(v) for v in node]
    if isinstance(node, str):
        try:
            return float(node)
        except ValueError:
            return node
    return node


def deck(out):
    """The resolved deck of the run in folder @out (every default filled in)."""
    with open(os.path.join(out, "deck.resolved.yml")) as f:
        return _numbers(yaml.safe_load(f))


def probes(out, name):
    return probe.read(os.path.join(out, "probes", name + ".csv"))


def check(label, value, ok, expect):
    """Print a measured number with its band; remember a failure."""
    status = "ok" if ok else "FAIL"
    print(f"{status}: {label} = {value:.6g} (expected {expect})")
    if not ok:
        _failures.append(label)


def done():
    if _failures:
        print("failed: " + ", ".join(_failures))
        sys.exit(1)
    sys.exit(0)


def hertz(d, body=0):
    """Quasi-static Hertz impact of the sphere of body @body of resolved deck @d on a rigid plane
    (its geometry's first entry a sphere, its initial velocity a constant): E* = E / (1 - nu^2),
    m = rho 4/3 pi R^3, delta_max = (15 m v^2 / (16 E* R^0.5))^0.4, F_max = 4/3 E* R^0.5
    delta_max^1.5, t_c = 2.94328 delta_max / v. R is the deck's radius: the pinball envelope of a
    lattice sphere touches the plane at R below the centre, as does a shell-packed sphere's (its
    surface particles dp/2 inside R, pinballs of radius dp/2), and both have the mass of radius R."""
    import math

    b = d["bodies"][body]
    mat = b["material"]
    E, nu, rho = mat["young"], mat["poisson"], mat["density"]
    R = b["geometry"][0]["sphere"]["radius"]
    v = math.sqrt(sum(float(c) ** 2 for c in b["initial"]["velocity"]))
    Es = E / (1 - nu * nu)
    m = rho * 4 / 3 * math.pi * R ** 3
    k = 4 / 3 * Es * math.sqrt(R)
    dmax = (15 * m * v * v / (16 * Es * math.sqrt(R))) ** 0.4
    return {"R": R, "v": v, "E_star": Es, "m": m, "k": k, "delta_max": dmax,
            "F_max": k * dmax ** 1.5, "t_c": 2.94328 * dmax / v}


def cantilever(d, body=0):
    """(E, nu, rho, H, L, x_c) of a clamped plate deck: body @p body's material, its first box
    (thickness H = y extent), the clamp line x_c = x max of its first constraint's region and the
    free length L = box x max - x_c (cases/plate_periods, cases/oscillating_plate)."""
    b = d["bodies"][body]
    m = b["material"]
    box = b["geometry"][0]["box"]
    xc = b["regions"][b["constraints"][0]["region"]]["box"]["max"][0]
    return (m["young"], m["poisson"], m["density"], box["max"][1] - box["min"][1],
            box["max"][0] - xc, xc)


def zero_crossings(t, u, gap):
    """Times where u changes sign (t = 0 excluded), linearly interpolated between rows; a crossing
    closer than @p gap to the previous kept one is noise on the zero line and dropped."""
    import numpy as np

    k = np.where((u[1:-1] != 0) & (np.sign(u[1:-1]) != np.sign(u[2:])))[0] + 1
    tc = t[k] - u[k] * (t[k + 1] - t[k]) / (u[k + 1] - u[k])
    out = []
    for x in tc:
        if not out or x - out[-1] > gap:
            out.append(x)
    return np.array(out)


def crossing_period(tc, n):
    """The period from the first @p n zero crossings @p tc (half a period apart): twice the
    least-squares slope of crossing time against index; nan with fewer than 2."""
    import numpy as np

    n = min(len(tc), n)
    return 2 * np.polyfit(np.arange(n), tc[:n], 1)[0] if n >= 2 else float("nan")


def contact_span(ct):
    """Start and end [s] of the contact in probe table @ct (the contact probe): the first and last
    rows with an active constraint, each widened to the midpoint with the neighbouring inactive
    row (so to within half a probe interval), and the number of inactive rows between them."""
    import numpy as np

    t, act = ct["t"], np.where(ct["active"] > 0)[0]
    if len(act) == 0:
        return 0.0, 0.0, 0
    a0, a1 = act[0], act[-1]
    t0 = 0.5 * (t[a0 - 1] + t[a0]) if a0 > 0 else t[a0]
    t1 = 0.5 * (t[a1] + t[a1 + 1]) if a1 + 1 < len(t) else t[a1]
    return t0, t1, int(a1 - a0 + 1 - len(act))


def centred_average(t, y, window):
    """Centred moving average of samples y at times t (increasing) over a window of @window
    seconds: output sample i is the plain mean of the samples j with |t_j - t_i| <= window/2
    (by count, not weighted by time, so uneven sampling weighs the denser part more). Near the
    ends the window is cut by the record: within window/2 of either end the mean is over the
    samples that exist, a one-sided window, so a trend there is biased towards the interior
    (a linear signal's end value moves by about a quarter of the window's change). window <= 0
    returns y unchanged. Returns an array like y."""
    import numpy as np

    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if window <= 0 or len(y) == 0:
        return y.copy()
    half = 0.5 * window * (1 + 1e-9)  # samples exactly window/2 away are in
    lo = np.searchsorted(t, t - half, side="left")
    hi = np.searchsorted(t, t + half, side="right")
    c = np.concatenate(([0.0], np.cumsum(y)))
    return (c[hi] - c[lo]) / (hi - lo)


def impulse(t, y, t0, t1):
    """Time integral of y(t) from t0 to t1 (t[0] <= t0 <= t1 <= t[-1]) by the trapezoid rule on
    the samples, y linearly interpolated at t0 and t1 (exact for a piecewise-linear signal; the
    integral of sphfsi's sensor and force probes is the same rule over every step)."""
    import numpy as np

    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if not (t[0] <= t0 <= t1 <= t[-1]):
        raise ValueError(f"impulse over [{t0}, {t1}] outside the record [{t[0]}, {t[-1]}]")
    inside = (t > t0) & (t < t1)
    tt = np.concatenate(([t0], t[inside], [t1]))
    yy = np.concatenate(([np.interp(t0, t, y)], y[inside], [np.interp(t1, t, y)]))
    return float(np.sum(0.5 * (yy[1:] + yy[:-1]) * np.diff(tt)))


def first_crossing(t, y, level):
    """The first time y reaches level, linearly interpolated between the samples around it
    (t[0] if the record starts at or above it; nan if it never does)."""
    import numpy as np

    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    k = np.nonzero(y >= level)[0]
    if len(k) == 0:
        return float("nan")
    k = k[0]
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (level - y[k - 1]) * (t[k] - t[k - 1]) / (y[k] - y[k - 1]))


def whole_periods(y):
    """The samples of y from its first to its last upward crossing of its own mean: whole periods
    of an oscillation, over which the mean is its centre (a vibration about a static value).
    Returns (slice, number of periods); (None, 0) with fewer than two crossings."""
    import numpy as np

    y = np.asarray(y, dtype=float)
    m = np.mean(y)
    up = np.nonzero((y[:-1] < m) & (y[1:] >= m))[0]
    if len(up) < 2:
        return None, 0
    return slice(int(up[0]), int(up[-1]) + 1), len(up) - 1


def tip_loaded_strip(d, body=0):
    """(E, nu, H, a, P, D) of a cantilever strip deck under a tip force (cases/elastica): body
    @p body's material, its first box (thickness H = y extent), the loaded point a = the `tip`
    probe's x (the clamp line at x = 0), the `force` load's |y value| P (per unit width) and the
    plane-strain bending stiffness D = E H^3 / (12 (1 - nu^2))."""
    b = d["bodies"][body]
    m = b["material"]
    box = b["geometry"][0]["box"]
    H = box["max"][1] - box["min"][1]
    a = [p for p in d["probes"] if p["name"] == "tip"][0]["point"][0]
    P = abs([ld for ld in b["loads"] if ld["type"] == "force"][0]["value"][1])
    return m["young"], m["poisson"], H, a, P, m["young"] * H ** 3 / (12 * (1 - m["poisson"] ** 2))


def clamped_strip(d, body=0):
    """(L, t, q, D, w) of a clamped-clamped strip deck under a top traction and its weight
    (cases/hydrostatic_plate/hydrostatic_plate_dry.yml): the span L between the clamp lines (x max
    of the first constraint's region, x min of the second's), the thickness t (the first box's y
    extent), q = |traction y| + rho g t, D = E t^3 / (12 (1 - nu^2)) and the thin-plate mid-span
    deflection w = q L^4 / (384 D)."""
    b = d["bodies"][body]
    m = b["material"]
    box = b["geometry"][0]["box"]
    t = box["max"][1] - box["min"][1]
    cons = b["constraints"]
    L = (b["regions"][cons[1]["region"]]["box"]["min"][0]
         - b["regions"][cons[0]["region"]]["box"]["max"][0])
    q = (abs([ld for ld in b["loads"] if ld["type"] == "traction"][0]["value"][1])
         + m["density"] * abs(d["gravity"][1]) * t)
    D = m["young"] * t ** 3 / (12 * (1 - m["poisson"] ** 2))
    return L, t, q, D, q * L ** 4 / (384 * D)


def coupled_invariants(out, min_gap, name=""):
    """The fluid-structure coupling's invariants of the run in @out (its coupling and mass probes):
    no fluid particle within @min_gap solid spacings of an interior solid particle over the run,
    the action-reaction balance to round-off (1e-12) at every fluid step, the fluid's mass to
    1e-12; labels start with @name. Returns the coupling probe."""
    pre = f"{name}: " if name else ""
    cp = probes(out, "coupling")
    gap = cp["min_gap_inner"][1:]
    gap = gap[gap >= 0]
    check(f"{pre}closest fluid particle to an interior solid particle over the run [solid dp]",
          float(gap.min()), gap.min() >= min_gap, f">= {min_gap}")
    g0 = cp["min_gap"][1:]
    print(f"info: {pre}closest fluid particle to any solid particle {g0[g0 >= 0].min():.3f} "
          f"solid dp (surface layer; Adami walls let free-surface particles sit inside the half "
          f"spacing)")
    bal = cp["balance"][1:]
    check(f"{pre}force balance, |F(fluid on solids) + F(solids on fluid)| / the sum of their "
          "magnitudes, largest over every fluid step", float(bal.max()), bal.max() <= 1e-12,
          "<= 1e-12 (round-off)")
    m = probes(out, "mass")["mass"]
    check(f"{pre}fluid mass drift", (m.max() - m.min()) / m[0],
          (m.max() - m.min()) / m[0] < 1e-12, "< 1e-12")
    if "pinned" in cp:
        print(f"info: {pre}pairs held by the multipliers, most at one step "
              f"{int(cp['pinned'].max())}, in {int((cp['pinned'] > 0).sum())} of "
              f"{len(cp['pinned'])} rows")
    return cp
