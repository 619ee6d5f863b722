#!/usr/bin/env bash
# Installs the Python package the way a user does (`pip install ./python`,
# scikit-build-core building the C++ core) into a scratch virtual environment
# and checks the installed `import artis` on known answers: the SURF detector
# on a drawn blob, and a sequence matched against itself.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${ARTIS_BUILD_DIR:-$ROOT/build}"
VENV="$BUILD_DIR/pip-venv"
if [[ ! -x "$VENV/bin/python" ]]; then
  /usr/bin/python3 -m venv "$VENV"
fi
# ccache makes the install quick: the wheel is built in a fixed folder beside
# the main build (build-pip, as deep below the checkout as build/), with the
# main build's flags (-Werror, scripts/setup.sh), so that the library's
# compile commands relative to the checkout (CCACHE_BASEDIR) are the main
# build's and its objects come from the cache; only the bindings compile
# (the isolated build environment brings its own pybind11).
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$ROOT}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
PIP_BUILD_DIR="${ARTIS_PIP_BUILD_DIR:-$ROOT/build-pip}"
# The main build's compilers by the same names: ccache hashes the compiler's
# name, and scikit-build-core would otherwise take Python's (sysconfig's
# x86_64-linux-gnu-g++, the same binary under another name).
COMPILER_DEFINES=()
for lang in C CXX; do
  compiler="$(sed -n "s/^CMAKE_${lang}_COMPILER:FILEPATH=//p" "$BUILD_DIR/CMakeCache.txt" 2>/dev/null || true)"
  if [[ -n "$compiler" ]]; then
    COMPILER_DEFINES+=("--config-settings=cmake.define.CMAKE_${lang}_COMPILER=$compiler")
  fi
done
LOG="$BUILD_DIR/pip-install.log"
# First time: with the runtime dependencies; later: rebuild ARTiS only.
if (cd / && "$VENV/bin/python" -c "import artis") 2>/dev/null; then
  PIP_ARGS=(--force-reinstall --no-deps)
else
  PIP_ARGS=()
fi
if ! CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache \
  CMAKE_BUILD_PARALLEL_LEVEL="${ARTIS_JOBS:-$(nproc)}" \
  "$VENV/bin/pip" install -q --disable-pip-version-check "${PIP_ARGS[@]}" \
  --config-settings=build-dir="$PIP_BUILD_DIR" \
  --config-settings=cmake.define.ARTIS_WERROR=ON "${COMPILER_DEFINES[@]}" \
  "$ROOT/python" >"$LOG" 2>&1; then
  cat "$LOG" >&2
  echo "pip install ./python failed (log: $LOG)" >&2
  exit 1
fi
cd "$BUILD_DIR"  # not the source tree: import the installed package
"$VENV/bin/python" - <<'PY'
import numpy as np
import artis

assert "site-packages" in artis.__file__, artis.__file__
# A dark disc on a light background: one blob keypoint at its centre.
img = np.full((200, 200), 220, np.uint8)
yy, xx = np.mgrid[:200, :200]
img[(yy - 100) ** 2 + (xx - 90) ** 2 <= 15 ** 2] = 30
kp = artis.detect_surf(img)
assert kp.shape[1] == 6 and len(kp) >= 1, kp.shape
best = kp[np.argmax(kp[:, 3])]
assert abs(best[0] - 90) < 2 and abs(best[1] - 100) < 2, best
# A sequence against itself matches on the diagonal.
rng = np.random.default_rng(0)
x = np.cumsum(rng.normal(size=(120, 32)), axis=0).astype(np.float32)
m = artis.match(x, x, method="fhdof")["matches"]  # rows: obs, ref, score, ...
hit = m[:, 1] >= 0
assert hit.sum() > 60 and np.all(np.abs(m[hit, 1] - m[hit, 0]) <= 1), m[:12]
print(f"pip install OK: {artis.__file__} (NumPy {np.__version__}, BLAS: {artis.blas_info()})")
PY
