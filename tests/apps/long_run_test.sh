#!/usr/bin/env bash
# Long run of artis_features (issue 14, item 4): FRAMES frames of a generated
# stream (a clip list naming one tiny 64x36 synthetic run again and again),
# method seqslam.
#  1. A run killed with SIGKILL midway leaves nothing under the target name
#     (only its hidden temporary file, which nothing can remove at SIGKILL).
#  2. The next, complete run sweeps that stale temporary file, publishes the
#     file (FRAMES rows, read back by h5py when PYTHON is given) and its
#     resident memory (VmRSS, sampled every 0.2 s) stays flat: after the first
#     quarter of the samples it grows by less than MAX_GROWTH_KB, where
#     holding the descriptors would grow it by FRAMES x 8 KB (800 MB at 100k).
# Prints the RSS figures. No timing is checked.
# Usage: long_run_test.sh BIN_DIR WORK_DIR [FRAMES] [PYTHON]
set -u
bin=$1 work=$2 frames=${3:-100000} python=${4:-}
max_growth_kb=${MAX_GROWTH_KB:-16384}
fail() { echo "FAIL [long_run]: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work/out" || fail "cannot make $work"
cd "$work" || fail "cannot cd $work"

"$bin/artis_synth" --task kallax --runs 1 --size 64x36 --seed 9 -q --out ds \
  > synth.log 2>&1 || fail "artis_synth: $(cat synth.log)"
clip=ds/kallax/run00.mp4
# Frames of one clip: extract it once (small) and read the count from the log.
"$bin/artis_features" "$clip" --method seqslam --out one.h5 > one.log 2>&1 ||
  fail "one clip: $(cat one.log)"
per_clip=$(sed -n 's/.*artis_features: \([0-9]*\) frames x.*/\1/p' one.log)
[ -n "$per_clip" ] && [ "$per_clip" -gt 0 ] || fail "frame count: $(cat one.log)"
clips=$(( (frames + per_clip - 1) / per_clip ))
for _ in $(seq "$clips"); do echo "$clip"; done > long.txt
total=$(( clips * per_clip ))
end=$frames  # exactly FRAMES frames: --end-frame cuts the last clip
echo "long run: $clips x $per_clip-frame clip = $total frames, extracting $end"

# 1. SIGKILL midway.
"$bin/artis_features" long.txt --method seqslam --end-frame "$end" --out out/f.h5 \
  --no-progress > kill.log 2>&1 &
pid=$!
for _ in $(seq 600); do
  # A few MB of streamed chunks on disk: well past the start.
  [ -n "$(find out -name ".f.h5.tmp.$pid.*" -size +2M)" ] && break
  kill -0 $pid 2> /dev/null || break
  sleep 0.1
done
kill -KILL $pid 2> /dev/null || fail "the run ended before it could be killed"
wait $pid 2> /dev/null
[ ! -e out/f.h5 ] || fail "SIGKILL left a file under the target name"
[ -n "$(find out -name '.f.h5.tmp.*')" ] || fail "expected the killed run's temporary"

# 2. Complete run with RSS sampling.
"$bin/artis_features" long.txt --method seqslam --end-frame "$end" --out out/f.h5 \
  > full.log 2>&1 &
pid=$!
: > rss.txt
while kill -0 $pid 2> /dev/null; do
  awk '/^VmRSS:/ { print $2 }' /proc/$pid/status >> rss.txt 2> /dev/null
  sleep 0.2
done
wait $pid || fail "full run failed: $(cat full.log)"
[ -s out/f.h5 ] || fail "no output"
left=$(find out -name '.*.tmp.*')
[ -z "$left" ] || fail "stale temporary not swept: $left"
grep -q "artis_features: $end frames x" full.log || fail "frames: $(cat full.log)"
sed -i '/^$/d' rss.txt
n=$(wc -l < rss.txt)
[ "$n" -ge 8 ] || fail "only $n RSS samples (run too short to judge)"
q=$(( n / 4 ))
base=$(sed -n "${q}p" rss.txt)
peak=$(tail -n +"$q" rss.txt | sort -n | tail -1)
first=$(head -1 rss.txt)
growth=$(( peak - base ))
echo "RSS: first sample ${first} kB, at 1/4 of the run ${base} kB, peak after it ${peak} kB" \
     "(growth ${growth} kB over $((end * 3 / 4)) frames; $n samples;" \
     "holding the descriptors would add ~$((end * 3 / 4 * 8)) kB)"
[ "$growth" -lt "$max_growth_kb" ] || fail "RSS grew by $growth kB (limit $max_growth_kb)"

if [ -n "$python" ]; then
  "$python" - out/f.h5 "$end" << 'EOF' || fail "h5py read-back"
import sys
import h5py
with h5py.File(sys.argv[1], "r") as f:
    d = f["features"]
    assert d.shape[0] == int(sys.argv[2]), d.shape
    assert d.maxshape[0] is None, d.maxshape
    assert d.attrs["frame_count"] == d.shape[0]
    assert d.attrs["method"] == "seqslam", d.attrs["method"]
    last = d[-1]
    assert last.shape == (d.shape[1],)
print("h5py: read back", sys.argv[2], "rows")
EOF
fi
echo "ok [long_run]"
