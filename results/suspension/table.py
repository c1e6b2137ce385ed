#!/usr/bin/env python3
"""Prints the tables of docs/suspension.md from the committed crowd results.

    python3 results/suspension/table.py            # every table
    python3 results/suspension/table.py crowd      # one of: crowd, mixture, region, convergence

Reads results/suspension/<sweep>/summary.csv (one row per crowd point, the ensemble's columns
of crates/sweep/src/tables/crowd.rs) and results/suspension/convergence/*.summary.json.
"""
import csv
import json
import math
import os
import sys
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))


def rows(sweep):
    with open(os.path.join(HERE, sweep, "summary.csv")) as f:
        return list(csv.DictReader(f))


def num(r, k):
    v = r.get(k, "")
    return float(v) if v not in ("", None) else None


def rate(r, prefix=""):
    v, s = num(r, prefix + "drift_rate"), num(r, prefix + "drift_rate_stderr")
    if v is None:
        return "—"
    return f"{v:+.2e} ± {s:.1e}" if s is not None else f"{v:+.2e}"


def pct(r, k):
    v = num(r, k)
    return "—" if v is None else f"{100 * v:.0f}"


def pooled(rs):
    """Mean of the seeds' ensemble drifts and its σ (the seeds independent)."""
    vs = [(num(r, "drift_rate"), num(r, "drift_rate_stderr")) for r in rs]
    vs = [(v, s) for v, s in vs if v is not None and s is not None]
    if not vs:
        return "—"
    m = sum(v for v, _ in vs) / len(vs)
    s = math.sqrt(sum(s * s for _, s in vs)) / len(vs)
    return f"{m:+.2e} ± {s:.1e} ({abs(m) / s:.1f}σ)"


def crowd():
    print("| λ | φ | seed | label | drift (R per time unit) | in / out / none % | tumbling % | min gap (R) | contacts | D (R²/t) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    by = defaultdict(list)
    for r in sorted(rows("tg-crowd"), key=lambda r: (num(r, "viscosity_ratio"), num(r, "suspension.area_fraction"), num(r, "suspension.seed"))):
        by[(num(r, "viscosity_ratio"), num(r, "suspension.area_fraction"))].append(r)
        d = num(r, "diffusivity")
        print(
            f"| {r['viscosity_ratio']} | {float(r['suspension.area_fraction']):.4g} | {r['suspension.seed']} "
            f"| {r['migration']}, {r['dynamics'].replace('_', '-')} | {rate(r)} "
            f"| {pct(r, 'fraction_inward')} / {pct(r, 'fraction_outward')} / {pct(r, 'fraction_none')} "
            f"| {pct(r, 'fraction_tumbling')} | {num(r, 'min_gap'):.3f} | {r['close_contacts']} "
            f"| {'—' if d is None else f'{d:.3g}'} |"
        )
    print()
    print("| λ | φ | seeds | drift over the seeds (R per time unit) |")
    print("|---|---|---|---|")
    for (lam, phi), rs in sorted(by.items()):
        print(f"| {lam:g} | {phi:.4g} | {len(rs)} | {pooled(rs)} |")


def mixture():
    print("| φ | seed | label | λ = 1: drift, in / out % | λ = 10: drift, in / out % | separation index | min gap (R) | contacts |")
    print("|---|---|---|---|---|---|---|---|")
    for r in sorted(rows("tg-crowd-mixture"), key=lambda r: (num(r, "suspension.area_fraction"), num(r, "suspension.seed"))):
        c = lambda k: f"{rate(r, f'class{k}_')}, {pct(r, f'class{k}_inward')} / {pct(r, f'class{k}_outward')}"
        x = num(r, "separation_index")
        print(
            f"| {float(r['suspension.area_fraction']):.4g} | {r['suspension.seed']} | {r['migration']} "
            f"| {c(0)} | {c(1)} | {'—' if x is None else f'{x:+.2f}'} | {num(r, 'min_gap'):.3f} | {r['close_contacts']} |"
        )


def region():
    print("| M | side L (R) | label | drift (R per time unit) | in / out / none % | tumbling % | contacts | final MSD (R²) | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    timing = {r["key"]: r for r in csv.DictReader(open(os.path.join(HERE, "tg-crowd-region", "timing.csv")))}
    for r in sorted(rows("tg-crowd-region"), key=lambda r: num(r, "suspension.count")):
        m = int(float(r["suspension.count"]))
        side = math.sqrt(m * math.pi / 0.08)
        print(
            f"| {m} | {side:.1f} | {r['migration']}, {r['dynamics'].replace('_', '-')} | {rate(r)} "
            f"| {pct(r, 'fraction_inward')} / {pct(r, 'fraction_outward')} / {pct(r, 'fraction_none')} "
            f"| {pct(r, 'fraction_tumbling')} | {r['close_contacts']} | {num(r, 'final_msd'):.1f} "
            f"| {float(timing[r['key']]['wall_seconds']):.0f} |"
        )


def convergence():
    """The crowd map's point φ = 0.08, λ = 10, seed 1 (N = 32, Δt = 0.01) against N = 48 and
    Δt = 0.005; the mixture map's φ = 0.12, seed 1 against N = 48."""
    print("| run | label | drift (R per time unit) | per-vesicle migration | per-vesicle dynamics | min gap (R) | wall (s) |")
    print("|---|---|---|---|---|---|---|")
    for name, label in [
        ("n32", "crowd, N = 32, Δt = 0.01 (the map's point)"),
        ("n48", "crowd, N = 48, Δt = 0.01"),
        ("dt005", "crowd, N = 32, Δt = 0.005"),
        ("mixture-n32", "mixture φ = 0.12, N = 32 (the map's point)"),
        ("mixture-n48", "mixture φ = 0.12, N = 48"),
    ]:
        s = json.load(open(os.path.join(HERE, "convergence", f"{name}.summary.json")))
        c = s["crowd"]
        e = c["ensemble"]
        sep = e.get("separation_index")
        if sep is not None:
            label += f" (separation {sep:+.2f})"
        print(
            f"| {label} | {s['migration']}, {s['dynamics'].replace('_', '-')} | {e['drift_rate']:+.2e} ± {e['drift_rate_stderr']:.1e} "
            f"| {', '.join(v['migration'] for v in c['vesicles'])} | {', '.join(v['dynamics'].replace('_', '-') for v in c['vesicles'])} "
            f"| {c['min_gap']['gap']:.3f} | {s['wall_seconds']:.0f} |"
        )


TABLES = {"crowd": crowd, "mixture": mixture, "region": region, "convergence": convergence}

if __name__ == "__main__":
    for name in sys.argv[1:] or TABLES:
        print(f"## {name}\n")
        TABLES[name]()
        print()
