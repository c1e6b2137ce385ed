#!/bin/bash
# The step-size table: d(30) and θ(30) of the paper's Fig. 1c and 1d at N = 32, fixed Δt,
# order 1 (correction only) and SBDF2 (correction + redistribution), against `accurate`.
# Outputs in results/accuracy/step-size-*/. Usage (from the checkout): results/accuracy/step-size.sh
exec scripts/accuracy-ladder.sh step-size tg-lambda1-ca17 tg-lambda10-ca17 -- \
  --duration 30 --no-grid --fixed-dt 1e-3,2e-3,5e-3,1e-2,2e-2,4e-2 --orders 1,2 --step-points 32 --jobs 1 --force
