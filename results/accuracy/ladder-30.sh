#!/bin/bash
# Issue #12 step-size ladder: 30 time units of each scene (grid corners from the phase-diagram
# start and the paper's Fig. 1c/1d), the presets, N = 48 SBDF2 fixed steps 2e-3 … 2e-2, and
# N = 48 adaptive rungs with largest step 1e-2 at tolerances 1e-3 and 1e-2, against `accurate`.
set -e
for s in tg-grid-ca0.1-lambda1 tg-grid-ca0.1-lambda26.8 tg-grid-ca17-lambda1 tg-grid-ca17-lambda26.8 \
         tg-grid-ca80-lambda1 tg-grid-ca80-lambda26.8 tg-lambda1-ca17 tg-lambda10-ca17; do
  target/release/vesphase accuracy sweeps/scenes/$s.json --out results/accuracy/ladder30-$s \
    --duration 30 --points 48 --tolerances 1e-3,1e-2 --max-dt 1e-2 \
    --fixed-dt 2e-3,5e-3,1e-2,2e-2 --orders 2 --step-points 48 --jobs 1 --force
done
