"""Prints the table of docs/rates.md ("Labels that do not survive refinement") from the summaries
that results/accuracy/order3/refs.sh collected into results/accuracy/order3/refs/: per point the
committed map's label and rate (results/paper/fig4-sweep/summary.csv), then `balanced` rerun,
the candidate of issue #32 (the mean of SBDF2 and SBDF3, steps up to 1e-2), the mean at a fixed
2.5e-3 and `accurate`; a mark where a label differs from `accurate`'s."""
import csv
import glob
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..", "..")
RUNGS = ["balanced", "mean-tol1e-3-max1e-2", "mean-dt2.5e-3", "accurate"]


def cell(label, rate, se, ref=None):
    text = f"{label} {rate:+.2e} ± {se:.1e}" if rate is not None else label
    return f"**{text}**" if ref is not None and label != ref else text


def main():
    committed = {}
    for r in csv.DictReader(open(os.path.join(ROOT, "results/paper/fig4-sweep/summary.csv"))):
        committed[(f"{float(r['capillary']):.4g}", f"{float(r['viscosity_ratio']):.4g}")] = r
    runs = {}
    for path in glob.glob(f"{HERE}/refs/*.summary.json"):
        name = os.path.basename(path)[:-len(".summary.json")]
        match = [(name[:-len(r) - 1], r) for r in RUNGS if name.endswith("-" + r)]
        if match:
            point, rung = match[0]
            runs.setdefault(point, {})[rung] = json.load(open(path))
    print("| Ca | λ | committed map | `balanced` rerun | mean, Δt ≤ 1e-2 | mean, Δt = 2.5e-3 | `accurate` |")
    print("|---|---|---|---|---|---|---|")
    key = lambda p: (float(p.split("-")[0][2:]), float(p.split("-")[1][6:]))
    for point in sorted(runs, key=key):
        ca, lam = point.split("-")[0][2:], point.split("-")[1][6:]
        acc = runs[point].get("accurate")
        ref = acc["migration"] if acc else None
        c = committed[(ca, lam)]
        row = [cell(c["migration"], float(c["drift_rate"]) if c["drift_rate"] else None,
                    float(c["drift_rate_stderr"] or 0), ref)]
        for rung in RUNGS:
            s = runs[point].get(rung)
            row.append("–" if s is None else cell(s["migration"], s.get("drift_rate"),
                                                  s.get("drift_rate_stderr") or 0.0,
                                                  None if rung == "accurate" else ref))
        print(f"| {ca} | {lam} | " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
