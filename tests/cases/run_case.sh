#!/usr/bin/env bash
# run_case.sh SPHFSI OUTDIR DECK CHECK.py [--set k=v ...] -- [check args]
# Runs the deck into a fresh OUTDIR (on FSI_NP ranks through FSI_MPIRUN if FSI_NP is set), then
# the check script on it.
set -euo pipefail
sphfsi=$1 out=$2 deck=$3 check=$4
shift 4
run_args=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do run_args+=("$1"); shift; done
[ $# -gt 0 ] && shift
rm -rf "$out"
launch=()
[ -n "${FSI_NP:-}" ] && launch=("${FSI_MPIRUN:-mpirun}" -np "$FSI_NP")
"${launch[@]}" "$sphfsi" run "$deck" --out "$out" --quiet "${run_args[@]}"
export FSI_SPHFSI="$sphfsi" FSI_DECK="$deck"
exec "${FSI_PYTHON:-/usr/bin/python3}" "$check" "$out" "$@"
