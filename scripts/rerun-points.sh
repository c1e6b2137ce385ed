#!/usr/bin/env bash
# Reruns scenes, or points of a finished sweep, with only their `resolution` replaced: one
# `vesphase run` each (early stop on, as in a sweep), and collects their summary.json files.
# The label checks of results/accuracy/preset-limits/ and the agreement runs of
# results/accuracy/agreement/ are calls of this script.
#
# Usage (from the checkout): scripts/rerun-points.sh [OPTIONS] POINT...
#   POINT            a scene file (NAME.json: the run is named NAME), or, with --sweep, a point
#                    CA:LAMBDA as the sweep's summary.csv gives them to 4 significant digits
#                    (its scene is points/<key>/scene.json; the run is named caCA-lambdaLAMBDA)
#   --res TAG=JSON   the resolution put in every point's scene, e.g.
#                    --res 'bA={"points": 48, "tolerance": 1e-3, "dt": 5e-3, "order": 2}';
#                    repeatable: each point runs once per --res, named NAME-TAG (NAME if TAG is
#                    empty). Required.
#   --out DIR        scenes (DIR/NAME-TAG.json), runs (DIR/NAME-TAG/) and logs (DIR/NAME-TAG.log)
#                    go here (default /tmp/rerun-points); each run ended appends
#                    "NAME-TAG rc=RC wall=SECONDS" to DIR/results.txt
#   --sweep DIR      the sweep results folder that CA:LAMBDA points are taken from
#   --jobs N         runs at a time (default 1)
#   --limit SECONDS  interrupt a run after this much wall time (SIGINT: it records itself as
#                    interrupted); default no limit
#   --collect DIR    copy each run's summary.json to DIR/NAME-TAG.summary.json at the end
#   --force          rerun every point; without it a run whose DIR/NAME-TAG/summary.json exists
#                    is not run again (a rerun script resumes where it was stopped)
#   --duration T     every scene runs for T time units instead of its own duration
#   --no-early-stop  run the whole duration even when the labels settle earlier
# The binary: $VESPHASE if set, else target/release/vesphase of this checkout.
set -euo pipefail

usage() { sed -n '7,27p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }

out=/tmp/rerun-points
sweep=""
jobs=1
limit=""
collect=""
force=false
duration=""
early=()
res=()
points=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --res) [[ $# -ge 2 && $2 == *=* ]] || usage; res+=("$2"); shift ;;
    --out) [[ $# -ge 2 ]] || usage; out=$2; shift ;;
    --sweep) [[ $# -ge 2 ]] || usage; sweep=$2; shift ;;
    --jobs) [[ $# -ge 2 && $2 =~ ^[1-9][0-9]*$ ]] || usage; jobs=$2; shift ;;
    --limit) [[ $# -ge 2 && $2 =~ ^[1-9][0-9]*$ ]] || usage; limit=$2; shift ;;
    --collect) [[ $# -ge 2 ]] || usage; collect=$2; shift ;;
    --force) force=true ;;
    --duration) [[ $# -ge 2 ]] || usage; duration=$2; shift ;;
    --no-early-stop) early=(--no-early-stop) ;;
    -h | --help) usage ;;
    -*) echo "unknown option $1" >&2; usage ;;
    *) points+=("$1") ;;
  esac
  shift
done
[[ ${#res[@]} -gt 0 && ${#points[@]} -gt 0 ]] || usage
bin=${VESPHASE:-target/release/vesphase}
[[ -x $bin ]] || { echo "no vesphase binary at $bin (build it, or set VESPHASE)" >&2; exit 2; }
mkdir -p "$out"

# Writes DIR/NAME-TAG.json for every point and resolution; prints the run names, one a line.
names_txt=$(python3 - "$out" "$sweep" "$duration" "${#res[@]}" "${res[@]}" "${points[@]}" <<'PY'
import csv, json, os, sys
out, sweep, duration, n = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
res = [r.split("=", 1) for r in sys.argv[5:5 + n]]
rows = None
for point in sys.argv[5 + n:]:
    if point.endswith(".json"):
        stem, scene = os.path.basename(point)[:-5], json.load(open(point))
    else:
        if not sweep:
            sys.exit(f"{point}: a CA:LAMBDA point needs --sweep DIR")
        if rows is None:
            rows = {(f"{float(r['capillary']):.4g}", f"{float(r['viscosity_ratio']):.4g}"): r
                    for r in csv.DictReader(open(f"{sweep}/summary.csv"))}
        ca, lam = point.split(":")
        if (ca, lam) not in rows:
            sys.exit(f"{point}: no such point in {sweep}/summary.csv")
        stem = f"ca{ca}-lambda{lam}"
        scene = json.load(open(f"{sweep}/points/{rows[(ca, lam)]['key']}/scene.json"))
    if duration:
        scene["duration"] = float(duration)
    for tag, resolution in res:
        name = f"{stem}-{tag}" if tag else stem
        scene["resolution"] = json.loads(resolution)
        json.dump(scene, open(f"{out}/{name}.json", "w"), indent=1)
        print(name)
PY
)
mapfile -t names <<< "$names_txt"

run_one() {
  local name=$1 start rc=0
  if ! $force && [[ -f $out/$name/summary.json ]]; then
    return 0
  fi
  start=$(date +%s.%N)
  if [[ -n $limit ]]; then
    timeout --signal=INT "$limit" "$bin" run "$out/$name.json" --out "$out/$name" --force "${early[@]}" \
      > "$out/$name.log" 2>&1 || rc=$?
  else
    "$bin" run "$out/$name.json" --out "$out/$name" --force "${early[@]}" > "$out/$name.log" 2>&1 || rc=$?
  fi
  echo "$name rc=$rc wall=$(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$start" "$(date +%s.%N)")" \
    >> "$out/results.txt"
}

running=0
for name in "${names[@]}"; do
  run_one "$name" &
  running=$((running + 1))
  if [[ $running -ge $jobs ]]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait

if [[ -n $collect ]]; then
  mkdir -p "$collect"
  for name in "${names[@]}"; do
    if [[ -f $out/$name/summary.json ]]; then
      cp "$out/$name/summary.json" "$collect/$name.summary.json"
    else
      echo "$name: no summary.json (see $out/$name.log)" >&2
    fi
  done
fi
