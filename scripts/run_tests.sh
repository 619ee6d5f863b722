#!/usr/bin/env bash
# Every test: formatting, the C++ suite (ctest), the Python suite (pytest), a
# consumer project built against the installed tree, the Python package
# installed with pip, then the C++ suite again under ASan+UBSan (build-asan)
# and the threaded tests under TSan (build-tsan), and a bounded run of every
# fuzz target (scripts/run_sanitizers.sh; docs/TESTING.md). Run after
# scripts/setup.sh. ARTIS_SANITIZERS=0 leaves out the sanitizer and fuzz
# stages (a quick local run); CI runs everything. The sanitizer trees are
# built in the background (nice 10) while the main build's tests run: ctest
# and pytest leave much of the two cores idle, and the sanitizer build is the
# longest single part of a clean run.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
BUILD_DIR="${ARTIS_BUILD_DIR:-$ROOT/build}"
JOBS="${ARTIS_JOBS:-$(nproc)}"
status=0
step() { printf '\n\033[1m==== %s\033[0m (at %d s)\n' "$*" "$SECONDS"; }

step "clang-format check"
if bash scripts/format.sh --check; then echo "format OK"; else status=1; fi

SAN_BUILD_PID=""
SAN_BUILD_LOG="$BUILD_DIR/sanitizer-build.log"
if [[ "${ARTIS_SANITIZERS:-1}" != 0 ]]; then
  step "building the sanitizer trees in the background (log: $SAN_BUILD_LOG)"
  nice -n 10 bash scripts/run_sanitizers.sh build >"$SAN_BUILD_LOG" 2>&1 &
  SAN_BUILD_PID=$!
  # An interrupted or failed run stops the background build (its whole tree:
  # bash, cmake, ninja, the compilers) too.
  kill_tree() {
    local child
    for child in $(pgrep -P "$1" || true); do kill_tree "$child"; done
    kill "$1" 2>/dev/null || true
  }
  trap 'if [[ -n "$SAN_BUILD_PID" ]]; then kill_tree "$SAN_BUILD_PID"; fi' EXIT
fi

step "C++ tests (ctest)"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" || status=1

step "Python tests (pytest)"
"$ROOT/.venv/bin/python" -m pytest -q python/tests || status=1

step "consumer project against the installed tree"
bash scripts/test_consumer.sh || status=1

step "pip install ./python into a scratch venv"
bash scripts/test_pip_install.sh || status=1

if [[ "${ARTIS_SANITIZERS:-1}" != 0 ]]; then
  step "waiting for the sanitizer trees' build"
  if wait "$SAN_BUILD_PID"; then
    grep -a '^\[sanitizers\]' "$SAN_BUILD_LOG" || true
  else
    tail -80 "$SAN_BUILD_LOG"
    echo "sanitizer build failed (log: $SAN_BUILD_LOG)"
    status=1
  fi
  SAN_BUILD_PID=""

  step "C++ tests under ASan+UBSan (build-asan)"
  bash scripts/run_sanitizers.sh asan || status=1

  step "fuzz targets, bounded runs (build-asan)"
  bash scripts/run_sanitizers.sh fuzz || status=1

  step "threaded tests under TSan (build-tsan)"
  bash scripts/run_sanitizers.sh tsan || status=1
fi

if [[ $status -ne 0 ]]; then
  printf '\n\033[31mSOME TESTS FAILED\033[0m\n'
else
  printf '\n\033[32mALL TESTS PASSED\033[0m\n'
fi
exit $status
