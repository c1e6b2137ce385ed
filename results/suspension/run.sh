#!/bin/bash
# Runs everything docs/suspension.md reports, into a results root (default results/), then
# copies what is committed into results/suspension/ (curate.sh). Run from the repository's root:
#   bash results/suspension/run.sh [ROOT]
# About 95 minutes on 2 cores (docs/suspension.md, "Cost"). A killed run resumes: the sweeps keep
# their finished points (checked), the convergence runs are redone.
set -euo pipefail
root=${1:-results}
vesphase=${VESPHASE:-target/release/vesphase}
for s in tg-crowd tg-crowd-mixture tg-crowd-region; do
  "$vesphase" sweep sweeps/$s.json --results "$root"
done
for c in n48 dt005 mixture-n48; do
  "$vesphase" run results/suspension/convergence/$c.json --out "$root/convergence/$c" --force
done
bash results/suspension/curate.sh "$root"
