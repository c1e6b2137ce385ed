#!/bin/bash
# The step-size ladder: 30 time units of each scene (grid corners from the phase-diagram start
# and the paper's Fig. 1c/1d), the presets, N = 48 SBDF2 fixed steps 2e-3 … 2e-2, and N = 48
# adaptive rungs with largest step 1e-2 at tolerances 1e-3 and 1e-2, against `accurate`.
# Outputs in results/accuracy/ladder30-*/. Usage (from the checkout): results/accuracy/ladder-30.sh
exec scripts/accuracy-ladder.sh ladder30 tg-grid-ca{0.1,17,80}-lambda{1,26.8} tg-lambda{1,10}-ca17 -- \
  --duration 30 --points 48 --tolerances 1e-3,1e-2 --max-dt 1e-2 \
  --fixed-dt 2e-3,5e-3,1e-2,2e-2 --orders 2 --step-points 48 --jobs 1 --force
