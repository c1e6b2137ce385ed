#!/usr/bin/env python3
"""The critical λ against Ca of the Fig. 4 sweep, as a markdown table (REPRODUCTION.md):
for each Ca, the dynamics bracket from boundary.csv (tank-treading below, tumbling above), its
geometric midpoint and width (naming the undecided points a bracket steps over), and the
migration labels met along λ (summary.csv).
Usage: results/paper/fig4_table.py [SWEEP_DIR]   (default results/paper/fig4-sweep)"""
import csv, math, sys

sweep = sys.argv[1] if len(sys.argv) > 1 else "results/paper/fig4-sweep"
rows = list(csv.DictReader(open(f"{sweep}/summary.csv")))
brackets = {float(b["fixed_value"]): b for b in csv.DictReader(open(f"{sweep}/boundary.csv"))
            if b["label"] == "dynamics"}
short = {"inward": "in", "outward": "out", "none": "none", "undetermined": "?"}
print("| Ca | critical λ: bracket | midpoint | width (high/low) | migration along λ (tank-treading ∣ tumbling) |")
print("|---|---|---|---|---|")
for ca in sorted({float(r["capillary"]) for r in rows}):
    line = sorted((r for r in rows if float(r["capillary"]) == ca),
                  key=lambda r: float(r["viscosity_ratio"]))
    def labels(dyn):
        return " ".join(f"{float(r['viscosity_ratio']):.3g}:{short[r['migration']]}"
                        for r in line if r["dynamics"] == dyn and r["status"] != "failed")
    b = brackets.get(ca)
    if b:
        lo, hi = float(b["low"]), float(b["high"])
        inside = [f"{float(r['viscosity_ratio']):.3g}" for r in line
                  if lo < float(r["viscosity_ratio"]) < hi]
        note = f" ({', '.join(inside)} failed inside)" if int(b.get("undecided_between") or 0) else ""
        cells = f"[{lo:.3f}, {hi:.3f}]{note} | {math.sqrt(lo * hi):.2f} | {hi / lo:.3f}"
    else:
        cells = "no change found | – | –"
    print(f"| {ca:.3g} | {cells} | {labels('tank_treading')} ∣ {labels('tumbling')} |")
