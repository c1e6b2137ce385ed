#!/usr/bin/env bash
# The preconditioned GMRES step against the direct LU step on points of the paper's grid, beside
# the step's own error: each point's scene (scripts/grid_scene.py, `balanced`, 30 time units, no
# early stop, a sample every 0.5 time units) is run with `linear_solver` `direct`, `gmres`, and `gmres` at half the step cap
# (Δt ≤ 2.5·10⁻³, the step's own error for scale); the table compares the centroid and the
# inclination θ over the whole trajectory.
#
# Usage (from the checkout): scripts/solver-agreement.sh [OUT]   (default OUT:
# results/accuracy/solver-agreement); writes OUT/table.md and keeps each run's summary.json.
# The binary: $VESPHASE if set, else target/release/vesphase of this checkout.
set -euo pipefail
out=${1:-results/accuracy/solver-agreement}
bin=${VESPHASE:-target/release/vesphase}
work=$(mktemp -d)
mkdir -p "$out"
points="0.01:1 0.01:100 1.7:26.83 6.137:3.728 22.16:7.197 80:100"
for p in $points; do
  ca=${p%%:*}; lam=${p##*:}
  for tag in direct gmres gmres-half; do
    case $tag in
      direct) res='{"linear_solver": "direct"}' ;;
      gmres) res='{"linear_solver": "gmres"}' ;;
      gmres-half) res='{"linear_solver": "gmres", "dt": 2.5e-3}' ;;
    esac
    name="ca$ca-lambda$lam-$tag"
    python3 - "$ca" "$lam" "$res" > "$work/$name.json" <<'EOF'
import json, sys
sys.path.insert(0, "scripts")
from grid_scene import grid_scene
scene = grid_scene("sweeps/tg-phase-paper.json", sys.argv[1], sys.argv[2], 30, json.loads(sys.argv[3]))
scene["output"] = {"interval": 0.5}  # samples at the same times in every run
print(json.dumps(scene))
EOF
    "$bin" run "$work/$name.json" --out "$work/$name" --no-early-stop --force > /dev/null
    cp "$work/$name/summary.json" "$out/$name.summary.json"
  done
done
python3 - "$work" "$points" > "$out/table.md" <<'EOF'
import csv, math, sys
work, points = sys.argv[1], sys.argv[2].split()
def traj(name):
    return {round(float(r["t"]), 9): r for r in csv.DictReader(open(f"{work}/{name}/trajectory.csv"))}
def gap(a, b):
    common = sorted(set(a) & set(b))
    dc = max(math.hypot(float(a[t]["cx"]) - float(b[t]["cx"]), float(a[t]["cy"]) - float(b[t]["cy"])) for t in common)
    dth = max(abs(float(a[t]["theta_unwrapped"]) - float(b[t]["theta_unwrapped"])) for t in common)
    return dc, math.degrees(dth), len(common)
print("# GMRES against the direct solve, beside the step's own error\n")
print("`scripts/solver-agreement.sh` (grid points of `sweeps/tg-phase-paper.json` at `balanced`, 30 time")
print("units, no early stop, a sample every 0.5): the largest difference over the samples of the")
print("centroid and of the unwrapped inclination θ between `linear_solver` `gmres` and `direct`, and")
print("between `gmres` at half the step cap (Δt ≤ 2.5·10⁻³) and at `balanced`'s (5·10⁻³).\n")
print("| Ca | λ | gmres − direct: centroid (R) | θ (°) | half step − gmres: centroid (R) | θ (°) | common samples |")
print("|---|---|---|---|---|---|---|")
for p in points:
    ca, lam = p.split(":")
    base = f"ca{ca}-lambda{lam}"
    d, g, h = traj(base + "-direct"), traj(base + "-gmres"), traj(base + "-gmres-half")
    dc, dth, k = gap(g, d)
    hc, hth, _ = gap(h, g)
    print(f"| {ca} | {lam} | {dc:.1e} | {dth:.1e} | {hc:.1e} | {hth:.1e} | {k} |")
EOF
rm -rf "$work"
cat "$out/table.md"
