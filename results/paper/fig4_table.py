#!/usr/bin/env python3
"""The boundaries of the Fig. 4 sweep as markdown tables (REPRODUCTION.md).

1. The critical λ against Ca: for each Ca of the grid, the dynamics bracket along λ from
   boundary.csv (tank-treading below, tumbling above), its geometric midpoint and width (naming
   the undecided points a bracket steps over), and the migration labels met along λ.
2. Every other bracket: the dynamics brackets along Ca, and the migration brackets along both
   axes, each with the labels on its two sides and its width.
Usage: results/paper/fig4_table.py [SWEEP_DIR]   (default results/paper/fig4-sweep)"""
import csv, math, sys

sweep = sys.argv[1] if len(sys.argv) > 1 else "results/paper/fig4-sweep"
rows = list(csv.DictReader(open(f"{sweep}/summary.csv")))
boundary = list(csv.DictReader(open(f"{sweep}/boundary.csv")))
along_lambda = {float(b["fixed_value"]): b for b in boundary
                if b["label"] == "dynamics" and b["axis"] == "viscosity_ratio"}
short = {"inward": "in", "outward": "out", "none": "none", "undetermined": "?"}
grid_ca = sorted({float(r["capillary"]) for r in rows if r["round"] == "0"})
print("| Ca | critical λ: bracket | midpoint | width (high/low) | migration along λ (tank-treading ∣ tumbling) |")
print("|---|---|---|---|---|")
for ca in grid_ca:
    line = sorted((r for r in rows if float(r["capillary"]) == ca),
                  key=lambda r: float(r["viscosity_ratio"]))
    def labels(dyn):
        return " ".join(f"{float(r['viscosity_ratio']):.3g}:{short[r['migration']]}"
                        for r in line if r["dynamics"] == dyn and r["status"] != "failed")
    b = along_lambda.get(ca)
    if b:
        lo, hi = float(b["low"]), float(b["high"])
        inside = [f"{float(r['viscosity_ratio']):.3g}" for r in line
                  if lo < float(r["viscosity_ratio"]) < hi]
        note = f" ({', '.join(inside)} undecided inside)" if int(b.get("undecided_between") or 0) else ""
        cells = f"[{lo:.3f}, {hi:.3f}]{note} | {math.sqrt(lo * hi):.2f} | {hi / lo:.3f}"
    else:
        cells = "no change found | – | –"
    print(f"| {ca:.3g} | {cells} | {labels('tank_treading')} ∣ {labels('tumbling')} |")

print()
print("| label | along | at | bracket | change | width (high/low) | undecided inside |")
print("|---|---|---|---|---|---|---|")
others = [b for b in boundary if not (b["label"] == "dynamics" and b["axis"] == "viscosity_ratio")]
name = {"capillary": "Ca", "viscosity_ratio": "λ"}
for b in sorted(others, key=lambda b: (b["label"], b["axis"], float(b["fixed_value"]), float(b["low"]))):
    lo, hi = float(b["low"]), float(b["high"])
    print(f"| {b['label']} | {name[b['axis']]} | {name[b['fixed_axis']]} = {float(b['fixed_value']):.3g} "
          f"| [{lo:.3g}, {hi:.3g}] | {b['label_low'].replace('_', '-')} → {b['label_high'].replace('_', '-')} "
          f"| {hi / lo:.3f} | {b['undecided_between']} |")
