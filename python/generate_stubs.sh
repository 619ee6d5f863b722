#!/usr/bin/env bash
# Regenerates python/artis/_artis.pyi (type stubs of the C++ module) with
# pybind11-stubgen from the built module. Run after building; commit the result.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${ARTIS_BUILD_DIR:-$ROOT/build}"
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
PYTHONPATH="$BUILD_DIR/python" "$ROOT/.venv/bin/pybind11-stubgen" artis._artis -o "$OUT" \
  --ignore-all-errors
cp "$OUT/artis/_artis.pyi" "$ROOT/python/artis/_artis.pyi"
echo "wrote python/artis/_artis.pyi"
