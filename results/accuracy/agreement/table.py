#!/usr/bin/env python3
"""The agreement table (markdown) of results/accuracy/agreement/run.sh: each point's sweep labels
(balanced, at the N it finished at) against `accurate`, with the numbers behind the labels.
Usage: table.py SWEEP_DIR AGREEMENT_DIR"""
import csv, glob, json, os, sys

sweep, here = sys.argv[1], sys.argv[2]
rows = {(f"{float(r['capillary']):.4g}", f"{float(r['viscosity_ratio']):.4g}"): r
        for r in csv.DictReader(open(f"{sweep}/summary.csv"))}

def num(x, fmt):
    return "–" if x in (None, "") else format(float(x), fmt)

print("| Ca | λ | sweep: N | labels | drift (R/t.u.) | centred at | ended at | steps "
      "| accurate: labels | drift (R/t.u.) | centred at | ended at | steps | agree |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
agree = total = 0
unfinished = []
for f in sorted(glob.glob(f"{here}/*.summary.json"),
                key=lambda p: tuple(float(v) for v in os.path.basename(p)[2:-13].split("-lambda"))):
    ca, lam = os.path.basename(f)[2:-13].split("-lambda")
    a, s = json.load(open(f)), rows[(ca, lam)]
    finished = a["status"] in ("completed", "stopped")
    same = (a["migration"], a["dynamics"]) == (s["migration"], s["dynamics"])
    if finished:
        agree += same
        total += 1
    else:
        unfinished.append(f"Ca = {ca}, λ = {lam}: {a['reason']} ({a['steps']:,} steps, "
                          f"{a['wall_seconds']:.0f} s)")
    verdict = ("yes" if same else "**no**") if finished else f"– ({a['status']})"
    print(f"| {ca} | {lam} | {s['points']} | {s['migration']} / {s['dynamics']} "
          f"| {num(s['drift_rate'], '.1e')} | {num(s['centred_time'], '.1f')} "
          f"| {float(s['final_time']):.1f} | {int(s['steps']):,} "
          f"| {a['migration']} / {a['dynamics']} | {num(a.get('drift_rate'), '.1e')} "
          f"| {num(a.get('centred_time'), '.1f')} | {a['final_time']:.1f} | {a['steps']:,} "
          f"| {verdict} |")
print(f"\n{agree} of {total} points where `accurate` finished carry the same two labels.")
for u in unfinished:
    print(f"\nNot finished at `accurate`: {u}.")
