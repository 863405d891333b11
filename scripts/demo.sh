#!/usr/bin/env bash
# scripts/demo.sh - set up (packages, build) and run the demo case: for now the 3D TLSPH
# cantilever under large deflection. Prints where the ParaView file and the PNG plot are.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
scripts/setup.sh
OUT=out/demo_cantilever
rm -rf "$OUT"
build/sphfsi run cases/cantilever_3d/cantilever_3d.yml --out "$OUT" --set bodies.0.spacing=0.02
/usr/bin/python3 tools/plot_probe.py "$OUT/probes/tip.csv" --columns u_z --ylabel "tip deflection u_z [m]" \
  --title "3D TLSPH cantilever, tip deflection" --out "$OUT/tip.png"
echo
echo "demo: ParaView file: $PWD/$OUT/snapshot.xdmf"
echo "demo: plot:          $PWD/$OUT/tip.png"
