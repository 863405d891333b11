#!/usr/bin/env bash
# bench/run_tlsph_ab.sh - two sphfsi builds on the TLSPH beam (bench/beam_3d.yml: 33,750
# particles, 29 bonds, 1000 steps, one process), alternating A B A B ... so that both see the
# same machine state; both gradient weights (quadratic, the default, and linear). Prints one
# line per run: build, weights, particle-steps/s, wall, memory peak.
# Usage: bench/run_tlsph_ab.sh A_SPHFSI B_SPHFSI [pairs (default 3)]
set -euo pipefail
cd "$(dirname "$0")/.."
A=$1 B=$2 N=${3:-3}
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg)"
for rep in $(seq "$N"); do
  for g in quadratic linear; do
    for which in A B; do
      bin=$A; [ $which = B ] && bin=$B
      out=$("$bin" run bench/beam_3d.yml --out out/bench_ab_$which --overwrite --set bodies.0.gradient=$g)
      ps=$(echo "$out" | sed -n 's/.*wall (\(.*\) particle-steps\/s).*/\1/p')
      wall=$(echo "$out" | sed -n 's/.* in \([0-9.]*\) s wall.*/\1/p')
      mem=$(echo "$out" | sed -n 's/.*memory peak \([0-9.]* MiB = [0-9]* bytes\/particle\).*/\1/p')
      split=$(echo "$out" | sed -n 's/sphfsi: time split: //p' | cut -d, -f2,3)
      echo "pair $rep $g $which: $ps particle-steps/s, $wall s wall,$split; $mem"
    done
  done
done
