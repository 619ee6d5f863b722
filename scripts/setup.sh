#!/usr/bin/env bash
# ARTiS set-up: installs the Debian packages, creates the Python environment
# .venv, exports the CNN models, configures and builds into build/ (apps in
# build/bin/) and makes `.venv/bin/python -c "import artis"` work.
# Idempotent and quick when everything is already in place.
#
#   bash scripts/setup.sh           # set-up only
#   bash scripts/setup.sh --demo    # set-up, then the main job on the bundled demo data
#   bash scripts/setup.sh --test    # set-up, then every test (format, ctest, pytest, consumer)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
BUILD_DIR="${ARTIS_BUILD_DIR:-$ROOT/build}"
JOBS="${ARTIS_JOBS:-$(nproc)}"
# ccache: paths inside the checkout are hashed relative to it (CCACHE_BASEDIR)
# and the working directory is not hashed for -g builds, so a fresh clone in
# another folder (CI) reuses the objects of earlier builds.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$ROOT}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
log() { printf '\033[1m[setup]\033[0m %s\n' "$*" >&2; }

# ---- 1. Debian packages -----------------------------------------------------
APT_PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git procps lld
  libopencv-dev libeigen3-dev libceres-dev libhdf5-dev libopenblas-dev
  pybind11-dev libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-format ffmpeg
  clang libclang-rt-14-dev libomp-14-dev
  python3 python3-dev python3-venv
  # ROS 1 (Debian's own packages) for the node artis_ros and its test
  # (ros/CMakeLists.txt, tests/ros): roscpp, image_transport, cv_bridge, the
  # message generators (genmsg/gencpp/genpy, no catkin needed), roscore,
  # rospy/rosbag and Debian's python3-opencv for the test's bag.
  libroscpp-dev libimage-transport-dev libcv-bridge-dev libsensor-msgs-dev
  libstd-msgs-dev ros-std-msgs python3-genmsg python3-gencpp python3-genpy
  python3-roslaunch python3-rosmaster rosout python3-rospy python3-rosbag
  python3-sensor-msgs python3-std-msgs python3-opencv python3-numpy
)
missing=()
for p in "${APT_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  log "installing Debian packages: ${missing[*]}"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
else
  log "Debian packages present"
fi

# ---- 2. Python environment ------------------------------------------------------
PY=/usr/bin/python3
VENV="$ROOT/.venv"
if [[ ! -x "$VENV/bin/python" ]]; then
  log "creating $VENV"
  "$PY" -m venv "$VENV"
fi
REQ_HASH="$(cat requirements.txt requirements-dev.txt | sha256sum | cut -c1-16)"
if [[ "$(cat "$VENV/.artis-requirements" 2>/dev/null)" != "$REQ_HASH" ]]; then
  log "installing Python packages (requirements-dev.txt)"
  "$VENV/bin/python" -m pip install -q --disable-pip-version-check -r requirements-dev.txt
  echo "$REQ_HASH" >"$VENV/.artis-requirements"
else
  log "Python packages present"
fi

# ---- 3. CNN models (ONNX, exported from PyTorch; not committed) -------------------
if [[ -f scripts/export_models.py ]]; then
  "$VENV/bin/python" scripts/export_models.py --out "$ROOT/models"
fi
# MediaPipe's palm detector and hand-landmark models (.tflite from the PyPI
# wheel mediapipe==0.10.14, never installed) converted to ONNX; see docs/MODELS.md.
if [[ -f scripts/export_hand_models.py ]]; then
  "$VENV/bin/python" scripts/export_hand_models.py --out "$ROOT/models"
fi

# ---- 4. Configure and build -----------------------------------------------------------
CMAKE_ARGS=(
  -G Ninja
  -DCMAKE_BUILD_TYPE=Release
  -DARTIS_WERROR=ON
  -DPYBIND11_FINDPYTHON=ON
  -DPython_EXECUTABLE="$VENV/bin/python"
)
if command -v ccache >/dev/null; then CMAKE_ARGS+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
if [[ ! -f "$BUILD_DIR/build.ninja" ]]; then
  log "configuring $BUILD_DIR"
  cmake -S "$ROOT" -B "$BUILD_DIR" "${CMAKE_ARGS[@]}"
fi
log "building ($JOBS jobs)"
cmake --build "$BUILD_DIR" -j "$JOBS"

# ---- 5. import artis from the venv -----------------------------------------------------
SITE="$("$VENV/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
echo "$BUILD_DIR/python" >"$SITE/artis-build.pth"
"$VENV/bin/python" -c "import artis; print('[setup] import artis OK, version', artis.__version__)" >&2

case "${1:-}" in
  --demo) exec bash "$ROOT/scripts/demo.sh" ;;
  --test) exec bash "$ROOT/scripts/run_tests.sh" ;;
  "") ;;
  *) echo "usage: $0 [--demo|--test]" >&2; exit 2 ;;
esac
