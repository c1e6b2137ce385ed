#!/usr/bin/env bash
# Runs `vesphase accuracy` on several scenes with the same options, one after the other: each
# scene's ladder goes to results/accuracy/PREFIX-NAME/. The step-size table and the 30-time-unit
# ladder (results/accuracy/step-size.sh, results/accuracy/ladder-30.sh) are calls of this script.
#
# Usage (from the checkout): scripts/accuracy-ladder.sh PREFIX SCENE... -- [ACCURACY OPTIONS...]
#   SCENE   a scene name of sweeps/scenes/ (tg-lambda1-ca17) or a scene file (NAME.json)
#   after --, the options of `vesphase accuracy` for every scene, e.g.
#           --duration 30 --no-grid --fixed-dt 1e-3,2e-3 --orders 1,2 --step-points 32 --jobs 1 --force
# The binary: $VESPHASE if set, else target/release/vesphase of this checkout. Stops at the first
# ladder that fails.
set -euo pipefail
if [[ $# -lt 2 || $1 == -* ]]; then
  sed -n '6,9p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
prefix=$1
shift
scenes=()
while [[ $# -gt 0 && $1 != -- ]]; do
  scenes+=("$1")
  shift
done
[[ $# -gt 0 ]] && shift # the --
[[ ${#scenes[@]} -gt 0 ]] || { echo "no scene given" >&2; exit 2; }
bin=${VESPHASE:-target/release/vesphase}
for s in "${scenes[@]}"; do
  if [[ $s == *.json ]]; then file=$s; name=$(basename "$s" .json); else file=sweeps/scenes/$s.json; name=$s; fi
  "$bin" accuracy "$file" --out "results/accuracy/$prefix-$name" "$@"
done
