"""One point of the paper's grid as a scene, for the scripts that rerun grid points
(scripts/slow-drift.sh, scripts/first-order-dt.sh): a sweep spec's `base` with the point's exact
Ca and λ as the paper sweep computed them (its committed results/paper/fig4-sweep/summary.csv,
matched to 4 significant digits), so the scene is the sweep's own to the last digit."""
import csv
import json
import sys

SUMMARY = "results/paper/fig4-sweep/summary.csv"


def grid_scene(spec_path, ca, lam, duration, resolution=None):
    """The scene of grid point (`ca`, `lam`, strings as summary.csv rounds them) of the spec at
    `spec_path`, run for `duration`; `resolution` (a dict) updates the base's resolution."""
    for r in csv.DictReader(open(SUMMARY)):
        if f"{float(r['capillary']):.4g}" == ca and f"{float(r['viscosity_ratio']):.4g}" == lam:
            scene = json.load(open(spec_path))["base"]
            scene["capillary"] = float(r["capillary"])
            scene["viscosity_ratio"] = float(r["viscosity_ratio"])
            scene["duration"] = float(duration)
            if resolution is not None:
                scene["resolution"] = {**scene.get("resolution", {}), **resolution}
            return scene
    sys.exit(f"no point Ca = {ca}, λ = {lam} in {SUMMARY}")
