#!/usr/bin/env bash
# The phase-diagram page (phase-diagram.html) in a real browser: headless Chromium driven by
# WebDriver (Debian's chromium, chromium-driver and python3-selenium, installed with apt-get when
# missing; needs root then, as CI has).
#
# Copies the committed 9-point sweep tests/fixtures/sweep-page/ (a real N = 16 Taylor–Green
# sweep, 3 Ca × 3 λ, labels inward / tumbling / failed / stopped among them) to a temporary
# folder, runs `vesphase plot` on it, and once more on a second copy with a boundary.csv, then
# scripts/browser_test.py opens both pages from file:// and checks every point, the hover /
# focus numbers against summary.csv and summary.json, the click's figure, the filters, the
# boundary and the browser log; then a dense map of 10,000 trivial points (it sweeps them, about
# a minute on 2 cores), whose page must load, hover and filter. SCREENSHOT=path also saves a picture of the page with a point
# selected; RATES_SCREENSHOT=path one of the paper sweep's page (results/figures/phase-diagram-page.png
# is made so); FACETS_SCREENSHOT=path one of the ν family's facet selector. The family's
# committed tables (results/reduced-area/tg-phase-nu/) are plotted too and their selector checked. Fails rather than hangs: every
# long step has a time limit. VESPHASE=path uses that binary instead of building one.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
t0=$SECONDS
say() { printf '[test-browser %3ds] %s\n' "$((SECONDS - t0))" "$*"; }

py=/usr/bin/python3
if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null ||
    ! "$py" -c 'import selenium' 2>/dev/null; then
    say "installing chromium, chromium-driver, python3-selenium"
    export DEBIAN_FRONTEND=noninteractive
    timeout 300 apt-get update -q >/dev/null
    timeout 600 apt-get install -y -q -o DPkg::Lock::Timeout=120 \
        chromium chromium-driver python3-selenium >/dev/null
fi
say "$(chromium --version 2>/dev/null | head -1), selenium $("$py" -c 'import selenium; print(selenium.__version__)')"

if [[ -n ${VESPHASE:-} ]]; then
    bin=$VESPHASE
else
    say "building vesphase"
    timeout 1800 flock /tmp/vesphase-cargo.lock cargo build --release -q -p vesphase-cli --bin vesphase
    bin=$repo/target/release/vesphase
fi

tmp=$(mktemp -d /tmp/vesphase-browser.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cp -r tests/fixtures/sweep-page "$tmp/plain"
cp -r tests/fixtures/sweep-page "$tmp/boundary"
# Brackets where the fixture's labels change along λ (Ca = 1 and 10: inward at λ = 1, not at
# λ = 4; Ca = 1: tumbling from λ = 4), in the format of `boundary.csv`.
cat >"$tmp/boundary/boundary.csv" <<'CSV'
axis,fixed_axis,fixed_value,label,low,high,label_low,label_high
viscosity_ratio,capillary,1,migration,1,4,inward,undetermined
viscosity_ratio,capillary,10,migration,1,4,inward,undetermined
viscosity_ratio,capillary,1,dynamics,1,4,undetermined,tumbling
CSV
for d in plain boundary; do
    timeout 60 "$bin" plot "$tmp/$d" 2>"$tmp/$d.log" || {
        cat "$tmp/$d.log"
        say "FAIL: vesphase plot $d"
        echo "browser test: 0 passed, 1 failed"
        exit 1
    }
    [[ -s $tmp/$d/phase-diagram.html ]] || { say "FAIL: no phase-diagram.html"; exit 1; }
done
say "vesphase plot wrote $(stat -c %s "$tmp/plain/phase-diagram.html") bytes of page and $(ls "$tmp"/plain/points/*/trajectory.svg | wc -l) trajectory.svg"

# The committed converged paper sweep (summary.csv, boundary.csv, spec.json only): its page must
# show each point's drift rate, standard error and significance.
mkdir -p "$tmp/paper"
cp results/paper/fig4-sweep/{summary.csv,boundary.csv,spec.json} "$tmp/paper/"
timeout 60 "$bin" plot "$tmp/paper" 2>"$tmp/paper.log" || { cat "$tmp/paper.log"; say "FAIL: vesphase plot paper"; echo "browser test: 0 passed, 1 failed"; exit 1; }

# The committed Taylor–Green family over ν (tables only): the facet selector and each facet's page.
mkdir -p "$tmp/facets"
cp -r results/reduced-area/tg-phase-nu/{summary.csv,boundary.csv,spec.json,facets} "$tmp/facets/"
timeout 60 "$bin" plot "$tmp/facets" 2>"$tmp/facets.log" || { cat "$tmp/facets.log"; say "FAIL: vesphase plot facets"; echo "browser test: 0 passed, 1 failed"; exit 1; }

# A dense map: 10,000 trivial points (100 × 100, N = 16, 20 steps each; no point figures),
# their labels then set in summary.csv by Ca (inward below Ca = 1) and λ (tumbling above 10)
# so that the filter has something to sort, and plotted again: the page must stay usable.
cat >"$tmp/large.json" <<'EOF'
{ "name": "large",
  "base": { "flow": {"kind": "taylor_green", "vortex_size": 18},
    "vesicle": {"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90},
    "duration": 0.2, "resolution": {"points": 16, "dt": 0.01, "order": 2}, "output": {"every": 10} },
  "capillary": {"min": 0.1, "max": 10, "count": 100}, "viscosity_ratio": {"min": 1, "max": 100, "count": 100},
  "extend_up_to": 1, "point_figures": false }
EOF
start=$SECONDS
timeout 900 "$bin" sweep "$tmp/large.json" --results "$tmp" --jobs 2 2>"$tmp/large.log" || {
    tail -n 5 "$tmp/large.log"
    say "FAIL: the 10,000-point sweep"
    echo "browser test: 0 passed, 1 failed"
    exit 1
}
"$py" - "$tmp/large/summary.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
for r in rows:
    r["migration"] = "inward" if float(r["capillary"]) < 1 else "outward"
    r["dynamics"] = "tumbling" if float(r["viscosity_ratio"]) > 10 else "tank_treading"
with open(sys.argv[1], "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]), lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
PY
timeout 120 "$bin" plot "$tmp/large" 2>>"$tmp/large.log" || {
    tail -n 5 "$tmp/large.log"
    say "FAIL: vesphase plot large"
    echo "browser test: 0 passed, 1 failed"
    exit 1
}
say "the 10,000-point sweep and its plot took $((SECONDS - start)) s; page $(stat -c %s "$tmp/large/phase-diagram.html") bytes"

args=("$tmp/plain" "$tmp/boundary" --rates "$tmp/paper" --facets "$tmp/facets" --large "$tmp/large")
[[ -n ${FACETS_SCREENSHOT:-} ]] && args+=(--facets-screenshot "$FACETS_SCREENSHOT")
[[ -n ${SCREENSHOT:-} ]] && args+=(--screenshot "$SCREENSHOT")
[[ -n ${RATES_SCREENSHOT:-} ]] && args+=(--rates-screenshot "$RATES_SCREENSHOT")
timeout 300 "$py" -B scripts/browser_test.py "${args[@]}"
say "done"
