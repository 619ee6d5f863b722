#!/usr/bin/env bash
# artis_eval on the bundled demo dataset (data/demo: one kallax task of two
# runs with exact alignments), methods fhdof and seqslam, --online: its
# outputs are byte-identical, timings masked, to the expected files committed
# in tests/apps/expected/eval_demo/ (written by artis_eval before the
# evaluation moved into the artis::pipeline library; see
# tests/apps/expected/eval_demo/README.md). Masked: the seconds column of
# pairs.csv, the seconds/pair column of summary.md, the output folder in the
# printed summary. A rerun reuses every pair and prints the same summary.
# Usage: eval_demo_test.sh ARTIS_EVAL SOURCE_DIR WORK_DIR
set -u
evalapp=$1 src=$2 work=$3
expected=$src/tests/apps/expected/eval_demo
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"

# pairs.csv: the column named "seconds" -> T.
mask_pairs() {
  awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "seconds") c = i; print; next }
                    { $c = "T"; print }' "$1"
}
# summary.md: the last column (seconds/pair) of the frame-based table -> T.
mask_md() {
  awk '/^## / { frame = /^## Frame-based/ }
       frame && /^\| / && !/^\| task/ { sub(/\| [^|]* \|$/, "| T |") } { print }' "$1"
}
compare() {  # name, expected text, actual text
  if [ "$2" != "$3" ]; then
    diff <(echo "$2") <(echo "$3") | head -20 >&2
    fail "$1 differs from the expected output"
  fi
}

run() {  # log
  "$evalapp" "$src/data/demo" --methods fhdof,seqslam --online --figures 0 \
    --out "$work/out" --no-progress > "$work/$1.stdout" 2> "$work/$1.stderr" \
    || fail "artis_eval failed: $(cat "$work/$1.stderr")"
}
run first
for f in summary.csv classes.csv; do
  compare "$f" "$(cat "$expected/$f")" "$(cat "$work/out/$f")"
done
compare pairs.csv "$(mask_pairs "$expected/pairs.csv")" "$(mask_pairs "$work/out/pairs.csv")"
compare summary.md "$(mask_md "$expected/summary.md")" "$(mask_md "$work/out/summary.md")"
compare stdout "$(cat "$expected/stdout.txt")" "$(sed "s#$work/out#OUT#g" "$work/first.stdout")"
# The masks keep the check able to fail: the frame table has its 4 rows.
[ "$(mask_md "$work/out/summary.md" | grep -c '| T |$')" = 4 ] || fail "summary.md mask"
# summary.json records the version and the run's options.
version=$("$evalapp" --version) || fail "--version"
grep -qF "\"artis_version\": \"$version\"" "$work/out/summary.json" \
  || fail "summary.json lacks the version $version"
grep -qF '"online": true' "$work/out/summary.json" || fail "summary.json lacks the options"
grep -qF '"figures": 0' "$work/out/summary.json" || fail "summary.json lacks the options"

# ... and in artis_eval's own form, which --config reads back: the same
# run (every pair reused: their keys hold every option).
python3 -c 'import json, sys; json.dump(json.load(open(sys.argv[1]))["command_config"], open(sys.argv[2], "w"))' \
  "$work/out/summary.json" "$work/config.json" || fail "summary.json lacks command_config"
grep -qF '"eval.methods": "fhdof,seqslam"' "$work/config.json" || fail "command_config lacks the methods"
"$evalapp" "$src/data/demo" --config "$work/config.json" > "$work/config.stdout" 2> "$work/config.stderr" \
  || fail "artis_eval --config command_config failed: $(cat "$work/config.stderr")"
grep -q "computed 0, reused 4 pairs" "$work/config.stdout" || fail "--config command_config: $(cat "$work/config.stdout")"

run rerun
grep -q "computed 0, reused 4 pairs" "$work/rerun.stdout" || fail "rerun: $(cat "$work/rerun.stdout")"
compare "rerun summary.csv" "$(cat "$expected/summary.csv")" "$(cat "$work/out/summary.csv")"
echo "artis_eval demo outputs match the expected files"
