#!/usr/bin/env bash
# Regenerates the paper reproduction from scratch and says how long it took:
#   1. Figs. 1, 2, 3, 5 and the robustness runs: `vesphase figure all --rerun` re-simulates
#      every run of sweeps/paper/ into results/paper/runs/ and writes results/paper/*.svg and
#      results/paper/summary.json;
#   2. Fig. 4: the phase-diagram sweep `vesphase sweep sweeps/tg-phase-paper.json`, then
#      `vesphase plot results/tg-phase-paper`, copied to results/paper/fig4.svg.
#
# Usage: scripts/reproduce.sh [--fresh | --resume] [--jobs N]
#   --fresh   delete results/tg-phase-paper first, so the sweep starts from nothing
#   --resume  keep the sweep's finished points (an interrupted sweep continues)
# With neither, an existing results/tg-phase-paper is an error: the sweep takes hours, so it
# is never thrown away without being asked. --jobs (default: all cores) is used by both steps.
set -euo pipefail
cd "$(dirname "$0")/.."

sweep_mode=""
jobs=$(nproc 2>/dev/null || echo 1)
while [ $# -gt 0 ]; do
  case "$1" in
    --fresh | --resume) sweep_mode="$1" ;;
    --jobs) jobs="$2"; shift ;;
    *) echo "usage: $0 [--fresh | --resume] [--jobs N]" >&2; exit 2 ;;
  esac
  shift
done

sweep_dir=results/tg-phase-paper
if [ -e "$sweep_dir" ]; then
  case "$sweep_mode" in
    --fresh) rm -rf "$sweep_dir" ;;
    --resume) ;;
    *)
      echo "$sweep_dir exists: pass --fresh to redo the sweep from nothing or --resume to keep its finished points" >&2
      exit 2
      ;;
  esac
fi

elapsed() { # seconds -> "1 h 02 min 03 s"
  local s=$1
  printf '%d h %02d min %02d s' $((s / 3600)) $((s % 3600 / 60)) $((s % 60))
}

start=$SECONDS
cargo build --release -p vesphase-cli --bin vesphase
vesphase=target/release/vesphase
built=$SECONDS

"$vesphase" figure all --rerun --jobs "$jobs"
figures=$SECONDS

# Exit 3: every point ran, some failed (they are drawn as failed): the figure is still made.
"$vesphase" sweep sweeps/tg-phase-paper.json --jobs "$jobs" || [ $? -eq 3 ]
"$vesphase" plot "$sweep_dir"
mkdir -p results/paper
cp "$sweep_dir/phase-diagram.svg" results/paper/fig4.svg
done_at=$SECONDS

echo
echo "build:                          $(elapsed $((built - start)))"
echo "figures 1, 2, 3, 5, robustness: $(elapsed $((figures - built)))"
echo "Fig. 4 sweep and plot:          $(elapsed $((done_at - figures)))"
echo "total:                          $(elapsed $((done_at - start)))"
