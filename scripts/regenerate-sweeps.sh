#!/usr/bin/env bash
# Re-runs every committed sweep from nothing and copies its tables (summary.csv, boundary.csv,
# timing.csv, spec.json, and facets/*/ tables) into results/, so that they are the current
# build's: tests/results_current.rs fails until they are. The figures are redrawn from the
# copied tables by `vesphase plot` (scripts/plot-committed.sh). Prints each sweep's wall time.
#
# Usage: [JOBS=N] [VESPHASE=BIN] scripts/regenerate-sweeps.sh [WORK]   (WORK default: a fresh temp folder;
# the sweeps' full folders, points included, are left there)
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-$(mktemp -d /tmp/vesphase-regenerate.XXXXXX)}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 1)}
# VESPHASE: a binary to use (e.g. a copy, so that building on meanwhile does not mix builds).
if [ -z "${VESPHASE:-}" ]; then
  cargo build --release -q -p vesphase-cli --bin vesphase
fi
vesphase=${VESPHASE:-$PWD/target/release/vesphase}

# sweep file → committed folder
pairs=(
  "sweeps/tg-phase-paper.json results/paper/fig4-sweep"
  "sweeps/tg-phase-paper-numerics.json results/paper/fig4-numerics-sweep"
  "sweeps/shear-critical-nu.json results/reduced-area/shear-critical-nu"
  "sweeps/shear-critical-nu-fine.json results/reduced-area/shear-critical-nu-fine"
  "sweeps/shear-critical-ca.json results/reduced-area/shear-critical-ca"
  "sweeps/tg-phase-nu.json results/reduced-area/tg-phase-nu"
)
for pair in "${pairs[@]}"; do
  read -r spec dest <<<"$pair"
  name=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["name"])' "$spec")
  start=$SECONDS
  # Exit 3: every point ran and some failed; their rows say so, and the tables are still made.
  "$vesphase" sweep "$spec" --results "$work" --jobs "$jobs" || [ $? -eq 3 ]
  echo "$spec: $((SECONDS - start)) s wall" >&2
  mkdir -p "$dest"
  for f in summary.csv boundary.csv timing.csv spec.json; do cp "$work/$name/$f" "$dest/"; done
  if [ -d "$work/$name/facets" ]; then
    for facet in "$work/$name/facets"/*/; do
      mkdir -p "$dest/facets/$(basename "$facet")"
      for f in summary.csv boundary.csv timing.csv; do cp "$facet/$f" "$dest/facets/$(basename "$facet")/"; done
    done
  fi
done
echo "sweeps in $work" >&2
