#!/usr/bin/env bash
# Full-duration label check (early stop) of the candidate N 48, tolerance 5e-2, dt <= 1e-2 on the
# ten label scenes.
# Usage (from the checkout): results/accuracy/preset-limits/labels-tol5e-2.sh [OUT]
# OUT (default /tmp/labels) receives the scenes, runs and logs, and a "NAME-TAG rc= wall=" line per
# run in OUT/results.txt; `results/accuracy/preset-limits/summary.py OUT` prints the per-run table
# (runs.md) from them. One call of scripts/rerun-points.sh.
# The runs recorded here predate the shape filter (on by default now): add "shape_filter": false to
# a resolution to repeat them as they were.
exec scripts/rerun-points.sh --force --out "${1:-/tmp/labels}" --res 'b5e-2={"points": 48, "tolerance": 5e-2, "dt": 1e-2, "order": 2, "area_length_correction": true}' sweeps/scenes/shear-lambda2-ca2.json results/accuracy/preset-limits/shear-lambda6-ca2.json sweeps/scenes/tg-grid-ca{0.1,17,80}-lambda{1,26.8}.json sweeps/scenes/tg-lambda{1,10}-ca17.json
