"""Compares two sweeps' summary.csv point by point, matching points by their axis values
(12 significant digits): labels equal, and each drift rate within 3 of its σ (the larger of the
two points' σ) or 1e-5 R per time unit of the other. Prints every point that differs, then a
count; exits 1 if a label differs or a point of OLD is missing from NEW.

Usage: python3 scripts/compare-sweeps.py OLD_SUMMARY_CSV NEW_SUMMARY_CSV"""
import csv
import sys


def rows(path):
    out = {}
    for r in csv.DictReader(open(path)):
        out[(f"{float(r['capillary']):.12g}", f"{float(r['viscosity_ratio']):.12g}")] = r
    return out


def num(r, k):
    return float(r[k]) if r.get(k) not in (None, "") else None


def main(old_path, new_path):
    old, new = rows(old_path), rows(new_path)
    labels_differ, rates_differ, missing, widest = 0, 0, 0, 0.0
    for key, o in sorted(old.items(), key=lambda kv: (float(kv[0][0]), float(kv[0][1]))):
        n = new.get(key)
        if n is None:
            missing += 1
            print(f"Ca = {key[0]}, λ = {key[1]}: missing from the new sweep")
            continue
        same = (o["migration"], o["dynamics"]) == (n["migration"], n["dynamics"])
        ro, rn = num(o, "drift_rate"), num(n, "drift_rate")
        so, sn = num(o, "drift_rate_stderr"), num(n, "drift_rate_stderr")
        shift = None
        if None not in (ro, rn, so, sn):
            shift = abs(rn - ro) / max(so, sn)
            far = shift > 3 and abs(rn - ro) > 1e-5
            widest = max(widest, shift if abs(rn - ro) > 1e-5 else 0.0)
        else:
            far = False
        labels_differ += not same
        rates_differ += far
        if not same or far:
            print(f"Ca = {key[0]}, λ = {key[1]}: {o['migration']}/{o['dynamics']} -> "
                  f"{n['migration']}/{n['dynamics']}; rate {ro} ± {so} -> {rn} ± {sn}"
                  + (f" ({shift:.1f}σ)" if shift is not None else ""))
    print(f"{len(old)} points of the old sweep, {len(new)} of the new: {labels_differ} with other "
          f"labels, {rates_differ} rates beyond 3σ and 1e-5, {missing} missing; the largest shift "
          f"beyond 1e-5 is {widest:.2f}σ")
    return 1 if labels_differ or missing else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
