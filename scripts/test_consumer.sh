#!/usr/bin/env bash
# Installs ARTiS into build/install and builds examples/consumer, a robot-
# controller-like project that uses find_package(artis), against it; then runs
# it on a video made for the purpose.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${ARTIS_BUILD_DIR:-$ROOT/build}"
PREFIX="$BUILD_DIR/install"
CONSUMER_BUILD="$BUILD_DIR/consumer"
cmake --install "$BUILD_DIR" --prefix "$PREFIX" >/dev/null
rm -rf "$CONSUMER_BUILD"
cmake -S "$ROOT/examples/consumer" -B "$CONSUMER_BUILD" -G Ninja \
  -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$CONSUMER_BUILD" >/dev/null
VIDEO="$CONSUMER_BUILD/consumer_test.avi"
ffmpeg -loglevel error -y -f lavfi -i testsrc=size=160x120:rate=25 -frames:v 20 -c:v mjpeg "$VIDEO"
out="$("$CONSUMER_BUILD/artis_consumer" "$VIDEO")"
echo "$out"
if [[ "$out" != *"frames=20"* ]]; then
  echo "consumer: expected frames=20" >&2
  exit 1
fi
echo "consumer OK"
