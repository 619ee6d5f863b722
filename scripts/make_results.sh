#!/usr/bin/env bash
# Regenerates docs/RESULTS.md's numbers: the datasets (synthetic KALLAX and
# LACK side table, 10 runs each at 320x180; the gestures task from
# ../shared/data/gestures) and the artis_eval runs, then copies the summary
# tables and a few figures into docs/results/.
#
#   scripts/make_results.sh [BUILD_DIR (default build)] [OUT (default out)]
#
# Needs the built artis_synth and artis_eval, the Python module (for the
# gestures script: BUILD_DIR/python, or PYTHONPATH) and, for TPDF, the CNN
# model (models/efficientnet_lite0.onnx, written by scripts/export_models.py).
# Reruns are cheap: features are cached and finished pairs are reused.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out}
py=${PYTHON:-$root/.venv/bin/python}
[ -x "$py" ] || py=/work/main/.venv/bin/python
synth=$build/bin/artis_synth
evalapp=$build/bin/artis_eval
ds=$out/datasets
res=$out/results
docs=$root/docs/results
mkdir -p "$ds" "$res" "$docs"
# Copies a PNG into docs/ at 70 % size with a 64-colour palette (a full-size
# match plot with its heat map is ~0.9 MB).
shrink() {
  "$py" - "$1" "$2" <<'PY'
import sys
from PIL import Image
im = Image.open(sys.argv[1]).convert("RGB")
w, h = im.size
im = im.resize((int(w * 0.7), int(h * 0.7)), Image.LANCZOS)
im.quantize(colors=64, method=Image.Quantize.MEDIANCUT).save(sys.argv[2], optimize=True)
PY
}

# 1. Datasets. Steps of 40-80 nominal frames (the library default is 60-120)
#    keep runs at ~600-700 frames, so extraction stays quick on 2 cores.
for task in kallax lack_side; do
  [ -f "$ds/$task/run09.csv" ] || "$synth" --task "$task" --runs 10 --size 320x180 --seed 7 \
    --min-step-frames 40 --max-step-frames 80 --out "$ds"
done
PYTHONPATH=$build/python${PYTHONPATH:+:$PYTHONPATH} "$py" "$root/scripts/make_gestures_dataset.py" --out "$ds"
[ -f "$root/models/efficientnet_lite0.onnx" ] || "$py" "$root/scripts/export_models.py"

common=(--out "$res/main" --cache "$res/cache" --figures 2)
# 2. FHDOF and SeqSLAM, every ordered pair, all three tasks.
"$evalapp" "$ds" --methods fhdof,seqslam --pairs all "${common[@]}"
# 3. TPDF (CNN features), every ordered pair of the gestures task only (CNN
#    extraction runs at ~4 fps on the shared 2-core machine).
"$evalapp" "$ds/gestures" --methods fhdof,tpdf,seqslam --pairs all "${common[@]}"
mkdir -p "$docs/gestures"
cp "$res/main/summary.csv" "$res/main/summary.md" "$docs/gestures/"
shrink "$res/main/gestures/pr_curves.png" "$docs/gestures/pr_curves.png"
for m in fhdof tpdf seqslam; do
  shrink "$res/main/gestures/$m/P1_o1__P1_o2.png" "$docs/gestures/${m}_P1_o1__P1_o2.png"
done
# 4. FHDOF at the paper's full resolution (flow on the native 640x480 frames
#    instead of the default 320 px working width), gestures task.
"$evalapp" "$ds/gestures" --methods fhdof --pairs all --flow-width 0 \
  --out "$res/gestures_flow_native" --cache "$res/cache" --figures 2
mkdir -p "$docs/gestures_flow_native"
cp "$res/gestures_flow_native/summary.csv" "$res/gestures_flow_native/summary.md" "$docs/gestures_flow_native/"
# 5. Last, so that main/summary.* hold all tasks (reuses every pair).
"$evalapp" "$ds" --methods fhdof,seqslam --pairs all "${common[@]}"
cp "$res/main/summary.csv" "$res/main/summary.md" "$res/main/pairs.csv" "$docs/"
# Figures: P/R curves of the synthetic tasks and their first match plot
# (run00 vs run01) per method.
for task in kallax lack_side; do
  mkdir -p "$docs/$task"
  shrink "$res/main/$task/pr_curves.png" "$docs/$task/pr_curves.png"
  for m in fhdof seqslam; do
    shrink "$res/main/$task/$m/run00__run01.png" "$docs/$task/${m}_run00__run01.png"
  done
done
echo "make_results: tables and figures in $docs"
