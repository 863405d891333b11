#!/usr/bin/python3
"""OUT/summary.json (app/summary.c) against its schema (docs/summary.schema.json) and the run:
usage: check_summary.py SPHFSI WORK MPIRUN
1. A finished run (the FE cantilever from a Gmsh file): complete, exit "end time", the mesh file
   among the inputs with its SHA-256, each probe column's min, max and final equal to its CSV's,
   the energy invariant present.
2. A run that blows up (the same strip at 10x its stable step): not complete, exit "numerical
   failure" with the message naming body and particle, a non-finite maximum as null.
3. A coupled run on 2 ranks (the reduced gate to 5 ms): ranks 2, the body counts summed over the
   ranks (the deck's), the fluid mass and coupling balance invariants at round-off."""
import csv
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys

import jsonschema

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sphfsi, work, mpirun = sys.argv[1], sys.argv[2], sys.argv[3]
schema = json.load(open(os.path.join(root, "docs", "summary.schema.json")))
failures = []


def check(what, ok, detail=""):
    print(("ok: " if ok else "FAIL: ") + what + ("" if ok else f" ({detail})"))
    if not ok:
        failures.append(what)


def summary(out):
    d = json.load(open(os.path.join(out, "summary.json")))
    try:
        jsonschema.validate(d, schema)
        check(f"{os.path.basename(out)}: summary.json valid against the schema", True)
    except jsonschema.ValidationError as e:
        check(f"{os.path.basename(out)}: summary.json valid against the schema", False, e.message)
    return d


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")

# 1. a finished run
deck = os.path.join(root, "cases", "fe_cantilever", "cantilever_msh.yml")
out = os.path.join(work, "done")
subprocess.run([sphfsi, "run", deck, "--out", out, "--quiet"], check=True)
d = summary(out)
check("complete, exit 'end time'", d["complete"] and d["exit"]["reason"] == "end time", d["exit"])
mesh = [f for f in d["inputs"]["files"] if f["path"].endswith("strip.msh")]
want = hashlib.sha256(open(os.path.join(root, "cases", "fe_cantilever", "strip.msh"), "rb")
                      .read()).hexdigest()
check("the mesh file among the inputs with its SHA-256", mesh and mesh[0]["sha256"] == want, mesh)
worst = 0.0
for name, cols in d["probes"].items():
    rows = list(csv.DictReader(open(os.path.join(out, "probes", name + ".csv"))))
    for col, st in cols.items():
        v = [float(r[col]) for r in rows]
        for key, ref in (("min", min(v)), ("max", max(v)), ("final", v[-1])):
            worst = max(worst, abs(st[key] - ref) / max(abs(ref), 1e-300) if ref else abs(st[key]))
check("every probe column's min, max and final equal its CSV's (relative, CSV's 17 digits)",
      worst <= 1e-15, worst)
check("the energy invariant", "energy_drift.energy" in d["invariants"] and
      d["invariants"]["energy_drift.energy"] < 1e-4, d["invariants"])

# 2. a blow-up
out = os.path.join(work, "blowup")
p = subprocess.run([sphfsi, "run", os.path.join(root, "cases", "fe_cantilever", "cantilever_beam.yml"),
                    "--out", out, "--quiet", "--set", "solver.dt=2e-4"], capture_output=True, text=True)
check("the blown-up run exits 1", p.returncode == 1, p.returncode)
d = summary(out)
check("not complete, exit 'numerical failure' naming the body and particle",
      not d["complete"] and d["exit"]["reason"] == "numerical failure" and
      "body 'strip', particle" in (d["exit"]["message"] or ""), d["exit"])
check("its non-finite speed is null", d["bodies"][0]["max"].get("speed", 0) is None, d["bodies"])

# 3. two ranks, coupled
out = os.path.join(work, "np2")
gate = os.path.join(root, "cases", "elastic_gate", "elastic_gate.yml")
subprocess.run([mpirun, "-np", "2", sphfsi, "run", gate, "--out", out, "--quiet",
                "--set", "bodies.0.spacing=0.0025", "--set", "bodies.1.spacing=0.0025",
                "--set", "bodies.1.geometry.0.box.min=[-0.0075,-0.0075]",
                "--set", "bodies.1.geometry.0.box.max=[0.5075,0.2]",
                "--set", "solver.end_time=0.005", "--set", "output.snapshot_interval=0"],
               check=True, env=env)
d = summary(out)
check("ranks 2, complete", d["ranks"] == 2 and d["complete"], (d["ranks"], d["complete"]))
counts = {b["name"]: b["particles"] for b in d["bodies"]}
check("the particle counts summed over the ranks (water 80 x 28 = 2240, gate 4 x 120 = 480)",
      counts.get("water") == 2240 and counts.get("gate") == 480, counts)
owning = {b["name"]: b["ranks_owning"] for b in d["bodies"]}
check("each body owned on both ranks (the water split by regions, the gate by bisection)",
      owning.get("water") == 2 and owning.get("gate") == 2, owning)
inv = d["invariants"]
check("mass drift and coupling balance at round-off",
      inv.get("mass_drift.mass", 1) < 1e-12 and inv.get("coupling_balance.coupling", 1) < 1e-12, inv)
check("the volatile fields apart", set(d["volatile"]) == {"wall_s", "date", "host"}, d["volatile"])

if failures:
    print("failed: " + ", ".join(failures))
    sys.exit(1)
