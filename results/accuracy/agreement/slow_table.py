#!/usr/bin/env python3
"""The convergence of the slow points' drift rates (docs/rates.md): for each run RUNS_DIR/accurate-*
of scripts/slow-drift.sh, the sweep's rate (SWEEP_DIR/summary.csv: `balanced`, tolerance spread
over 500 time units, over the window it settled on) against `accurate` and against the long
`balanced` run (RUNS_DIR/long-*, tolerance spread over its 2000–5000 time units) relabelled over
the same window, by the windows example (target/release/examples/windows).

Usage: results/accuracy/agreement/slow_table.py SWEEP_DIR RUNS_DIR [EXTRA_ACCURATE_DIR...]
(extra folders: other `accurate` runs named ca<Ca>-lambda<λ>, e.g. results/agreement-runs/ of
results/accuracy/agreement/run.sh)."""
import csv, glob, os, re, subprocess, sys

sweep, runs, extra = sys.argv[1], sys.argv[2], sys.argv[3:]
rows = {(f"{float(r['capillary']):.4g}", f"{float(r['viscosity_ratio']):.4g}"): r
        for r in csv.DictReader(open(f"{sweep}/summary.csv"))}
ROW = re.compile(r"^\| ([\d.]+) \| (\w+) \| ([+-][\d.e+-]+) ± ([\d.e+-]+|inf) \((\d+)σ\)")


def rate_at(run, h):
    out = subprocess.run(["target/release/examples/windows", run, "1e9", f"{h}"],
                         capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        m = ROW.match(line)
        if m:
            return m.group(2), float(m.group(3)), float(m.group(4))
    return None


acc = {}
for d in glob.glob(f"{runs}/accurate-ca*-lambda*") + [d for e in extra for d in glob.glob(f"{e}/ca*-lambda*")]:
    if os.path.isdir(d) and os.path.exists(f"{d}/trajectory.csv"):
        m = re.search(r"ca([\d.]+)-lambda([\d.]+)$", d)
        acc.setdefault((m.group(1), m.group(2)), d)

print("| Ca | λ | window (t ≤) | sweep (`balanced`, 500) | `accurate` | long `balanced` | |sweep − accurate| |")
print("|---|---|---|---|---|---|---|")
worst = 0.0
for key in sorted(acc, key=lambda k: (float(k[0]), float(k[1]))):
    s = rows.get(key)
    if s is None:
        continue
    h = float(s["final_time"])
    a = rate_at(acc[key], h)
    long_dir = f"{runs}/long-ca{key[0]}-lambda{key[1]}"
    l = rate_at(long_dir, h) if os.path.isdir(long_dir) else None
    if a is None:
        continue
    r, e = float(s["drift_rate"]), float(s["drift_rate_stderr"])
    diff = abs(r - a[1])
    if abs(r) < 1e-4:
        worst = max(worst, diff)
    fmt = lambda x: f"{x[1]:+.2e} ± {x[2]:.1e} ({x[0]})" if x else "–"
    print(f"| {key[0]} | {key[1]} | {h:.0f} | {r:+.2e} ± {e:.1e} ({s['migration']}) | {fmt(a)} "
          f"| {fmt(l)} | {diff:.1e} ({100 * diff / abs(a[1]):.0f} %) |")
print(f"\nLargest |sweep − accurate| among the points slower than 1e-4 R per time unit: {worst:.1e}.")
