#!/usr/bin/env bash
# Regression tests of the bad-input probe (issue 14): each CASE is one ctest
# (apps/robust/CASE) and checks the exit code (README: 0 ok, 2 bad input or
# options, 3 I/O; a signal kills with 128 + signal), the message, and that no
# input was overwritten and no partial or temporary file was left.
# Usage: robustness_test.sh CASE BIN_DIR WORK_DIR
set -u
case_name=$1 bin=$2 work=$3/$1
fail() { echo "FAIL [$case_name]: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"
cd "$work" || fail "cannot cd $work"

# run EXPECTED_RC NEEDLE CMD...: runs CMD, checks its exit code and that its
# stderr contains NEEDLE (a fixed string; "" = anything).
run() {
  local want=$1 needle=$2
  shift 2
  "$@" > out.log 2> err.log
  local rc=$?
  [ "$rc" = "$want" ] || fail "exit $rc (want $want): $* :: $(cat err.log)"
  if [ -n "$needle" ]; then
    grep -qF -- "$needle" err.log || fail "stderr lacks '$needle': $* :: $(cat err.log)"
  fi
}
no_tmp() {  # no hidden temporary file left in folder $1
  local left
  left=$(find "$1" -maxdepth 1 -name '.*.tmp.*' | head -5)
  [ -z "$left" ] || fail "temporary files left in $1: $left"
}
synth_task() {  # tiny kallax task in ./ds/kallax (2 runs)
  "$bin/artis_synth" --task kallax --runs 2 --size 64x36 --seed 5 -q --out ds \
    > synth.log 2>&1 || fail "artis_synth: $(cat synth.log)"
}
md5() { md5sum "$1" | cut -d' ' -f1; }

case_clip_list_cycle() {
  synth_task
  cp ds/kallax/run00.mp4 a.mp4
  printf 'a.mp4\nself.txt\n' > self.txt
  printf 'a.mp4\ntwo.txt\n' > one.txt
  printf 'one.txt\n' > two.txt
  run 3 "self.txt names itself" "$bin/artis_features" self.txt --method seqslam \
    --out f.h5 --no-progress
  run 3 "names itself" "$bin/artis_features" one.txt --method seqslam --out f.h5 \
    --no-progress
  run 3 "names itself" "$bin/artis_match" self.txt a.mp4 --method seqslam \
    --no-progress
  run 3 "names itself" "$bin/artis_match" two.txt a.mp4 --method seqslam \
    --cache cache --no-progress
  [ ! -e f.h5 ] || fail "f.h5 written"
}

case_out_is_input_features() {
  synth_task
  cp ds/kallax/run00.mp4 v.mp4
  mkdir sub && ln -s ../v.mp4 sub/link.mp4
  printf 'v.mp4\n' > list.txt
  local before
  before=$(md5 v.mp4)
  run 2 "is the input" "$bin/artis_features" v.mp4 --out v.mp4 --no-progress
  run 2 "is the input" "$bin/artis_features" v.mp4 --out ./sub/../v.mp4 --no-progress
  run 2 "is the input" "$bin/artis_features" v.mp4 --out sub/link.mp4 --no-progress
  run 2 "is the input" "$bin/artis_features" sub/link.mp4 --out "$work/v.mp4" --no-progress
  run 2 "is the input" "$bin/artis_features" list.txt --out v.mp4 --no-progress
  run 2 "is the input" "$bin/artis_features" list.txt --out list.txt --no-progress
  [ "$(md5 v.mp4)" = "$before" ] || fail "v.mp4 was changed"
  [ -L sub/link.mp4 ] || fail "the symlink was replaced"
  no_tmp .
}

case_out_is_input_match() {
  synth_task
  local d=ds/kallax before_l before_v
  before_l=$(md5 $d/run00.csv) before_v=$(md5 $d/run00.mp4)
  for flag in --out --matrix --plot; do
    run 2 "is the input" "$bin/artis_match" $d/run00.mp4 $d/run01.mp4 --method seqslam \
      --ref-labels $d/run00.csv --obs-labels $d/run01.csv $flag $d/run00.csv --no-progress
    run 2 "is the input" "$bin/artis_match" $d/run00.mp4 $d/run01.mp4 --method seqslam \
      $flag $d/run00.mp4 --no-progress
  done
  run 2 "is the input" "$bin/artis_match" $d/run00.mp4 $d/run01.mp4 --method seqslam \
    --ref-labels $d/run00.csv --obs-labels $d/run01.csv --out $d/run01.csv --no-progress
  run 2 "is the input" "$bin/artis_match" $d/run00.mp4 $d/run01.mp4 --method seqslam \
    --ref-labels $d/run00.csv --obs-labels $d/run01.csv --out $d/actions.txt --no-progress
  run 2 "name the same file" "$bin/artis_match" $d/run00.mp4 $d/run01.mp4 --method seqslam \
    --out m.csv --plot ./m.csv --no-progress
  [ "$(md5 $d/run00.csv)" = "$before_l" ] || fail "labels changed"
  [ "$(md5 $d/run00.mp4)" = "$before_v" ] || fail "video changed"
}

case_eval_out_paths() {
  synth_task
  run 2 "lies inside the dataset" "$bin/artis_eval" ds --methods seqslam --out ds/results \
    --no-progress
  run 2 "lies inside the dataset" "$bin/artis_eval" ds/kallax --methods seqslam \
    --out ds/kallax/x --no-progress
  run 2 "lies inside the dataset" "$bin/artis_eval" ds --methods seqslam --out ds --no-progress
  [ ! -e ds/results ] && [ ! -e ds/kallax/x ] || fail "output folder created in the dataset"
  touch afile
  run 3 "is a file" "$bin/artis_eval" ds --methods seqslam --out afile/sub --no-progress
  grep -q filesystem_error err.log && fail "raw filesystem_error: $(cat err.log)"
  run 3 "is a file" "$bin/artis_synth" --task kallax --runs 2 --size 64x36 -q --out afile/x
  true
}

case_config_errors() {
  synth_task
  local d=ds/kallax
  printf '{"method": "seqslam", "no-progres": true}\n' > typo.json
  run 2 "typo.json" "$bin/artis_features" $d/run00.mp4 --out f.h5 --config typo.json
  grep -qF "unknown key 'no-progres'" err.log || fail "key not named: $(cat err.log)"
  grep -qF "did you mean 'no-progress'" err.log || fail "no suggestion: $(cat err.log)"
  printf 'method: seqslam\nfhdof.serch.ds: 8\n' > typo.yaml
  run 2 "typo.yaml line 2: unknown key 'fhdof.serch.ds'" "$bin/artis_match" $d/run00.mp4 \
    $d/run01.mp4 --config typo.yaml
  grep -qF "did you mean 'fhdof.search.ds'" err.log || fail "no suggestion: $(cat err.log)"
  printf '{"methods": "seqslam",\n "no-progress": tru}\n' > bad.json
  run 2 "config file bad.json is not valid JSON" "$bin/artis_eval" ds --out res --config bad.json
  grep -q "line 2" err.log || fail "line not named: $(cat err.log)"
  printf 'task: kallax\nthis is not yaml\n' > bad.yaml
  run 2 "bad.yaml line 2" "$bin/artis_synth" --config bad.yaml --out s
  [ ! -e f.h5 ] && [ ! -e res ] && [ ! -e s ] || fail "an output was written"
}

case_bad_option_values() {
  run 2 "--size must be WxH" "$bin/artis_synth" --size 320x180abc --out s -q
  run 2 "--size must be WxH" "$bin/artis_synth" --size 320x --out s -q
  run 2 "--size must be WxH" "$bin/artis_synth" --size x180 --out s -q
  run 2 "fps" "$bin/artis_synth" --fps -5 --out s -q
  run 2 "--fps" "$bin/artis_online" ref.mp4 --ref-labels r.csv --source obs.mp4 --fps -5
  [ ! -e s ] || fail "synth wrote output"
}

case_parse_errors_exit_2() {
  local app
  for app in artis_synth artis_features artis_match artis_eval artis_online; do
    run 2 "" "$bin/$app" --no-such-flag
  done
  run 2 "" "$bin/artis_features"  # required SOURCE missing
  run 2 "" "$bin/artis_match" a.mp4  # OBSERVATION missing
  run 2 "" "$bin/artis" synth --no-such-flag
  run 2 "unknown command 'nosuch'" "$bin/artis" nosuch
  run 2 "" "$bin/artis"
  run 0 "" "$bin/artis_features" --help
}

case_start_frame_past_end() {
  synth_task
  run 2 "select none of the" "$bin/artis_features" ds/kallax/run00.mp4 --method seqslam \
    --start-frame 100000 --out f.h5 --no-progress
  [ ! -e f.h5 ] || fail "a 0-frame feature file was written"
  no_tmp .
}

case_labels_directory() {
  synth_task
  local d=ds/kallax
  mkdir labels.csv
  run 3 "is a directory" "$bin/artis_match" $d/run00.mp4 $d/run01.mp4 --method seqslam \
    --ref-labels labels.csv --obs-labels $d/run01.csv --no-progress
  grep -q "empty label file" err.log && fail "says empty label file: $(cat err.log)"
  true
}

case_short_observation() {
  synth_task
  local d=ds/kallax
  "$bin/artis_features" $d/run01.mp4 --method seqslam --end-frame 6 --out short.h5 \
    --no-progress > /dev/null 2>&1 || fail "short features"
  run 2 "fewer than the sequence window" "$bin/artis_match" $d/run00.mp4 short.h5 \
    --method seqslam --out m.csv --no-progress
  [ ! -e m.csv ] || fail "an empty CSV was written"
}

case_eval_labels_past_end() {
  synth_task
  # Labels 10000 frames past the end of run01 (artis_match rejects these too).
  printf '%s,9990,10000\n' "$(grep -v '^#' ds/kallax/actions.txt | head -1)" >> ds/kallax/run01.csv
  run 3 "is past the last frame" "$bin/artis_eval" ds --methods seqslam --out res --no-progress
}

case_interrupted_features() {
  synth_task
  # A long source: the same clip 40 times.
  for i in $(seq 40); do echo ds/kallax/run00.mp4; done > long.txt
  mkdir out
  # SIGKILL leaves a temporary file (nothing can catch it) ...
  "$bin/artis_features" long.txt --method seqslam --out out/f.h5 --no-progress \
    > /dev/null 2>&1 &
  local pid=$!
  for _ in $(seq 100); do
    [ -n "$(find out -name '.f.h5.tmp.*' -size +1k)" ] && break
    sleep 0.1
  done
  kill -KILL $pid; wait $pid 2> /dev/null
  [ ! -e out/f.h5 ] || fail "SIGKILL: partial file under the target name"
  [ -n "$(find out -name '.f.h5.tmp.*')" ] || fail "SIGKILL: expected a stale temporary"
  # ... SIGTERM and SIGINT remove their own, and the next run sweeps the stale one.
  local sig
  for sig in TERM INT; do
    # (A background job of a non-interactive shell starts with SIGINT ignored,
    # and an ignored signal stays ignored: restore the default, as a terminal
    # would have it.)
    env --default-signal=INT "$bin/artis_features" long.txt --method seqslam --out out/f.h5 --no-progress \
      > /dev/null 2>&1 &
    pid=$!
    for _ in $(seq 100); do
      [ -n "$(find out -name ".f.h5.tmp.$pid.*" -size +1k)" ] && break
      sleep 0.1
    done
    kill -$sig $pid
    wait $pid
    local rc=$?
    [ $rc -ge 128 ] || fail "SIG$sig: exit $rc, want 128 + signal"
    [ ! -e out/f.h5 ] || fail "SIG$sig: partial file under the target name"
    no_tmp out
  done
}

case_interrupted_synth() {
  # artis_synth writes its videos as .NAME.tmp.PID.N.mp4 (FFmpeg needs the
  # extension): SIGTERM removes them; after SIGKILL the next run sweeps them.
  local pid sig
  for sig in KILL TERM; do
    "$bin/artis_synth" --task kallax --runs 3 --size 640x360 -q --out s > /dev/null 2>&1 &
    pid=$!
    for _ in $(seq 200); do
      [ -n "$(find s -name ".run00.mp4.tmp.$pid.*" -size +10k 2> /dev/null)" ] && break
      sleep 0.1
    done
    kill -$sig $pid
    wait $pid
    local rc=$?
    [ $rc -ge 128 ] || fail "SIG$sig: exit $rc, want 128 + signal"
    [ ! -e s/kallax/run00.mp4 ] || fail "SIG$sig: partial video under the target name"
  done
  # The SIGKILL leftover was swept by the second run, whose own was removed.
  no_tmp s/kallax
  "$bin/artis_synth" --task kallax --runs 2 --size 64x36 -q --out s > /dev/null 2>&1 ||
    fail "rerun"
  [ -s s/kallax/run01.mp4 ] || fail "rerun wrote no video"
  no_tmp s/kallax
}

case_"$case_name" || fail "case failed"
echo "ok [$case_name]"
