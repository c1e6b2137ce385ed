#!/usr/bin/env bash
# The drift rate against the time step for SBDF2, SBDF3 and their mean (issue #32): three points of the
# paper's grid — a slow tumbler (Ca = 0.4707, λ = 13.89, the issue's point), a fast
# tank-treader (Ca = 0.4707, λ = 1) and the Ca = 80 corner (λ = 13.89) — each at N = 48 with the
# presets' aids (area/length correction, redistribution, shape filter), run without early stop
# at fixed steps, adaptively, and at `accurate` (N = 96). Summaries are collected into
# results/accuracy/order3/runs/; results/accuracy/order3/table.py prints the tables of
# docs/speed-accuracy.md from them.
#
# Usage (from the checkout): results/accuracy/order3/ladder.sh [OUT] (scratch folder, default
# /tmp/order3); JOBS (default 2) runs at a time; VESPHASE the binary.
set -euo pipefail
out=${1:-/tmp/order3}
here=results/accuracy/order3
mkdir -p "$out/scenes"
res=()
for o in 2 3; do
  for dt in 1.25e-3 2.5e-3 5e-3 1e-2 2e-2; do
    res+=(--res "o$o-dt$dt={\"points\": 48, \"dt\": $dt, \"order\": $o, \"area_length_correction\": true}")
  done
  for tol in 1e-3 1e-2; do
    for dt in 5e-3 2e-2; do
      res+=(--res "o$o-tol$tol-max$dt={\"points\": 48, \"dt\": $dt, \"tolerance\": $tol, \"order\": $o, \"area_length_correction\": true}")
    done
  done
done
# The mean of the two schemes (SBDF3's weight θ = 1/2): fixed steps, and adaptive as the paper
# sweep's candidate runs it (the balanced preset's tolerance with steps up to 1e-2).
for dt in 2.5e-3 5e-3 1e-2 2e-2; do
  res+=(--res "mean-dt$dt={\"points\": 48, \"dt\": $dt, \"order\": 3, \"sbdf3_weight\": 0.5, \"area_length_correction\": true}")
done
res+=(--res 'mean-tol1e-3-max1e-2={"preset": "balanced", "dt": 1e-2, "order": 3, "sbdf3_weight": 0.5}')
res+=(--res 'accurate={"preset": "accurate"}')
# point name, Ca and λ (4 significant digits, as summary.csv gives them), duration
for p in "slow-tumbler 0.4707 13.89 300" "tank-treader 0.4707 1 150" "corner 80 13.89 300"; do
  read -r name ca lam duration <<< "$p"
  python3 -c "
import json, sys
sys.path.insert(0, 'scripts')
from grid_scene import grid_scene
json.dump(grid_scene('sweeps/tg-phase-paper.json', '$ca', '$lam', $duration), open('$out/scenes/$name.json', 'w'), indent=1)"
  scripts/rerun-points.sh --out "$out/runs" --jobs "${JOBS:-2}" --no-early-stop \
    --collect "$here/runs" "${res[@]}" "$out/scenes/$name.json"
done
