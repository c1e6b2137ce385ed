#!/bin/bash
# Issue #12: the labels of the paper sweep (`balanced`, N escalated where a point needed it)
# against the `accurate` preset (N = 96, tolerance 1e-5, Δt ≤ 1e-3) on 12 points spanning the
# grid: its four corners, the λ = 1.93 / 3.73 band at three Ca, the Ca = 80 column, and two
# outward-migrating points at Ca = 1.7.
# Each point is its sweep scene with only `resolution` replaced, run by `vesphase run` (early
# stop on, as in the sweep), for at most LIMIT seconds of wall time (default 900; then it is
# interrupted and recorded as not finished). Runs go to results/agreement-runs/ (not committed);
# their summary.json files and the table are copied here. A point with a summary.json there
# is not run again.
# Usage (from the checkout): results/accuracy/agreement/run.sh [SWEEP_DIR] [JOBS] [LIMIT]
set -euo pipefail
sweep=${1:-results/tg-phase-paper}
jobs=${2:-2}
limit=${3:-900}
here=results/accuracy/agreement
runs=results/agreement-runs
bin=target/release/vesphase
mkdir -p "$runs"
# Ca:λ as the sweep's summary.csv gives them to 4 significant digits.
points="0.01:1 0.01:100 80:1 80:100 0.4707:1.931 0.4707:3.728 6.137:1.931 6.137:3.728 \
22.16:1.931 22.16:3.728 80:3.728 80:13.89 1.7:3.728 1.7:26.83"
python3 - "$sweep" "$runs" $points <<'PY'
import csv, json, sys
sweep, runs, wanted = sys.argv[1], sys.argv[2], sys.argv[3:]
rows = {(f"{float(r['capillary']):.4g}", f"{float(r['viscosity_ratio']):.4g}"): r
        for r in csv.DictReader(open(f"{sweep}/summary.csv"))}
for w in wanted:
    ca, lam = w.split(":")
    r = rows[(ca, lam)]
    scene = json.load(open(f"{sweep}/points/{r['key']}/scene.json"))
    scene["resolution"] = {"preset": "accurate"}
    json.dump(scene, open(f"{runs}/ca{ca}-lambda{lam}.json", "w"), indent=1)
PY
for w in $points; do echo "ca${w%%:*}-lambda${w##*:}"; done | xargs -P "$jobs" -I{} sh -c \
  "test -f $runs/{}/summary.json || timeout --signal=INT $limit $bin run $runs/{}.json --out $runs/{} > $runs/{}.log 2>&1 || true"
for w in $points; do n="ca${w%%:*}-lambda${w##*:}"; cp "$runs/$n/summary.json" "$here/$n.summary.json"; done
python3 "$here/table.py" "$sweep" "$here" > "$here/table.md"
cat "$here/table.md"
