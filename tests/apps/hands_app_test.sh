#!/usr/bin/env bash
# artis_hands on the first frames of video-samples/cup.mp4 (one hand holding
# a cup in every frame): JSON with one hand a frame and 21 landmarks inside
# the frame, a contact sheet PNG, and an error for a bad flag.
# Usage: hands_app_test.sh ARTIS_HANDS SOURCE_DIR WORK_DIR; exit 77 = skip.
set -euo pipefail
app="$1" src="$2" work="$3"
video="$src/../shared/data/video-samples/cup.mp4"
if [[ ! -f "$video" ]]; then echo "skip: $video absent"; exit 77; fi
models="${ARTIS_MODEL_DIR:-$src/models}"
for m in palm_detection_full.onnx hand_landmark_lite.onnx; do
  if [[ ! -f "$models/$m" ]]; then echo "skip: $models/$m absent (scripts/export_hand_models.py)"; exit 77; fi
done
rm -rf "$work" && mkdir -p "$work"
"$app" "$video" --max-frames 3 --json "$work/hands.json" --sheet "$work/sheet.png" --sheet-frames 2
test -s "$work/sheet.png"
python3 - "$work/hands.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert (d["width"], d["height"]) == (640, 480), d["width"]
assert len(d["frames"]) == 3, len(d["frames"])
for f in d["frames"]:
    assert len(f) == 1, f
    lm = f[0]["landmarks"]
    assert len(lm) == 21 and all(0 <= p[0] < 640 and 0 <= p[1] < 480 for p in lm), lm
    assert f[0]["presence"] > 0.5
PY
if "$app" "$video" --max-hands 0 --max-frames 1 2>"$work/err.txt"; then
  echo "expected an error for --max-hands 0"; exit 1
fi
grep -q max_num_hands "$work/err.txt"
echo "hands_app OK"
