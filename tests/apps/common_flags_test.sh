#!/usr/bin/env bash
# One behaviour for every app (issue 13, item 5; docs/RELIABILITY.md "Exit
# codes"): for each of artis_synth, artis_features, artis_match, artis_eval,
# artis_online, artis_hands, both as artis_<app> and as `artis <app>`:
#   --version prints the library version (artis --version's) and exits 0;
#   an unknown flag exits 2 (CLI11's parse errors are bad options);
#   a missing input file exits 3 (I/O) with a message naming it;
#   --quiet: no progress and no informational lines (an error still is one
#   line on stderr).
# Usage: common_flags_test.sh BIN_DIR WORK_DIR
set -u
bin=$1 work=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"

version=$("$bin/artis" --version) || fail "artis --version failed"
[ -n "$version" ] || fail "artis --version printed nothing"

expect() {  # code, message (or ""), command...
  local want=$1 msg=$2
  shift 2
  "$@" > out.log 2> err.log
  local rc=$?
  [ "$rc" = "$want" ] || fail "'$*' exited $rc, want $want: $(cat err.log)"
  if [ -n "$msg" ]; then grep -q -- "$msg" err.log || fail "'$*': no '$msg' in: $(cat err.log)"; fi
}

apps="synth features match eval online"
[ -x "$bin/artis_hands" ] && apps="$apps hands"
for app in $apps; do
  for cmd in "$bin/artis_$app" "$bin/artis $app"; do
    # shellcheck disable=SC2086  # "artis app" is two words
    expect 0 "" $cmd --version
    [ "$(cat out.log)" = "$version" ] || fail "$cmd --version printed '$(cat out.log)', want '$version'"
    # shellcheck disable=SC2086
    expect 2 "" $cmd --no-such-flag
  done
done

# A missing input: exit 3 naming the file.
expect 3 "missing.mp4" "$bin/artis_features" missing.mp4 --method seqslam --out f.h5 -q
expect 3 "missing.mp4" "$bin/artis_match" missing.mp4 missing.mp4 --method seqslam -q
expect 3 "missing_ds" "$bin/artis_eval" missing_ds --methods seqslam --out res -q
expect 3 "missing.csv" "$bin/artis_online" missing.mp4 --ref-labels missing.csv --source missing.mp4 --method seqslam --quiet
[ -x "$bin/artis_hands" ] && expect 3 "missing.mp4" "$bin/artis_hands" missing.mp4 -q
expect 3 "missing.yaml" "$bin/artis_synth" --config missing.yaml --out s -q
# ... and the error is the one line on stderr, even with --quiet.
[ "$(wc -l < err.log)" -le 2 ] || fail "more than the error on stderr: $(cat err.log)"

# --quiet: nothing on stdout or stderr for a run that succeeds.
expect 0 "" "$bin/artis_synth" --task kallax --runs 2 --size 64x36 --seed 3 --out ds -q
[ ! -s out.log ] && [ ! -s err.log ] || fail "artis_synth -q printed: $(cat out.log err.log)"
expect 0 "" "$bin/artis_features" ds/kallax/run00.mp4 --method seqslam --out f.h5 --quiet
[ ! -s out.log ] && [ ! -s err.log ] || fail "artis_features --quiet printed: $(cat out.log err.log)"
[ -s f.h5 ] || fail "artis_features --quiet wrote no f.h5"
expect 0 "" "$bin/artis_match" ds/kallax/run00.mp4 ds/kallax/run01.mp4 --method seqslam \
  --ref-labels ds/kallax/run00.csv --obs-labels ds/kallax/run01.csv --out m.json --quiet
[ ! -s out.log ] && [ ! -s err.log ] || fail "artis_match --quiet printed: $(cat out.log err.log)"
expect 0 "" "$bin/artis_eval" ds --methods seqslam --figures 0 --out res --quiet
[ ! -s out.log ] && [ ! -s err.log ] || fail "artis_eval --quiet printed: $(cat out.log err.log)"
[ -s res/summary.csv ] || fail "artis_eval --quiet wrote no summary.csv"
expect 0 "" "$bin/artis_online" ds/kallax/run00.mp4 --ref-labels ds/kallax/run00.csv \
  --source ds/kallax/run01.mp4 --obs-labels ds/kallax/run01.csv --method seqslam --quiet
[ ! -s err.log ] || fail "artis_online --quiet printed on stderr: $(cat err.log)"
[ "$(wc -l < out.log)" = 1 ] && grep -q '"type": *"summary"' out.log \
  || fail "artis_online --quiet: want only the summary line, got: $(head -c 300 out.log)"
# artis_online takes the track method's stack by artis_match's names
# (--features.stack.*): the same estimates as the JSON form (seqslam, the
# cheap block), an unknown method in the flag refused (so the flag reaches
# the extractor), and the flag refused for track features that are no stack.
steps() { grep -o '"ref_frame": *-\?[0-9]*\|"action_id": *-\?[0-9]*' out.log; }
online_track() {
  expect "$1" "$2" "$bin/artis_online" ds/kallax/run00.mp4 --ref-labels ds/kallax/run00.csv \
    --source ds/kallax/run01.mp4 --method track "${@:3}"
}
online_track 0 "" --features.stack.methods seqslam
steps > alias.txt
online_track 0 "" --online.track_features.method_options_json '{"methods": ["seqslam"]}'
steps > json.txt
[ -s alias.txt ] && cmp -s alias.txt json.txt \
  || fail "artis_online --features.stack.methods seqslam differs from the JSON form"
online_track 2 "no_such_method" --features.stack.methods no_such_method
online_track 2 "not stack" --online.track_features.method cnn --stack-weights 1
# Without --quiet the same runs say what they did.
expect 0 "" "$bin/artis_eval" ds --methods seqslam --figures 0 --out res --no-progress
grep -q "reused 2 pairs" out.log || fail "artis_eval printed no summary: $(cat out.log)"
echo "common flags: ok"
