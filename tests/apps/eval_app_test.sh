#!/usr/bin/env bash
# End-to-end test of artis_eval on a tiny synthetic dataset (2 runs of
# lack_side at 160x90, methods fhdof and seqslam):
#   outputs exist, summary.csv has the exact header and one row per method
#   and baseline (linear, random) with 2 pairs (no self-pairs) and ratios in
#   [0, 1]; on two identical runs the linear baseline (the identity) scores
#   exactly 1 and the random one far less; a rerun reuses every
#   pair; a changed matcher option recomputes only that method's pairs, and
#   the same option from a --config file (dotted key) is the same input;
#   bad inputs exit non-zero with a clear message.
# Usage: eval_app_test.sh ARTIS_SYNTH ARTIS_EVAL WORK_DIR
set -u
synth=$1 evalapp=$2 work=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"

"$synth" --task lack_side --runs 2 --size 160x90 --seed 3 --min-step-frames 15 \
  --max-step-frames 20 --min-gap-frames 3 --max-gap-frames 6 --out "$work/ds" \
  > "$work/synth.log" 2>&1 || fail "artis_synth failed: $(cat "$work/synth.log")"

out=$work/out
"$evalapp" "$work/ds" --methods fhdof,seqslam --out "$out" --no-progress \
  > "$work/run1.log" 2>&1 || fail "first run failed: $(cat "$work/run1.log")"
grep -q "computed 4, reused 0 pairs" "$work/run1.log" || fail "first run: $(cat "$work/run1.log")"
for f in pairs.csv summary.csv summary.md lack_side/pr_curves.png \
         lack_side/fhdof/run00__run01.json lack_side/fhdof/run00__run01.png \
         lack_side/seqslam/run01__run00.json lack_side/seqslam/run01__run00.png; do
  [ -s "$out/$f" ] || fail "missing output $f"
done
ls "$out"/cache/*.h5 > /dev/null 2>&1 || fail "no cached features in $out/cache"

header=$(head -1 "$out/summary.csv")
expected="task,method,precision,recall,f1,pairs,baseline,frame_precision,frame_recall,frame_f1"
expected+=",step_accuracy,tracked_accuracy,next_announced_rate,transitions,online_current_accuracy"
expected+=",online_next_announced_rate,online_high_conf_share,online_high_conf_accuracy,online_ece"
[ "$header" = "$expected" ] || fail "summary.csv header '$header'"
rows=$(tail -n +2 "$out/summary.csv")
[ "$(echo "$rows" | wc -l)" = 4 ] || fail "summary.csv rows: $rows"
echo "$rows" | awk -F, '
  $1 != "lack_side" || ($2 != "fhdof" && $2 != "seqslam" && $2 != "linear" && $2 != "random") { print "bad row " $0; bad = 1 }
  ($2 == "linear" || $2 == "random") != ($7 == 1) { print "baseline flag in " $0; bad = 1 }
  { for (i = 8; i <= 13; ++i) if ($i == "" || $i < 0 || $i > 1) { print "column " i " out of [0,1] in " $0; bad = 1 } }
  $6 != 2 { print "pairs " $6 " != 2 in " $0; bad = 1 }
  { for (i = 3; i <= 5; ++i) if ($i == "" || $i < 0 || $i > 1) { print "ratio out of [0,1] in " $0; bad = 1 } }
  $2 == "seqslam" && $4 <= 0 { print "seqslam recall 0 on an easy task: " $0; bad = 1 }
  END { exit bad }' || fail "summary.csv values"
# pairs.csv: 2 methods x 2 ordered pairs, the linear baseline's 2 and the
# random baseline's 2 x 5 seeds; never a run against itself.
[ "$(tail -n +2 "$out/pairs.csv" | wc -l)" = 16 ] || fail "pairs.csv rows"
tail -n +2 "$out/pairs.csv" | awk -F, '$3 == $4 { exit 1 }' || fail "self-pair in pairs.csv"
[ "$(awk -F, '$2 == "random" && $26 != "" { n++ } END { print n }' "$out/pairs.csv")" = 10 ] \
  || fail "random baseline seeds in pairs.csv"
grep -q "^| lack_side (2) |" "$out/summary.md" || fail "summary.md table: $(cat "$out/summary.md")"
grep -q "random R | random F1 |" "$out/summary.md" || fail "summary.md lacks the baselines"
grep -q "^## Per class" "$out/summary.md" || fail "summary.md lacks the per-class table"
head -1 "$out/classes.csv" | grep -q "^task,method,action,pairs,support,predicted,correct,accuracy" \
  || fail "classes.csv header: $(head -1 "$out/classes.csv")"
grep -q "^lack_side,linear," "$out/classes.csv" || fail "classes.csv lacks the baselines"

# Two identical runs: the diagonal is the identity, so the linear baseline is
# exactly right (class-coverage F1, frame F1, frame accuracy and every
# next step announced on the frame before it starts: segments of 15-20
# frames outlast the 5-frame hysteresis); random is far from it.
mkdir -p "$work/same/twins"
cp "$work/ds/lack_side/run00.mp4" "$work/same/twins/run00.mp4"
cp "$work/ds/lack_side/run00.mp4" "$work/same/twins/run01.mp4"
cp "$work/ds/lack_side/run00.csv" "$work/same/twins/run00.csv"
cp "$work/ds/lack_side/run00.csv" "$work/same/twins/run01.csv"
cp "$work/ds/lack_side/actions.txt" "$work/same/twins/actions.txt"
"$evalapp" "$work/same/twins" --methods seqslam --out "$work/same/out" --no-progress \
  > "$work/same.log" 2>&1 || fail "twins run failed: $(cat "$work/same.log")"
awk -F, '
  $2 == "linear" && ($5 != "1.0000" || $10 != "1.0000" || $11 != "1.0000" || $13 != "1.0000" || $14 < 4) {
    print "linear on identical runs: " $0; bad = 1 }
  $2 == "random" && ($11 == "" || $11 >= 0.5 || $13 == "") { print "random on identical runs: " $0; bad = 1 }
  END { exit bad }' "$work/same/out/summary.csv" || fail "baselines on identical runs: $(cat "$work/same/out/summary.csv")"

# Rerun: nothing recomputed.
"$evalapp" "$work/ds" --methods fhdof,seqslam --out "$out" --no-progress \
  > "$work/run2.log" 2>&1 || fail "second run failed"
grep -q "computed 0, reused 4 pairs" "$work/run2.log" || fail "second run: $(cat "$work/run2.log")"

# A changed FHDOF option recomputes the 2 FHDOF pairs only; the same value
# from a config file is the same input.
"$evalapp" "$work/ds" --methods fhdof,seqslam --out "$out" --no-progress \
  --fhdof.search.ds 8 > "$work/run3.log" 2>&1 || fail "third run failed: $(cat "$work/run3.log")"
grep -q "computed 2, reused 2 pairs" "$work/run3.log" || fail "third run: $(cat "$work/run3.log")"
printf '{"fhdof.search.ds": 8, "methods": "fhdof,seqslam", "no-progress": true}\n' > "$work/config.json"
"$evalapp" "$work/ds" --out "$out" --config "$work/config.json" \
  > "$work/run4.log" 2>&1 || fail "config run failed: $(cat "$work/run4.log")"
grep -q "computed 0, reused 4 pairs" "$work/run4.log" || fail "config run: $(cat "$work/run4.log")"

# --online adds the on-line recognizer's anticipation metrics per pair (and
# recomputes, since the pair results now hold more).
"$evalapp" "$work/ds" --methods fhdof --out "$work/online" --cache "$out/cache" --no-progress \
  --online > "$work/run5.log" 2>&1 || fail "online run failed: $(cat "$work/run5.log")"
head -1 "$work/online/pairs.csv" | grep -q "online_current_accuracy,online_anticipation_rate" \
  || fail "online columns missing: $(head -1 "$work/online/pairs.csv")"
awk -F, 'NR > 1 && $2 == "fhdof" { if ($23 == "" || $23 < 0 || $23 > 1 || $31 == "" || $31 < 0 || $31 > 1) bad = 1 }
  END { exit bad }' \
  "$work/online/pairs.csv" || fail "online accuracy not in [0,1]: $(cat "$work/online/pairs.csv")"
awk -F, '$2 == "fhdof" { if ($15 == "" || $15 < 0 || $15 > 1 || $17 == "") bad = 1 } END { exit bad }' \
  "$work/online/summary.csv" || fail "online summary columns: $(cat "$work/online/summary.csv")"
grep -q "^## Reliability of the on-line confidence" "$work/online/summary.md" \
  || fail "summary.md lacks the reliability table"

# Bad inputs.
"$evalapp" "$work/missing" --methods fhdof --out "$work/o2" --no-progress > "$work/bad1.log" 2>&1
rc=$?
[ $rc -ne 0 ] || fail "missing dataset exited 0"
grep -q "does not exist" "$work/bad1.log" || fail "missing dataset message: $(cat "$work/bad1.log")"
"$evalapp" "$work/ds" --methods fhdof,sift --out "$work/o3" --no-progress > "$work/bad2.log" 2>&1
rc=$?
[ $rc -ne 0 ] || fail "unknown method exited 0"
grep -q "sift" "$work/bad2.log" || fail "unknown method message: $(cat "$work/bad2.log")"
"$evalapp" "$work/ds" --pairs some --out "$work/o4" --no-progress > "$work/bad3.log" 2>&1
[ $? -ne 0 ] || fail "unknown pair mode exited 0"
grep -q "first-as-reference" "$work/bad3.log" || fail "pair mode message: $(cat "$work/bad3.log")"
echo "artis_eval end-to-end: OK"
