#!/usr/bin/env bash
# clang-format (Debian 12: version 14) over the project's C++ files.
#   scripts/format.sh          reformat in place
#   scripts/format.sh --check  fail if any file is not formatted
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mapfile -t files < <(git ls-files -- '*.h' '*.cc' '*.h.in' '*.cc.in' | grep -v '\.in$' || true)
if [[ "${1:-}" == "--check" ]]; then
  clang-format --dry-run --Werror "${files[@]}"
else
  clang-format -i "${files[@]}"
fi
