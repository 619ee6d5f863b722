#!/usr/bin/env bash
# --print-config reproduces a run (issue 13): for each app, the printed
# configuration (JSON, and YAML with --print-config=yaml) fed back with
# --config prints byte-identical text again, the YAML and the JSON describe
# the same run, and the flags given are in it.
#   print_config_test.sh BIN_DIR WORK_DIR
set -u
bin=$1 work=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"

check() {  # name, expected key text, app and its arguments
  local name=$1 key=$2
  shift 2
  "$@" --print-config > "$name.json" 2> err.log || fail "$name --print-config: $(cat err.log)"
  grep -q -- "$key" "$name.json" || fail "$name: '$key' not in $(cat "$name.json")"
  "$@" --config "$name.json" --print-config > "$name.again.json" 2> err.log \
    || fail "$name --config: $(cat err.log)"
  cmp -s "$name.json" "$name.again.json" \
    || fail "$name: JSON printed again differs: $(diff "$name.json" "$name.again.json" | head)"
  "$@" --print-config=yaml > "$name.yaml" 2> err.log || fail "$name yaml: $(cat err.log)"
  "$@" --config "$name.yaml" --print-config=yaml > "$name.again.yaml" 2> err.log \
    || fail "$name --config yaml: $(cat err.log)"
  cmp -s "$name.yaml" "$name.again.yaml" \
    || fail "$name: YAML printed again differs: $(diff "$name.yaml" "$name.again.yaml" | head)"
  "$@" --config "$name.yaml" --print-config > "$name.from_yaml.json" 2> err.log \
    || fail "$name yaml -> json: $(cat err.log)"
  cmp -s "$name.json" "$name.from_yaml.json" \
    || fail "$name: the YAML's run differs: $(diff "$name.json" "$name.from_yaml.json" | head)"
}

check match '"fhdof.search.ds": 14' "$bin/artis_match" a.mp4 b.mp4 \
  --fhdof.search.ds 14 --features.hofmbh.bins 3 --video.stride 2 --stack-methods cnn,hofmbh
check features '"video.start_frame": 5' "$bin/artis_features" a.mp4 --out a.h5 \
  --start-frame 5 --features.seqslam.round_gray false --features.cnn.mean 1,2,3
check eval '"eval.coverage.fixed_threshold": 0.25' "$bin/artis_eval" data --out out \
  --fixed-threshold 0.25 --eval.pairs first-as-reference --methods fhdof,seqslam \
  --area-mode segment-pairs
check online '"online.hysteresis_frames": 7' "$bin/artis_online" ref.mp4 --ref-labels ref.csv --source obs.mp4 \
  --online.hysteresis_frames 7 --track.emission.beta 0.75
grep -q '^eval.methods: fhdof,seqslam$' eval.yaml || fail "eval.yaml: $(grep methods eval.yaml)"
echo "--print-config reproduces the run for every app (JSON and YAML)"
