"""Prints the tables of docs/speed-accuracy.md ("Higher order") from the run summaries that
results/accuracy/order3/ladder.sh collected into results/accuracy/order3/runs/: per point, each
rung's steps, drift rate ± σ, its difference from `accurate` and from the Richardson
extrapolation of the finest fixed-step SBDF3 pair, and the tumbling period. With --compact: one
table of the two tumbling points' errors side by side, the rungs of docs/speed-accuracy.md."""
import glob
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
POINTS = [("slow-tumbler", "Ca = 0.4707, λ = 13.89, 300 time units"),
          ("tank-treader", "Ca = 0.4707, λ = 1, 150 time units"),
          ("corner", "Ca = 80, λ = 13.89, 300 time units")]


def load(point):
    runs = {}
    for path in glob.glob(f"{HERE}/runs/{point}-*.summary.json"):
        tag = os.path.basename(path)[len(point) + 1:-len(".summary.json")]
        runs[tag] = json.load(open(path))
    return runs


def order_key(tag):
    kind = 0 if "-dt" in tag else (1 if "tol" in tag else 2)
    scheme = {"o2": 0, "o3": 1, "mean": 2}.get(tag.split("-")[0], 3)
    return (kind, scheme, float(tag.split("dt")[-1]) if kind == 0 else 0, tag)


def fmt(x, digits=3):
    return "–" if x is None else f"{x:+.{digits}e}".replace("e-0", "e-").replace("e+0", "e")


COMPACT = ["o2-dt2.5e-3", "o3-dt2.5e-3", "mean-dt2.5e-3", "o2-dt5e-3", "o3-dt5e-3", "mean-dt5e-3",
           "o2-dt1e-2", "o3-dt1e-2", "mean-dt1e-2", "o2-dt2e-2", "o3-dt2e-2", "mean-dt2e-2",
           "o2-tol1e-3-max5e-3", "o3-tol1e-3-max5e-3", "mean-tol1e-3-max1e-2", "accurate"]


def richardson(runs):
    fine, half = (runs.get(t, {}).get("drift_rate") for t in ("o3-dt1.25e-3", "o3-dt2.5e-3"))
    return fine + (fine - half) / 7.0 if fine is not None and half is not None else None


def compact():
    tumbler, corner = load("slow-tumbler"), load("corner")
    rt, rc = richardson(tumbler), richardson(corner)
    print(f"| rung | slow tumbler: steps | drift − Richardson ({fmt(rt)}) | period | corner: steps | drift − Richardson ({fmt(rc)}) | period |")
    print("|---|---|---|---|---|---|---|")
    for tag in COMPACT:
        cells = []
        for runs, ref in ((tumbler, rt), (corner, rc)):
            s = runs[tag]
            r, period = s.get("drift_rate"), s.get("tumbling_period")
            cells += [f"{s['steps']:,}", fmt(None if r is None else r - ref, 1),
                      "–" if period is None else f"{period:.3f}"]
        print(f"| {tag} | " + " | ".join(cells) + " |")


def main():
    if "--compact" in sys.argv:
        return compact()
    for point, title in POINTS:
        runs = load(point)
        if not runs:
            continue
        acc = runs.get("accurate", {}).get("drift_rate")
        rich = richardson(runs)
        print(f"\n**{point}** ({title}); accurate {fmt(acc)}, Richardson (SBDF3, Δt = 2.5e-3 and 1.25e-3) {fmt(rich)}\n")
        print("| rung | steps | migration / dynamics | drift rate ± σ | − accurate | − Richardson | period |")
        print("|---|---|---|---|---|---|---|")
        for tag in sorted(runs, key=order_key):
            s = runs[tag]
            r, se = s.get("drift_rate"), s.get("drift_rate_stderr")
            d_acc = None if r is None or acc is None else r - acc
            d_rich = None if r is None or rich is None else r - rich
            rate = "–" if r is None else f"{fmt(r)} ± {se or 0:.1e}"
            period = s.get("tumbling_period")
            print(f"| {tag} | {s['steps']:,} | {s['migration']} / {s['dynamics']} | {rate} | {fmt(d_acc, 1)} | {fmt(d_rich, 1)} | {'–' if period is None else f'{period:.3f}'} |")


if __name__ == "__main__":
    sys.exit(main())
