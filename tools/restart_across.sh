#!/usr/bin/env bash
# tools/restart_across.sh OLD_SPHFSI NEW_SPHFSI NAME DECK EVERY [--set k=v ...]
# Checkpoints of one build restart in another: OLD runs DECK to its end writing a checkpoint
# every EVERY steps (the newest 16 kept); NEW restarts from the oldest kept one in a copy of the
# run's folder; every probe file must then equal OLD's uninterrupted run byte for byte. Exit 0
# when identical. Scratch folder: ${FSI_CKX_DIR:-/tmp/restart_across}/NAME.
set -uo pipefail
old=$1 new=$2 name=$3 deck=$4 every=$5
shift 5
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
d=${FSI_CKX_DIR:-/tmp/restart_across}/$name
rm -rf "$d" && mkdir -p "$d"
ck_sets=(--set "output.checkpoint_steps=$every" --set output.checkpoint_keep=16)
"$old" run "$deck" --out "$d/full" --quiet "${ck_sets[@]}" "$@" || { echo "$name: OLD run failed"; exit 1; }
ck=$(ls "$d"/full/checkpoints/*_*.h5 | sort | head -1)
cp -r "$d/full" "$d/restarted" # the restart cuts the probe files back to the checkpoint's rows
"$new" run "$deck" --out "$d/restarted" --quiet --restart "$ck" "${ck_sets[@]}" "$@" >"$d/log" 2>&1 ||
  { echo "$name: NEW restart failed:"; cat "$d/log"; exit 1; }
bad=0
for f in "$d"/full/probes/*.csv; do
  cmp -s "$f" "$d/restarted/probes/$(basename "$f")" || { echo "$name: DIFF $(basename "$f")"; bad=1; }
done
echo "$name: restart from $(basename "$ck"): $([ $bad = 0 ] && echo identical || echo DIFFERENT)"
exit $bad
