#!/usr/bin/env python3
"""The per-run table of the label checks (runs.md), from their summary.json files.
Usage: results/accuracy/preset-limits/summary.py [DIR]
DIR: the OUT folder of the labels-*.sh scripts (runs in DIR/NAME-TAG/summary.json), or a folder of
collected copies NAME-TAG.summary.json; default this script's folder, whose copies give runs.md:
`results/accuracy/preset-limits/summary.py > results/accuracy/preset-limits/runs.md`."""
import json,glob,os,sys
here=sys.argv[1] if len(sys.argv)>1 else os.path.dirname(os.path.abspath(__file__))
print("| scene | preset | status | t end | steps | rejected | max area / length error | labels | wall s |")
print("|---|---|---|---|---|---|---|---|---|")
for s in ["shear-lambda2-ca2","shear-lambda6-ca2","tg-grid-ca0.1-lambda1","tg-grid-ca0.1-lambda26.8","tg-grid-ca17-lambda1","tg-grid-ca17-lambda26.8","tg-grid-ca80-lambda1","tg-grid-ca80-lambda26.8","tg-lambda1-ca17","tg-lambda10-ca17"]:
    for n,lab in [("old","balanced (N 48, tol 1e-3, Δt ≤ 2e-3)"),("b1e-2","N 48, tol 1e-2, Δt ≤ 1e-2"),("f1e-2","N 32, tol 1e-2, Δt ≤ 1e-2"),("b5e-2","N 48, tol 5e-2, Δt ≤ 1e-2"),("b5e-3","N 48, tol 5e-2, Δt ≤ 5e-3"),("bA","N 48, tol 1e-3, Δt ≤ 5e-3")]:
        f=f"{here}/{s}-{n}/summary.json"
        if not os.path.exists(f): f=f"{here}/{s}-{n}.summary.json"
        if not os.path.exists(f): continue
        d=json.load(open(f))
        st=d['status'] + (f" ({d.get('reason','')[:60]})" if d['status']=='failed' else '')
        print(f"| {s} | {lab} | {st} | {d.get('final_time',0):.1f} | {d['steps']:,} | {d['rejected_steps']} | {d['max_area_error']:.0e} / {d['max_length_error']:.0e} | {d['migration']} / {d['dynamics']} | {d['wall_seconds']:.1f} |")
