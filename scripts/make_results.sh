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
# Copies a PNG into docs/ at 60 % size with a 64-colour palette (a full-size
# match plot with its heat map is ~0.9 MB).
shrink() {
  "$py" - "$1" "$2" <<'PY'
import sys
from PIL import Image
im = Image.open(sys.argv[1]).convert("RGB")
w, h = im.size
im = im.resize((int(w * 0.6), int(h * 0.6)), Image.LANCZOS)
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
for m in fhdof tpdf; do
  shrink "$res/main/gestures/$m/P1_o1__P1_o2.png" "$docs/gestures/${m}_P1_o1__P1_o2.png"
done
# 3b. TPDF on the synthetic tasks, runs run00-run03 (a folder of symlinks,
#     every ordered pair = 12 per task). FHDOF and SeqSLAM on the same pairs
#     are pooled from their per-pair results of step 2.
link_runs() {  # TASK RUN...: symlinks to those runs in $out/datasets_links/TASK
  local task=$1; shift
  local sub=$out/datasets_links/$task
  mkdir -p "$sub"
  ln -sf "$ds/$task/actions.txt" "$sub/"
  for r in "$@"; do
    for e in mp4 csv align.csv; do ln -sf "$ds/$task/$r.$e" "$sub/$r.$e"; done
  done
}
rm -rf "$out/datasets_links"
for task in kallax lack_side; do link_runs "$task" run00 run01 run02 run03; done
"$evalapp" "$out/datasets_links" --methods tpdf --pairs all --out "$res/sub4" --cache "$res/cache" --figures 1
mkdir -p "$docs/sub4"
"$py" - "$res" > "$docs/sub4/summary.csv" <<'PY'
import glob, json, sys
res = sys.argv[1]
runs = {"run00", "run01", "run02", "run03"}
print("task,method,precision,recall,f1,pairs")
for task in ["kallax", "lack_side"]:
    for m, root in [("fhdof", "main"), ("tpdf", "sub4"), ("seqslam", "main")]:
        tp = fp = fn = n = 0
        for f in glob.glob(f"{res}/{root}/{task}/{m}/*.json"):
            j = json.load(open(f))
            if j["reference"] not in runs or j["observation"] not in runs:
                continue
            c = j["coverage"]["fixed"]
            tp, fp, fn, n = tp + c["tp"], fp + c["fp"], fn + c["fn"], n + 1
        p = tp / (tp + fp) if tp + fp else 0.0
        r = tp / (tp + fn) if tp + fn else 0.0
        f1 = 2 * p * r / (p + r) if p + r else 0.0
        print(f"{task},{m},{p:.4f},{r:.4f},{f1:.4f},{n}")
PY
# 3c. TPDF on all 10 runs of a synthetic task (the same symlinks, so the CNN
#     features of run00-run03 come from the cache).
for task in kallax lack_side; do
  link_runs "$task" run04 run05 run06 run07 run08 run09
  "$evalapp" "$out/datasets_links/$task" --methods tpdf --pairs all --out "$res/${task}_tpdf10" \
    --cache "$res/cache" --figures 1
  mkdir -p "$docs/${task}_tpdf10"
  cp "$res/${task}_tpdf10/summary.csv" "$res/${task}_tpdf10/summary.md" "$docs/${task}_tpdf10/"
done
# 4. FHDOF at the paper's full resolution (flow on the native 640x480 frames
#    instead of the default 320 px working width), gestures task.
"$evalapp" "$ds/gestures" --methods fhdof --pairs all --features.fhdof.flow_width 0 \
  --out "$res/gestures_flow_native" --cache "$res/cache" --figures 2
mkdir -p "$docs/gestures_flow_native"
cp "$res/gestures_flow_native/summary.csv" "$res/gestures_flow_native/summary.md" "$docs/gestures_flow_native/"
# 5. Last, so that main/summary.* hold all tasks (reuses every pair).
"$evalapp" "$ds" --methods fhdof,seqslam --pairs all "${common[@]}"
cp "$res/main/summary.csv" "$res/main/summary.md" "$res/main/pairs.csv" "$docs/"
# Figures (kept to a few 100 kB): P/R curves of the synthetic tasks and the
# KALLAX run00 vs run01 match plots of FHDOF and SeqSLAM.
for task in kallax lack_side; do
  mkdir -p "$docs/$task"
  shrink "$res/main/$task/pr_curves.png" "$docs/$task/pr_curves.png"
done
for m in fhdof seqslam; do
  shrink "$res/main/kallax/$m/run00__run01.png" "$docs/kallax/${m}_run00__run01.png"
done
echo "make_results: tables and figures in $docs"
