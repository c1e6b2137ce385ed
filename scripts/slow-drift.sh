#!/usr/bin/env bash
# The slow tumbling vesicles of the paper's grid (docs/rates.md): each point's sweep scene
# (sweeps/tg-phase-paper.json's base with its exact Ca and λ from the committed
# results/paper/fig4-sweep/summary.csv, as the sweep builds it) run
#   long:      at the sweep's resolution (`balanced`) for 2000–5000 time units (4–10 × the
#              sweep's horizon; the third field of each POINTS entry), no early stop;
#   accurate:  at the `accurate` preset (N = 96, tolerance 1e-5, Δt ≤ 1e-3) for the third
#              field of each ACCURATE entry, no early stop: the convergence check of the rate
#              over the sweep's window.
# Then the windows example prints, per run, the label and rate at each horizon and over each
# successive window (`crates/classify/examples/windows.rs`).
#
# Usage (from the checkout): scripts/slow-drift.sh OUT [JOBS]
#   POINTS="0.01:7.197:5000 …" (Ca:λ:duration, Ca and λ to 4 significant digits as summary.csv
#   rounds them), ACCURATE="…" (the same for the `accurate` runs) override the defaults, which
#   are the runs of docs/rates.md.
# Runs that already have a summary.json in OUT are not run again.
set -euo pipefail
out=$(realpath -m "${1:?usage: scripts/slow-drift.sh OUT [JOBS]}")
cd "$(dirname "$0")/.."
jobs=${2:-2}
points=${POINTS:-"0.01:7.197:5000 0.03611:100:3000 0.1304:26.83:2000 0.4707:3.728:5000 0.4707:13.89:2000 1.7:100:2000"}
accurate=${ACCURATE:-"0.01:7.197:500 0.1304:26.83:210 1.7:100:210"}
bin=target/release/vesphase
cargo build --release -q -p vesphase-cli --bin vesphase
cargo build --release -q -p vesphase-classify --example windows
mkdir -p "$out"
PYTHONPATH=scripts python3 - "$out" "$points" "$accurate" <<'PY'
import json, sys
from grid_scene import grid_scene
out, points, accurate = sys.argv[1:4]
for kind, wanted in (("long", points), ("accurate", accurate)):
    for w in wanted.split():
        ca, lam, t = w.split(":")
        scene = grid_scene("sweeps/tg-phase-paper.json", ca, lam, t)
        if kind == "accurate":
            # The preset replaces the resolution whole, as the agreement runs do.
            scene["resolution"] = {"preset": "accurate"}
        json.dump(scene, open(f"{out}/{kind}-ca{ca}-lambda{lam}.json", "w"), indent=1)
PY
ls "$out"/*.json | sed 's/\.json$//' | xargs -P "$jobs" -I{} sh -c \
  "test -f {}/summary.json || $bin run {}.json --out {} --no-early-stop > {}.log 2>&1 || true"
for d in "$out"/long-* "$out"/accurate-*; do
  if [ -d "$d" ]; then
    target/release/examples/windows "$d" 500 500,1000,2000,3000,5000
    echo
  fi
done
