#!/usr/bin/env bash
# Installs ARTiS, copies the installed tree elsewhere (so nothing in it can
# point back at the source or build trees), builds examples/consumer — a
# C++-only robot-controller-like project using find_package(artis) — against
# the copy, and runs it from a scratch folder with HOME there and
# ARTIS_MODEL_DIR unset: it reads a video and runs TPDF, whose default model
# must come from the copied tree's share/artis/models.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${ARTIS_BUILD_DIR:-$ROOT/build}"
PREFIX="$BUILD_DIR/install"
SCRATCH="$(mktemp -d)"
trap 'rm -rf "$SCRATCH"' EXIT
rm -rf "$PREFIX"
cmake --install "$BUILD_DIR" --prefix "$PREFIX" >/dev/null
MOVED="$SCRATCH/prefix"
cp -a "$PREFIX" "$MOVED"
CONSUMER_BUILD="$SCRATCH/consumer-build"
cmake -S "$ROOT/examples/consumer" -B "$CONSUMER_BUILD" -G Ninja \
  -DCMAKE_PREFIX_PATH="$MOVED" -DCMAKE_BUILD_TYPE=Release >"$SCRATCH/configure.log" 2>&1 || {
  cat "$SCRATCH/configure.log" >&2
  exit 1
}
cmake --build "$CONSUMER_BUILD" >"$SCRATCH/build.log" 2>&1 || {
  cat "$SCRATCH/build.log" >&2
  exit 1
}
VIDEO="$SCRATCH/consumer_test.avi"
ffmpeg -loglevel error -y -f lavfi -i testsrc=size=160x120:rate=25 -frames:v 20 -c:v mjpeg "$VIDEO"
RUN="$SCRATCH/run"
mkdir -p "$RUN/home"
out="$(cd "$RUN" && env -u ARTIS_MODEL_DIR HOME="$RUN/home" "$CONSUMER_BUILD/artis_consumer" "$VIDEO" --tpdf)"
echo "$out"
fail() {
  echo "consumer: $*" >&2
  exit 1
}
[[ "$out" == *"frames=20"* ]] || fail "expected frames=20"
[[ "$out" == *"model=$MOVED/share/artis/models/efficientnet_lite0.onnx"* ]] ||
  fail "the default model did not come from the copied tree ($MOVED/share/artis/models)"
[[ "$out" =~ tpdf:\ matched=([0-9]+)\ of\ 20 ]] || fail "no TPDF result"
# A test pattern is a poor task (TPDF's threshold rejects most windows); what
# counts here is that the CNN ran from the copied tree and matched at all.
((BASH_REMATCH[1] >= 1)) || fail "TPDF matched none of the 20 frames"
echo "consumer OK"
