#!/usr/bin/env bash
# Is the paper's numerics' outward drift its time step? Two tumbling points of the grid
# (Ca = 0.13, λ = 13.9 and Ca = 0.01, λ = 100) at sweeps/tg-phase-paper-numerics.json's settings
# (N = 32, correction and redistribution, no shape filter) for 100 time units: first order at
# Δt = 1e-3, 5e-4, 2.5e-4, and SBDF2 at Δt = 1e-3; then the windows example prints each run's
# drift rate over the 100 time units (docs/rates.md, "It is the time step").
# Usage (from the checkout): scripts/first-order-dt.sh OUT
set -euo pipefail
out=$(realpath -m "${1:?usage: scripts/first-order-dt.sh OUT}")
cd "$(dirname "$0")/.."
cargo build --release -q -p vesphase-cli --bin vesphase
cargo build --release -q -p vesphase-classify --example windows
mkdir -p "$out"
PYTHONPATH=scripts python3 - "$out" <<'PY'
import json, sys
from grid_scene import grid_scene
out = sys.argv[1]
for ca, lam in [("0.1304", "13.89"), ("0.01", "100")]:
    for name, res in [("o1-dt1e-3", {"dt": 1e-3}), ("o1-dt5e-4", {"dt": 5e-4}),
                      ("o1-dt2.5e-4", {"dt": 2.5e-4}), ("o2-dt1e-3", {"dt": 1e-3, "order": 2})]:
        scene = grid_scene("sweeps/tg-phase-paper-numerics.json", ca, lam, 100, res)
        json.dump(scene, open(f"{out}/ca{ca}-lambda{lam}-{name}.json", "w"), indent=1)
PY
for f in "$out"/*.json; do
  d=${f%.json}
  test -f "$d/summary.json" || target/release/vesphase run "$f" --out "$d" --force --no-early-stop > "$d.log" 2>&1 || true
  echo "$(basename "$d"): $(target/release/examples/windows "$d" 25 100 | sed -n 4p)"
done
