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
for method in fhdof tpdf; do
  "$BIN/artis_match" "$REF" "$OBS" --method "$method" \
    --ref-labels "${REF%.mp4}.csv" --obs-labels "${OBS%.mp4}.csv" \
    --out "$OUT/matches_$method.csv" --plot "$OUT/matches_$method.png" --cache "$OUT/cache"
  echo "[demo] $method: wrote $OUT/matches_$method.csv and $OUT/matches_$method.png" >&2
done
# The live overlay of an on-line run of the pair (README "On a robot").
ACTIONS="$DEMO/actions.txt"
"$BIN/artis_online" "$REF" --ref-labels "${REF%.mp4}.csv" --actions "$ACTIONS" \
  --source "$OBS" --method fhdof --overlay "$OUT/overlay.mp4" >"$OUT/online.jsonl"
echo "[demo] online: wrote $OUT/online.jsonl and the overlay video $OUT/overlay.mp4" >&2
