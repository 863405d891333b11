#!/usr/bin/env bash
# bench/run_coupling_methods.sh - the two coupling methods on one deck, run alternately (wall,
# pinball, wall, pinball, ...) on one core: wall time of each run (process) and its steps, so
# that the pinball method's cost over the wall method's is measured in one interleaved series. Default: the elastic obstacle at the
# ctest's resolution (fluid 4 mm, obstacle 2 mm) to 0.6 s.
# Usage: bench/run_coupling_methods.sh [sphfsi] [pairs]
set -euo pipefail
cd "$(dirname "$0")/.."
SPHFSI=${1:-build/sphfsi}
PAIRS=${2:-2}
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg)"
R=(--set bodies.0.spacing=0.004 --set bodies.1.spacing=0.004
   --set "bodies.1.geometry.0.box.min=[-0.012,-0.012]" --set "bodies.1.geometry.0.box.max=[0.596,0.4]"
   --set solver.end_time=0.6 --set output.snapshot_interval=0)
for p in $(seq "$PAIRS"); do
  for m in wall pinball; do
    out=out/bench_methods_$m
    t0=$(date +%s.%N)
    taskset -c 0 "$SPHFSI" run cases/elastic_obstacle/elastic_obstacle.yml --out $out --overwrite \
      --quiet "${R[@]}" --set coupling.method=$m
    t1=$(date +%s.%N)
    /usr/bin/python3 - "$out" "$m" "$t0" "$t1" <<'PY'
import json, sys
out, m, t0, t1 = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
s = json.load(open(out + "/summary.json"))
print(f"{m:8s} process {t1 - t0:7.2f} s  loop {s['volatile']['wall_s']:7.2f} s  "
      f"steps {s['steps']}")
PY
  done
done
