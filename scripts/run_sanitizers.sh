#!/usr/bin/env bash
# Sanitizer and fuzzing stages of scripts/run_tests.sh (see docs/TESTING.md).
#
#   bash scripts/run_sanitizers.sh asan   # build-asan: clang, ASan+UBSan, C++ tests
#   bash scripts/run_sanitizers.sh fuzz   # libFuzzer targets of build-asan, bounded runs
#   bash scripts/run_sanitizers.sh tsan   # build-tsan: GCC, TSan, the threaded tests
#   bash scripts/run_sanitizers.sh build  # configure and build both trees, run nothing
#
# scripts/run_tests.sh starts `build` in the background (at nice 10) while the
# main build's tests run, most of which leave a core idle; asan / fuzz / tsan
# then find their trees built (ninja has nothing left to do).
#
# Each tree is a build directory of its own beside build/ (ARTIS_ASAN_DIR,
# ARTIS_TSAN_DIR override), configured on first use, built with ccache, with
# only the libraries, apps and test binaries (no Python module, no
# benchmarks). The real-data cases (../shared) run in the main build only:
# ARTIS_NO_SHARED=1 makes them skip here.
# Environment: ARTIS_JOBS (build jobs), ARTIS_FUZZ_SECONDS (per target, 30).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
JOBS="${ARTIS_JOBS:-$(nproc)}"
ASAN_DIR="${ARTIS_ASAN_DIR:-$ROOT/build-asan}"
TSAN_DIR="${ARTIS_TSAN_DIR:-$ROOT/build-tsan}"
FUZZ_SECONDS="${ARTIS_FUZZ_SECONDS:-30}"
SUPP="$ROOT/tests/sanitizers"
LAUNCHER=()
if command -v ccache >/dev/null; then
  LAUNCHER=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
COMMON=(
  -G Ninja -DARTIS_BUILD_PYTHON=OFF -DARTIS_BUILD_BENCHMARKS=OFF -DARTIS_INSTALL=OFF -DARTIS_BUILD_ROS=OFF
  "${LAUNCHER[@]}"
)
SYMBOLIZER="$(command -v llvm-symbolizer || ls /usr/lib/llvm-*/bin/llvm-symbolizer 2>/dev/null | tail -1 || true)"

# Options shared by the ASan/UBSan runs (tests and fuzzers): stop at the first
# report with a non-zero exit, leaks included.
export ASAN_OPTIONS="halt_on_error=1:suppressions=$SUPP/asan.supp:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$SUPP/ubsan.supp"
export LSAN_OPTIONS="suppressions=$SUPP/lsan.supp:print_suppressions=0"
if [[ -n "$SYMBOLIZER" ]]; then export ASAN_SYMBOLIZER_PATH="$SYMBOLIZER"; fi

step() { printf '\n\033[1m---- %s\033[0m\n' "$*"; }
timed() {  # timed LABEL CMD...: runs CMD, prints its wall time
  local t0=$SECONDS rc=0
  "${@:2}" || rc=$?
  printf '[sanitizers] %s: %d s\n' "$1" $((SECONDS - t0))
  return $rc
}

asan_configure() {
  if [[ ! -f "$ASAN_DIR/build.ninja" ]]; then
    step "configure $ASAN_DIR (clang, ASan+UBSan, libFuzzer targets)"
    # -O1 -g1: the usual sanitizer setting (readable stacks, a fraction of -O2's
    # compile time). Warnings are not errors here: -Werror is the main build's.
    CC=clang CXX=clang++ cmake -S "$ROOT" -B "$ASAN_DIR" "${COMMON[@]}" \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
      -DARTIS_ASAN=ON -DARTIS_FUZZ=ON -DARTIS_BUILD_APPS=ON -DARTIS_WERROR=OFF
  fi
}

asan_build() {
  asan_configure
  step "build $ASAN_DIR"
  timed "asan build" cmake --build "$ASAN_DIR" -j "$JOBS"
}

run_asan() {
  asan_build
  step "C++ tests under ASan+UBSan"
  # OpenMP / OpenBLAS pools: 2 threads keep the threaded paths while bounding
  # the memory of the shadow stacks.
  # The FHDOF cases of the demo known-answer tests extract SURF features of
  # two whole videos at the paper's 960x540 (2-3 min each in Release); they
  # run in the main build only. Their SeqSLAM cases run here. The
  # rendered-video tracker known answers (tracking/synth_video: 50 s each in
  # Release, 3 min each here, a third of this stage; their code is the
  # renderer, FHDOF and the tracker, which the other cases here cover) run in the main build only too.
  ARTIS_NO_SHARED=1 OMP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=2 \
    timed "asan ctest" ctest --test-dir "$ASAN_DIR" --output-on-failure -j "$JOBS" \
    --timeout 900 -E "${ARTIS_ASAN_EXCLUDE:-demo_known_answer\..*/fhdof|^tracking/synth_video\.}"
}

run_fuzz() {
  asan_configure
  # feature_file is left out of the timed runs by default (ARTIS_FUZZ_TARGETS
  # adds it back): its bounded runs find bugs inside Debian's libhdf5 1.10
  # itself on damaged files within seconds (an over-read in H5Aexists, huge
  # mallocs, and with -seed=1 an input on which libhdf5 spins past the 20 s
  # timeout), which ARTiS cannot fix and which would make CI fail at random.
  # Its committed corpus, reproducers included, is still replayed under ASan
  # by ctest (fuzz/feature_file_corpus). ARTiS's own checks of feature files
  # are fuzzed by feature_file_structured instead: it writes valid HDF5 files
  # with the HDF5 C API from the fuzz bytes, so libhdf5 never parses damage.
  # -seed=1: the same inputs on every CI run.
  local targets
  read -r -a targets <<<"${ARTIS_FUZZ_TARGETS:-labels clip_list config matcher_options_json feature_file_structured}"
  local names=()
  for t in "${targets[@]}"; do names+=("fuzz_$t"); done
  step "build the fuzz targets"
  timed "fuzz build" cmake --build "$ASAN_DIR" -j "$JOBS" --target "${names[@]}"
  local work="$ASAN_DIR/fuzz-work" status=0
  mkdir -p "$work"
  # Each target is one single-threaded process: JOBS of them run at a time
  # (the same inputs as one after another: each has its own seed, corpus and
  # time budget), and each one's result is reported in the targets' order.
  fuzz_one() {  # fuzz_one TARGET: one bounded run, its log in $work/TARGET.log
    local t=$1
    # corpus/<t> (committed seeds) is read; new inputs go to the scratch
    # corpus $work/<t>; a crash, leak, timeout or out-of-memory writes
    # $work/<t>-crash-* (etc.) and exits non-zero.
    mkdir -p "$work/$t"
    # libhdf5 mallocs sizes read from damaged files (see feature_file_fuzz.cc):
    # no per-malloc limit there, the RSS limit stays.
    local malloc_limit=2048
    if [[ $t == feature_file ]]; then malloc_limit=1048576; fi
    timed "fuzz $t" with_log "$work/$t.log" "$ASAN_DIR/tests/fuzz/fuzz_$t" "$work/$t" "$ROOT/tests/fuzz/corpus/$t" \
      -max_total_time="$FUZZ_SECONDS" -seed="${ARTIS_FUZZ_SEED:-1}" -timeout=20 -rss_limit_mb=2560 -malloc_limit_mb=$malloc_limit \
      -max_len=16384 -print_final_stats=1 -artifact_prefix="$work/$t-"
  }
  with_log() { "${@:2}" >"$1" 2>&1; }  # with_log LOG CMD...: CMD's output into LOG
  local i j
  for ((i = 0; i < ${#targets[@]}; i += JOBS)); do
    local batch=("${targets[@]:i:JOBS}") pids=()
    step "fuzz ${batch[*]} for ${FUZZ_SECONDS} s each"
    for t in "${batch[@]}"; do
      fuzz_one "$t" >"$work/$t.time" &
      pids+=($!)
    done
    for j in "${!batch[@]}"; do
      t=${batch[$j]}
      if ! wait "${pids[$j]}"; then
        cat "$work/$t.time"
        tail -60 "$work/$t.log"
        echo "FUZZ FAILURE in $t: reproduce with $ASAN_DIR/tests/fuzz/fuzz_$t $work/$t-*"
        status=1
      else
        cat "$work/$t.time"
        grep -E '^(stat::number_of_executed_units|stat::new_units_added|Done )' "$work/$t.log" || true
      fi
    done
  done
  return $status
}

run_tsan() {
  # Only the modules whose code runs on several threads are instrumented
  # (util: progress/atomic files, io: decode thread, features: pipeline and
  # FHDOF stage threads, online: Push()/Latest()), plus the threaded tests;
  # the other modules compile exactly as in the main build (ccache hits).
  local instrumented="artis_util;artis_io;artis_features;artis_online"
  local tests=(test_online_online_recognizer test_features_extractor test_util_atomic_file)
  for t in "${tests[@]}"; do instrumented+=";$t"; done
  if [[ ! -f "$TSAN_DIR/build.ninja" ]]; then
    step "configure $TSAN_DIR (GCC, ThreadSanitizer)"
    cmake -S "$ROOT" -B "$TSAN_DIR" "${COMMON[@]}" -DCMAKE_BUILD_TYPE=Release \
      -DARTIS_TSAN=ON -DARTIS_BUILD_APPS=OFF -DARTIS_WERROR=ON \
      -DARTIS_SANITIZE_TARGETS="$instrumented"
  fi
  step "build $TSAN_DIR (${tests[*]})"
  timed "tsan build" cmake --build "$TSAN_DIR" -j "$JOBS" --target "${tests[@]}"
  if [[ "${1:-}" == build-only ]]; then return 0; fi
  step "threaded tests under TSan"
  # second_deadlock_stack: both stacks of a lock-order report. The
  # suppressions (tests/sanitizers/tsan.supp) cover the uninstrumented
  # OpenMP / OpenBLAS / TBB runtimes only; see the comments there.
  # history_size=7: TSan keeps enough of each thread's history to restore
  # the earlier access's stack; with the default (2) an OpenMP worker's read
  # comes back as "[failed to restore the stack]", the libgomp line of
  # tsan.supp cannot match it, and the race that libgomp's own barrier rules
  # out is reported (online_recognizer HalfFloatReferenceAgrees, 3 of 3 runs).
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:history_size=7:suppressions=$SUPP/tsan.supp" \
    ARTIS_NO_SHARED=1 OMP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=2 ARTIS_CV_THREADS=1 \
    timed "tsan ctest" ctest --test-dir "$TSAN_DIR" --output-on-failure -j "$JOBS" \
    --timeout 900 -R '^(online/online_recognizer|features/extractor|util/atomic_file)\.' \
    -E 'VideoReferenceAgainstItself'
  # (VideoReferenceAgainstItself: FHDOF of 526 frames at 960x540 on one
  # thread, > 8 min under TSan; its threads are those of FromReference-
  # VideoEqualsItsFeatureFile and the extractor tests, which run.)
}

case "${1:-}" in
  asan) run_asan ;;
  fuzz) run_fuzz ;;
  tsan) run_tsan ;;
  build) asan_build && run_tsan build-only ;;
  *) echo "usage: $0 asan|fuzz|tsan|build" >&2; exit 2 ;;
esac
