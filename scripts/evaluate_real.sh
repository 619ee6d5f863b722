#!/usr/bin/env bash
# The real-footage results page, docs/RESULTS_REAL.md: every method artis_eval
# knows, on every ordered pair of runs of each dataset, off-line and on-line,
# always beside the two trivial baselines (linear time warp, random
# alignment), with the default options and the fixed threshold 0.5 (nothing
# tuned on the pairs it is scored on).
#
#   scripts/evaluate_real.sh [BUILD_DIR (default build)] [OUT (default out/real)]
#
# Datasets: ../shared/data/pskus (13 real hand-washing runs, already a task
# folder), the gestures task (scripts/make_gestures_dataset.py from
# ../shared/data/gestures), and the synthetic kallax and lack_side tasks
# (artis_synth, SYNTH_RUNS runs each, default 5). A dataset whose source is
# absent is skipped with a message.
# Methods: `artis_eval --list-methods` (first word of each line) when the
# flag exists, else fhdof,seqslam,tpdf; METHODS=a,b overrides.
# RESULTS_NOTE adds a sentence to the page. ONLINE=0 skips the on-line runs; TASKS="pskus gestures" runs only those
# (default: pskus gestures kallax lack_side). Reruns are cheap: features are cached in
# OUT/cache and finished pairs are reused. Needs the built artis_eval,
# artis_synth, the Python module (BUILD_DIR/python, for the gestures task) and
# models/efficientnet_lite0.onnx (TPDF).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/real}
py=${PYTHON:-$root/.venv/bin/python}
[ -x "$py" ] || py=/work/main/.venv/bin/python
evalapp=$build/bin/artis_eval
synth=$build/bin/artis_synth
ds=$out/datasets
cache=$out/cache
runs=${SYNTH_RUNS:-5}
mkdir -p "$ds" "$cache"
start=$(date +%s)

if [ -n "${METHODS:-}" ]; then
  methods=$METHODS
elif list=$("$evalapp" --list-methods 2>/dev/null) && [ -n "$list" ]; then
  methods=$(echo "$list" | awk 'NF { print $1 }' | paste -sd, -)
else
  methods=fhdof,seqslam,tpdf
fi
echo "evaluate_real: methods $methods" >&2

# name=task folder, in page order.
want=" ${TASKS:-pskus gestures kallax lack_side} "
tasks=()
if [[ $want != *" pskus "* ]]; then
  :
elif [ -f "$root/../shared/data/pskus/actions.txt" ]; then
  tasks+=("pskus=$root/../shared/data/pskus")
else
  echo "evaluate_real: ../shared/data/pskus is absent; skipping it" >&2
fi
if [[ $want != *" gestures "* ]]; then
  :
elif [ -d "$root/../shared/data/gestures" ]; then
  # Only once: the script rewrites its clip lists, and a new modification
  # time is a new feature-cache key.
  [ -f "$ds/gestures/actions.txt" ] ||
    PYTHONPATH=$build/python${PYTHONPATH:+:$PYTHONPATH} "$py" "$root/scripts/make_gestures_dataset.py" \
      --out "$ds" > /dev/null
  tasks+=("gestures=$ds/gestures")
else
  echo "evaluate_real: ../shared/data/gestures is absent; skipping it" >&2
fi
last=$(printf 'run%02d' $((runs - 1)))
for task in kallax lack_side; do
  [[ $want == *" $task "* ]] || continue
  [ -f "$ds/$task/$last.csv" ] || "$synth" --task "$task" --runs "$runs" --size 320x180 --seed 7 \
    --min-step-frames 20 --max-step-frames 40 --out "$ds" > /dev/null
  tasks+=("$task=$ds/$task")
done

online=(--online)
[ "${ONLINE:-1}" = 0 ] && online=()
for t in "${tasks[@]}"; do
  name=${t%%=*}
  dir=${t#*=}
  echo "evaluate_real: $name ($dir)" >&2
  "$evalapp" "$dir" --methods "$methods" --pairs all "${online[@]}" --out "$out/$name" \
    --cache "$cache" --figures 1 --no-progress
done
seconds=$(( $(date +%s) - start ))

names=()
for t in "${tasks[@]}"; do names+=("${t%%=*}=$out/${t%%=*}"); done
"$py" "$root/scripts/results_real_page.py" --out "$root/docs/RESULTS_REAL.md" --seconds "$seconds" \
  --commit "$(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet HEAD -- src include apps || echo '+local changes')" \
  --methods "$methods" --note "${RESULTS_NOTE:-}" "${names[@]}"
echo "evaluate_real: wrote docs/RESULTS_REAL.md in ${seconds} s" >&2
