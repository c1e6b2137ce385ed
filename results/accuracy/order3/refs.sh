#!/usr/bin/env bash
# Reference runs at the points of the paper's grid whose labels differ between the committed
# map (`balanced`, SBDF2) and the candidate map of issue #32 (the mean of SBDF2 and SBDF3 with
# steps up to 1e-2, results/accuracy/order3/tg-phase-paper-mean.json): each point at
# `accurate` (N = 96), at the mean with a fixed Δt = 2.5e-3, at `balanced` and at the
# candidate, early stop on as in a sweep. Summaries are collected into
# results/accuracy/order3/refs/; refs_table.py prints the table of docs/rates.md.
#
# Usage (from the checkout): results/accuracy/order3/refs.sh SWEEP_DIR [OUT]
#   SWEEP_DIR  a results folder of sweeps/tg-phase-paper.json that holds points/ (the committed
#              one holds only its tables: make one with
#              `vesphase sweep sweeps/tg-phase-paper.json --results DIR`, then DIR/tg-phase-paper)
#   OUT        scratch folder (default /tmp/order3-refs); JOBS runs at a time (default 2)
set -euo pipefail
sweep=$1
out=${2:-/tmp/order3-refs}
scripts/rerun-points.sh --out "$out" --jobs "${JOBS:-2}" --sweep "$sweep" \
  --collect results/accuracy/order3/refs \
  --res 'accurate={"preset": "accurate"}' \
  --res 'mean-dt2.5e-3={"points": 48, "dt": 2.5e-3, "order": 3, "sbdf3_weight": 0.5, "area_length_correction": true}' \
  --res 'balanced={"preset": "balanced"}' \
  --res 'mean-tol1e-3-max1e-2={"preset": "balanced", "dt": 1e-2, "order": 3, "sbdf3_weight": 0.5}' \
  0.01:3.728 0.01:7.197 0.01:13.89 0.01:26.83 0.01:37.28 0.01:43.94 0.01:51.79 0.01:100 \
  0.03611:19.31 0.03611:43.94 0.06861:13.89 0.1304:5.179 0.1304:6.629 22.16:7.197 58.04:100
