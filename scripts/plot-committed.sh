#!/usr/bin/env bash
# Redraws every committed sweep figure from the committed tables (summary.csv, boundary.csv,
# spec.json), with `vesphase plot` on a copy of each folder, and copies the SVGs back:
# results/paper/fig4.svg and fig4-rates.svg, fig4-numerics.svg, fig4-vs-numerics.svg, and
# each results/reduced-area/*/ map (labels) with its facets'. Then renders each to PNG beside it in
# /tmp/vesphase-committed-png/ (rsvg-convert, when installed) for looking at.
# Usage: [VESPHASE=BIN] scripts/plot-committed.sh
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${VESPHASE:-}" ]; then
  cargo build --release -q -p vesphase-cli --bin vesphase
fi
vesphase=${VESPHASE:-$PWD/target/release/vesphase}
work=$(mktemp -d /tmp/vesphase-plot-committed.XXXXXX)

# plot_copy FOLDER NAME: the folder's tables copied to $work/NAME and plotted (SVG only).
plot_copy() {
  local from=$1 name=$2
  mkdir -p "$work/$name"
  cp "$from"/{summary.csv,boundary.csv,spec.json} "$work/$name/"
  if [ -d "$from/facets" ]; then cp -r "$from/facets" "$work/$name/"; fi
  "$vesphase" plot "$work/$name" --format svg >/dev/null
}

plot_copy results/paper/fig4-sweep tg-phase-paper
cp "$work/tg-phase-paper/phase-diagram.svg" results/paper/fig4.svg
cp "$work/tg-phase-paper/drift-rate.svg" results/paper/fig4-rates.svg
plot_copy results/paper/fig4-numerics-sweep tg-phase-paper-numerics
cp "$work/tg-phase-paper-numerics/phase-diagram.svg" results/paper/fig4-numerics.svg
"$vesphase" plot "$work/tg-phase-paper" --beside "$work/tg-phase-paper-numerics" \
  --out results/paper/fig4-vs-numerics.svg --format svg >/dev/null
for dir in results/reduced-area/*/; do
  [ -f "$dir/spec.json" ] || continue
  name=$(basename "$dir")
  plot_copy "$dir" "$name"
  # The labels only: these maps are read for their dynamics boundary (docs/reduced-area.md).
  cp "$work/$name/phase-diagram.svg" "$dir/"
  if [ -d "$dir/facets" ]; then
    for facet in "$dir"/facets/*/; do
      cp "$work/$name/facets/$(basename "$facet")/phase-diagram.svg" "$facet/"
    done
  fi
done
if command -v rsvg-convert >/dev/null; then
  png=/tmp/vesphase-committed-png
  mkdir -p "$png"
  for svg in results/paper/fig4*.svg results/reduced-area/*/*.svg results/reduced-area/*/facets/*/*.svg; do
    rsvg-convert -w 900 "$svg" -o "$png/$(echo "$svg" | tr / _).png"
  done
  echo "PNGs in $png" >&2
fi
rm -rf "$work"
