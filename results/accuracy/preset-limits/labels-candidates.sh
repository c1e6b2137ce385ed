#!/usr/bin/env bash
# Full-duration label check (early stop) on the eight Taylor-Green label scenes: the old balanced
# against two candidates, N 48 and N 32 at tolerance 1e-2, dt <= 1e-2.
# Usage (from the checkout): results/accuracy/preset-limits/labels-candidates.sh [OUT]
# OUT (default /tmp/labels) receives the scenes, runs and logs, and a "NAME-TAG rc= wall=" line per
# run in OUT/results.txt; `results/accuracy/preset-limits/summary.py OUT` prints the per-run table
# (runs.md) from them. One call of scripts/rerun-points.sh.
# "old" is the balanced preset as it was then (N 48, tolerance 1e-3, dt <= 2e-3), written out:
# `{"preset": "balanced"}` now means the new one.
# The runs recorded here predate the shape filter (on by default now): add "shape_filter": false to
# a resolution to repeat them as they were.
exec scripts/rerun-points.sh --force --out "${1:-/tmp/labels}" --res 'old={"points": 48, "tolerance": 1e-3, "dt": 2e-3, "order": 2, "area_length_correction": true}' --res 'b1e-2={"points": 48, "tolerance": 1e-2, "dt": 1e-2, "order": 2, "area_length_correction": true}' --res 'f1e-2={"points": 32, "tolerance": 1e-2, "dt": 1e-2, "order": 2, "area_length_correction": true}' sweeps/scenes/tg-grid-ca{0.1,17,80}-lambda{1,26.8}.json sweeps/scenes/tg-lambda{1,10}-ca17.json
