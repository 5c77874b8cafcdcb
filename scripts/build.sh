#!/usr/bin/env bash
# Configures and builds one build tree.
#   scripts/build.sh [BUILD_DIR] [extra cmake -D options...]
# Default BUILD_DIR is build/; the CLI lands in BUILD_DIR/bin/bridgeinspect.
# BI_TARGETS="a b" builds only those targets (default: everything the options enable).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:-build}"
shift || true

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Paths relative to the checkout, so a second clone (CI's) reuses the cache; without
  # NOHASHDIR the checkout's directory would still be hashed into every build with debug
  # information (the sanitizer tree's -g1), and a fresh clone would rebuild all of it.
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
  export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
fi

cmake -S . -B "$build_dir" -G Ninja "${launcher[@]}" "$@" >/dev/null
jobs=$(nproc 2>/dev/null || echo 2)
targets=()
if [[ -n "${BI_TARGETS:-}" ]]; then
  read -r -a names <<<"$BI_TARGETS"
  targets=(--target "${names[@]}")
fi
cmake --build "$build_dir" --parallel "$jobs" "${targets[@]}"
