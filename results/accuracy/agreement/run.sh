#!/bin/bash
# The labels of the paper sweep (`balanced`, N escalated where a point needed it) against the
# `accurate` preset (N = 96, tolerance 1e-5, Δt ≤ 1e-3) on 14 points spanning the grid: its four
# corners, the λ = 1.93 / 3.73 band at three Ca, the Ca = 80 column, and two outward-migrating
# points at Ca = 1.7.
# Each point is its sweep scene with only `resolution` replaced, run by `vesphase run` (early
# stop on, as in the sweep), for at most LIMIT seconds of wall time (default 900; then it is
# interrupted and recorded as not finished): scripts/rerun-points.sh does this. Runs go to
# results/agreement-runs/ (not committed); their summary.json files and the table are copied
# here. A point with a summary.json there is not run again.
# Usage (from the checkout): results/accuracy/agreement/run.sh [SWEEP_DIR] [JOBS] [LIMIT]
set -euo pipefail
sweep=${1:-results/tg-phase-paper}
here=results/accuracy/agreement
# Ca:λ as the sweep's summary.csv gives them to 4 significant digits.
scripts/rerun-points.sh --sweep "$sweep" --jobs "${2:-2}" --limit "${3:-900}" --out results/agreement-runs \
  --collect "$here" --res '={"preset": "accurate"}' 0.01:1 0.01:100 80:1 80:100 0.4707:1.931 0.4707:3.728 \
  6.137:1.931 6.137:3.728 22.16:1.931 22.16:3.728 80:3.728 80:13.89 1.7:3.728 1.7:26.83
python3 "$here/table.py" "$sweep" "$here" > "$here/table.md"
cat "$here/table.md"
