#!/usr/bin/env bash
# The main job on the bundled demo data: align the demo observation with the
# demo reference and write the matches, the match plot and the metrics to
# out/demo/. Run after scripts/setup.sh.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
BIN="${ARTIS_BUILD_DIR:-$ROOT/build}/bin"
OUT="$ROOT/out/demo"
mkdir -p "$OUT"
DEMO="$ROOT/data/demo/kallax"
if [[ ! -f "$DEMO/actions.txt" ]]; then
  echo "[demo] data/demo missing: generating a demo task with artis_synth" >&2
  DEMO="$OUT/kallax"
  "$BIN/artis_synth" --task kallax --runs 2 --size 320x180 --seed 7 --out "$OUT"
fi
REF="$(ls "$DEMO"/*.mp4 | sort | head -1)"
OBS="$(ls "$DEMO"/*.mp4 | sort | sed -n 2p)"
echo "[demo] reference:   $REF" >&2
echo "[demo] observation: $OBS" >&2
if [[ -x "$BIN/artis_match" ]]; then
  "$BIN/artis_match" "$REF" "$OBS" --method fhdof \
    --ref-labels "${REF%.mp4}.csv" --obs-labels "${OBS%.mp4}.csv" \
    --out "$OUT/matches.csv" --plot "$OUT/matches.png" --cache "$OUT/cache"
  echo "[demo] wrote $OUT/matches.csv and $OUT/matches.png" >&2
else
  echo "[demo] artis_match is not built yet; it would consume:" >&2
  echo "  reference $REF with labels ${REF%.mp4}.csv" >&2
  echo "  observation $OBS with labels ${OBS%.mp4}.csv" >&2
fi
