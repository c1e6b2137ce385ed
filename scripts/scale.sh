#!/usr/bin/env bash
# A sweep's own cost against its number of points (docs/sweep-timings.md, "A sweep's own
# cost"): trivial points (Taylor–Green, `fast`, duration 0.2, each extended to 0.8: about
# 10 ms of stepping a point), so what is left is the runner's work. For each size (default
# 1000 = 40 × 25 and 10000 = 100 × 100 Ca–λ points) it times, with /usr/bin/time:
#   sweep   the sweep into an empty folder (--jobs JOBS);
#   resume  the same command again, every point done;
#   status  `vesphase status`;
#   plot    `vesphase plot` (phase diagram, page and every point's figure, which it keeps
#           where they are up to date);
#   replot  `vesphase plot` once more, with nothing to redraw but the map and page;
# and prints the runner's overhead a point, (sweep wall − Σ timing.csv wall_seconds / JOBS) /
# points, the largest resident set, and the disk a point's folder takes.
#
# Usage (from the checkout): scripts/scale.sh OUT [JOBS] [SIZES]   e.g. scripts/scale.sh /tmp/scale 2 "1000 10000"
# VESPHASE=path uses that binary instead of target/release/vesphase (built if missing).
set -euo pipefail
out=$(realpath -m "${1:?usage: scripts/scale.sh OUT [JOBS] [SIZES]}")
jobs=${2:-2}
sizes=${3:-"1000 10000"}
cd "$(dirname "$0")/.."
if [[ -z ${VESPHASE:-} ]]; then
    cargo build --release -q -p vesphase-cli --bin vesphase
    VESPHASE=$(pwd)/target/release/vesphase
fi
mkdir -p "$out"
timed() { # timed LABEL COMMAND...: runs it, prints "LABEL wall_s max_rss_kB"
    local label=$1
    shift
    /usr/bin/time -f "%e %M" -o "$out/time.txt" "$@" >"$out/$label.log" 2>&1
    echo "$label $(cat "$out/time.txt")"
}
printf '| points | sweep (s) | stepping / jobs (s) | overhead a point (ms) | resume (s) | status (s) | plot (s) | replot (s) | max RSS (MB) | disk a point (kB) |\n'
printf '|---|---|---|---|---|---|---|---|---|---|\n'
for n in $sizes; do
    case $n in
    1000) ca=40 lam=25 ;;
    10000) ca=100 lam=100 ;;
    *) ca=$(python3 -c "import math; print(math.isqrt($n))") lam=$ca ;;
    esac
    name=scale-$((ca * lam))
    spec=$out/$name.json
    cat >"$spec" <<JSON
{
  "name": "$name",
  "base": {
    "flow": { "kind": "taylor_green", "vortex_size": 18 },
    "vesicle": { "reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90 },
    "duration": 0.2,
    "resolution": { "preset": "fast" },
    "output": { "every": 100 }
  },
  "capillary": { "min": 0.1, "max": 10, "count": $ca },
  "viscosity_ratio": { "min": 1, "max": 100, "count": $lam },
  "checkpoint_every": 20000
}
JSON
    rm -rf "$out/results/$name"
    read -r _ sweep_s rss < <(timed sweep "$VESPHASE" sweep "$spec" --results "$out/results" --jobs "$jobs")
    root=$out/results/$name
    read -r _ resume_s _ < <(timed resume "$VESPHASE" sweep "$spec" --results "$out/results" --jobs "$jobs")
    read -r _ status_s _ < <(timed status "$VESPHASE" status "$root")
    rm -f "$root"/points/*/trajectory.svg
    read -r _ plot_s _ < <(timed plot "$VESPHASE" plot "$root")
    read -r _ replot_s _ < <(timed replot "$VESPHASE" plot "$root")
    points=$(($(wc -l <"$root/summary.csv") - 1))
    stepping=$(python3 -c "
import csv, sys
rows = list(csv.DictReader(open('$root/timing.csv')))
print(f'{sum(float(r[\"wall_seconds\"]) for r in rows) / $jobs:.1f}')")
    overhead=$(python3 -c "print(f'{($sweep_s - $stepping) / $points * 1000:.1f}')")
    disk=$(du -sk "$root/points" | cut -f1)
    printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$points" "$sweep_s" "$stepping" "$overhead" \
        "$resume_s" "$status_s" "$plot_s" "$replot_s" "$((rss / 1024))" "$((disk / points))"
done
