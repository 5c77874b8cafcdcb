#!/usr/bin/env bash
# Sets everything up and runs every test: the optimised build, then the same tests under
# AddressSanitizer + UndefinedBehaviorSanitizer, then a short fuzz run of the input loaders.
# This is exactly what CI runs (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)

echo "== build (Release) =="
bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release
echo "== tests (Release) =="
ctest --test-dir build --output-on-failure --parallel "$jobs" --timeout 600

echo "== build (ASan + UBSan) =="
# -O1 with line tables only, as the sanitizers recommend: lighter to build than -O2 -g.
bash scripts/build.sh build-asan -DCMAKE_BUILD_TYPE=Sanitize "-DCMAKE_CXX_FLAGS_SANITIZE=-O1 -g1 -DNDEBUG" -DBI_SANITIZE=ON \
  -DBI_BUILD_BENCH=OFF
echo "== tests (ASan + UBSan) =="
# Long-running suites label themselves `slow` and run only in the optimised build.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure --parallel "$jobs" --timeout 900 -LE slow

if [[ -x scripts/fuzz.sh ]]; then
  echo "== fuzz (short) =="
  bash scripts/fuzz.sh 20
fi
echo "== all tests passed =="
