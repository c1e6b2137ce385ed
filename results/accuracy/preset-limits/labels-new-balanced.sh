#!/usr/bin/env bash
# Full-duration label check (early stop) of the new balanced (N 48, tolerance 1e-3, dt <= 5e-3) on
# the ten label scenes and the sweep's nine formerly failing points (sweep-points/).
# Usage (from the checkout): results/accuracy/preset-limits/labels-new-balanced.sh [OUT]
# OUT (default /tmp/labels) receives the scenes, runs and logs, and a "NAME-TAG rc= wall=" line per
# run in OUT/results.txt; `results/accuracy/preset-limits/summary.py OUT` prints the per-run table
# (runs.md) from them. One call of scripts/rerun-points.sh.
# The runs recorded here predate the shape filter (on by default now): add "shape_filter": false to
# a resolution to repeat them as they were.
exec scripts/rerun-points.sh --force --out "${1:-/tmp/labels}" --res 'bA={"points": 48, "tolerance": 1e-3, "dt": 5e-3, "order": 2, "area_length_correction": true}' sweeps/scenes/shear-lambda2-ca2.json results/accuracy/preset-limits/shear-lambda6-ca2.json sweeps/scenes/tg-grid-ca{0.1,17,80}-lambda{1,26.8}.json sweeps/scenes/tg-lambda{1,10}-ca17.json results/accuracy/preset-limits/sweep-points/ca{80-l3.7276,80-l7.1969,80-l13.895,80-l26.827,80-l51.7947,80-l100,22.1567-l3.7276,22.1567-l100,6.1365-l3.7276}.json
