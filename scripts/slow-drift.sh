#!/usr/bin/env bash
# The slow tumbling vesicles of the paper's grid (docs/rates.md): each point's sweep scene
# (sweeps/tg-phase-paper.json's base with its exact Ca and λ from the committed
# results/paper/fig4-sweep/summary.csv, as the sweep builds it) run
#   long:      at the sweep's resolution (`balanced`) for DURATION time units (default 5000,
#              10 × the sweep's horizon), no early stop;
#   accurate:  at the `accurate` preset (N = 96, tolerance 1e-5, Δt ≤ 1e-3) for ACC_DURATION
#              (default 300), no early stop: the convergence check of the rate over the same
#              window.
# Then the windows example prints, per run, the label and rate at each horizon and over each
# successive window (`crates/classify/examples/windows.rs`).
#
# Usage (from the checkout): scripts/slow-drift.sh OUT [JOBS]
#   POINTS="0.01:7.197 …" (Ca:λ to 4 significant digits, as summary.csv rounds them)
#   ACCURATE="…" (the subset also run at `accurate`), DURATION, ACC_DURATION override.
# Runs that already have a summary.json in OUT are not run again.
set -euo pipefail
out=${1:?usage: scripts/slow-drift.sh OUT [JOBS]}
jobs=${2:-2}
points=${POINTS:-"0.01:7.197 0.03611:100 0.1304:26.83 0.4707:3.728 0.4707:13.89 1.7:100"}
accurate=${ACCURATE:-"0.01:7.197 0.1304:26.83 1.7:100"}
duration=${DURATION:-5000}
acc_duration=${ACC_DURATION:-300}
bin=target/release/vesphase
cargo build --release -q -p vesphase-cli --bin vesphase
cargo build --release -q -p vesphase-classify --example windows
mkdir -p "$out"
python3 - "$out" "$duration" "$acc_duration" "$points" "$accurate" <<'PY'
import json, sys
out, duration, acc_duration, points, accurate = sys.argv[1:6]
import csv
spec = json.load(open("sweeps/tg-phase-paper.json"))
# The exact Ca and λ of each point, as the sweep computed them (its committed summary.csv).
rows = list(csv.DictReader(open("results/paper/fig4-sweep/summary.csv")))
def exact(ca, lam):
    for r in rows:
        if f"{float(r['capillary']):.4g}" == ca and f"{float(r['viscosity_ratio']):.4g}" == lam:
            return float(r["capillary"]), float(r["viscosity_ratio"])
    sys.exit(f"no point Ca = {ca}, λ = {lam} in results/paper/fig4-sweep/summary.csv")
for kind, wanted, t in (("long", points, duration), ("accurate", accurate, acc_duration)):
    for w in wanted.split():
        ca, lam = w.split(":")
        scene = json.loads(json.dumps(spec["base"]))
        scene["capillary"], scene["viscosity_ratio"] = exact(ca, lam)
        scene["duration"] = float(t)
        if kind == "accurate":
            scene["resolution"] = {"preset": "accurate"}
        json.dump(scene, open(f"{out}/{kind}-ca{ca}-lambda{lam}.json", "w"), indent=1)
PY
ls "$out"/*.json | sed 's/\.json$//' | xargs -P "$jobs" -I{} sh -c \
  "test -f {}/summary.json || $bin run {}.json --out {} --no-early-stop > {}.log 2>&1 || true"
for d in "$out"/long-* "$out"/accurate-*; do
  [ -d "$d" ] && target/release/examples/windows "$d" 500 500,1000,2000,5000 && echo
done
