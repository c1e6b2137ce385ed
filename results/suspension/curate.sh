#!/bin/bash
# Copies what is committed of the crowd sweeps from a results root (default results/, where
# `vesphase sweep sweeps/tg-crowd*.json` writes) into results/suspension/: each sweep's tables,
# spec, maps, page and point figures (the CSVs of the runs stay behind: 10 MB a point), and the
# convergence runs' summaries. Run from the repository's root, after the sweeps and runs of
# results/suspension/run.sh.
set -euo pipefail
root=${1:-results}
for s in tg-crowd tg-crowd-mixture tg-crowd-region; do
  from=$root/$s; to=results/suspension/$s
  [ -d "$from" ] || { echo "no $from: run the sweep first" >&2; exit 1; }
  rm -rf "$to"; mkdir -p "$to"
  for f in summary.csv timing.csv boundary.csv spec.json phase-diagram.svg drift-rate.svg spreading.svg phase-diagram.html; do
    [ -f "$from/$f" ] && cp "$from/$f" "$to/"
  done
  if [ -d "$from/facets" ]; then
    for d in "$from"/facets/*/; do
      n=$(basename "$d"); mkdir -p "$to/facets/$n"
      for f in summary.csv boundary.csv phase-diagram.svg drift-rate.svg phase-diagram.html; do
        [ -f "$d/$f" ] && cp "$d/$f" "$to/facets/$n/"
      done
    done
    [ -f "$from/index.html" ] && cp "$from/index.html" "$to/"
  fi
  for d in "$from"/points/*/; do
    k=$(basename "$d")
    if [ -f "$d/trajectory.svg" ]; then mkdir -p "$to/points/$k"; cp "$d/trajectory.svg" "$to/points/$k/"; fi
  done
done
mkdir -p results/suspension/convergence
# The map's point the convergence runs refine: λ = 10, φ = 0.08, seed 1.
python3 - "$root" <<'PY'
import glob, json, shutil, sys
for p in glob.glob(f"{sys.argv[1]}/tg-crowd/points/*/summary.json"):
    s = json.load(open(p))["scene"]
    g = s["suspension"]
    if s["viscosity_ratio"] == 10 and g["area_fraction"] == 0.08 and g["seed"] == 1:
        shutil.copy(p, "results/suspension/convergence/n32.summary.json")
# ... and the mixture's: φ = 0.12, seed 1.
for p in glob.glob(f"{sys.argv[1]}/tg-crowd-mixture/points/*/summary.json"):
    g = json.load(open(p))["scene"]["suspension"]
    if g["area_fraction"] == 0.12 and g["seed"] == 1:
        shutil.copy(p, "results/suspension/convergence/mixture-n32.summary.json")
PY
for c in n48 dt005 mixture-n48; do cp "$root/convergence/$c/summary.json" "results/suspension/convergence/$c.summary.json"; done
echo "copied into results/suspension/"
