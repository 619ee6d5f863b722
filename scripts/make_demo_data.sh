#!/usr/bin/env bash
# Regenerates the committed demo task data/demo/kallax/: two short runs of the
# synthetic KALLAX drawer task at 320x180 (run00 = reference, person 0, macro
# order [side panels, screwdriver]; run01 = another person, macro order
# [left panel, screwdriver, right panel, screwdriver]). Deterministic: the
# same command gives the same labels and frames. Run after the build.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="${ARTIS_BUILD_DIR:-$ROOT/build}/bin"
rm -rf "$ROOT/data/demo/kallax"
"$BIN/artis_synth" --task kallax --runs 2 --size 320x180 --seed 1 \
  --min-step-frames 30 --max-step-frames 50 --min-gap-frames 4 --max-gap-frames 10 \
  --out "$ROOT/data/demo"
du -sh "$ROOT/data/demo/kallax"
