#!/bin/bash
# Issue #12 step-size table: d(30) and θ(30) of the paper's Fig. 1c and 1d at N = 32, fixed Δt,
# order 1 (correction only) and SBDF2 (correction + redistribution), against `accurate`.
set -e
for s in tg-lambda1-ca17 tg-lambda10-ca17; do
  target/release/vesphase accuracy sweeps/scenes/$s.json --out results/accuracy/step-size-$s \
    --duration 30 --no-grid --fixed-dt 1e-3,2e-3,5e-3,1e-2,2e-2,4e-2 --orders 1,2 --step-points 32 --jobs 1 --force
done
