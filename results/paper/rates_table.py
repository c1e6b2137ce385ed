#!/usr/bin/env python3
"""Migration rates of a Taylor–Green sweep as markdown tables (REPRODUCTION.md, docs/rates.md).

Usage: results/paper/rates_table.py SWEEP_DIR [OTHER_DIR]

With one folder: the grid's points (refinement rounds left out) as a Ca × λ matrix, each cell
the migration label and the signed drift rate (R per time unit) with its significance in
corrected standard errors; then the counts of labels by dynamics.
With two: every grid point of SWEEP_DIR that OTHER_DIR also holds (matched by Ca and λ to 4
significant digits), where the label differs or the rates differ by more than a factor 2 (or in
sign), with both labels, rates and end states (status, final time)."""
import csv, sys

SHORT = {"inward": "in", "outward": "out", "none": "none", "undetermined": "?"}


def load(d):
    rows = list(csv.DictReader(open(f"{d}/summary.csv")))
    return {(f"{float(r['capillary']):.4g}", f"{float(r['viscosity_ratio']):.4g}"): r
            for r in rows if r.get("round", "0") == "0"}


def rate(r):
    if r["status"] == "failed":
        return "failed"
    if not r.get("drift_rate"):
        return "–"
    z = r.get("drift_sigmas")
    return f"{float(r['drift_rate']):+.1e}" + (f" ({float(z):.0f}σ)" if z else "")


def matrix(points):
    cas = sorted({k[0] for k in points}, key=float)
    lams = sorted({k[1] for k in points}, key=float)
    print("| Ca \\ λ | " + " | ".join(lams) + " |")
    print("|---|" + "---|" * len(lams))
    for ca in cas:
        cells = []
        for lam in lams:
            r = points.get((ca, lam))
            if r is None:
                cells.append("")
                continue
            dyn = {"tumbling": "T", "tank_treading": "TT"}.get(r["dynamics"], "?")
            cells.append(f"{SHORT[r['migration']]} {dyn}<br>{rate(r)}")
        print(f"| {ca} | " + " | ".join(cells) + " |")
    print()
    counts = {}
    for r in points.values():
        key = (r["dynamics"], r["migration"] if r["status"] != "failed" else "failed")
        counts[key] = counts.get(key, 0) + 1
    for (dyn, mig), n in sorted(counts.items()):
        print(f"- {dyn}, {mig}: {n}")


def compare(a, b):
    print("| Ca | λ | converged: label | rate (σ) | first order: label | rate (σ) | end (status, t) | rate ratio |")
    print("|---|---|---|---|---|---|---|---|")
    changed = 0
    for key in sorted(a, key=lambda k: (float(k[0]), float(k[1]))):
        if key not in b:
            continue
        x, y = a[key], b[key]
        lx, ly = x["migration"] if x["status"] != "failed" else "failed", \
            y["migration"] if y["status"] != "failed" else "failed"
        rx = float(x["drift_rate"]) if x.get("drift_rate") else None
        ry = float(y["drift_rate"]) if y.get("drift_rate") and y["status"] != "failed" else None
        ratio = ry / rx if rx and ry else None
        differs = lx != ly or ratio is None or ratio < 0.5 or ratio > 2
        if not differs:
            continue
        changed += 1
        print(f"| {key[0]} | {key[1]} | {lx} / {x['dynamics']} | {rate(x)} | {ly} / {y['dynamics']} "
              f"| {rate(y)} | {y['status']}, {float(y['final_time']):.1f} "
              f"| {'–' if ratio is None else f'{ratio:.3g}'} |")
    print(f"\n{changed} of {sum(1 for k in a if k in b)} common grid points differ in label or by more than 2× in rate.")


if len(sys.argv) == 2:
    matrix(load(sys.argv[1]))
elif len(sys.argv) == 3:
    compare(load(sys.argv[1]), load(sys.argv[2]))
else:
    sys.exit(__doc__)
