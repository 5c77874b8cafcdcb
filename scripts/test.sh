#!/usr/bin/env bash
# Sets everything up and runs every test: the optimised build, then the same tests under
# AddressSanitizer + UndefinedBehaviorSanitizer, then a short fuzz run of every input reader.
# This is exactly what CI runs (.ci/run). Each test stage fails when it finds no test, and ends
# with how many tests it ran.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)

# run_tests NAME BUILD_DIR [ctest options...]: runs ctest, prints its own summary line and then
# "NAME: P passed, F failed"; fails when a test fails or when there is no test to run.
run_tests() {
  local name="$1" dir="$2"
  shift 2
  local log="$dir/ctest-$name.log" status=0
  ctest --test-dir "$dir" --no-tests=error --output-on-failure --parallel "$jobs" "$@" 2>&1 |
    tee "$log" || status=$?
  local summary total failed
  summary=$(grep -E 'tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -1 || true)
  if [[ -z "$summary" ]]; then
    echo "$name: no tests ran (ctest exit $status)" >&2
    return 1
  fi
  total=$(sed -E 's/.* out of ([0-9]+).*/\1/' <<<"$summary")
  failed=$(sed -E 's/.* ([0-9]+) tests? failed out of.*/\1/' <<<"$summary")
  echo "$name: $((total - failed)) passed, $failed failed"
  if ((status != 0 || failed != 0 || total == 0)); then
    return 1
  fi
}

echo "== build (Release) =="
# build/ is shared with scripts/mission.sh: every option the tests rely on is set here, so a
# tree configured before (by the mission script, or by hand with tests off) still builds and
# runs the whole suite.
bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release \
  -DBI_BUILD_TESTS=ON -DBI_BUILD_BENCH=ON -DBI_SANITIZE=OFF -DBI_FUZZ=OFF
echo "== tests (Release) =="
run_tests release build --timeout 600

echo "== build (ASan + UBSan) =="
# -O1 with line tables only, as the sanitizers recommend: lighter to build than -O2 -g.
bash scripts/build.sh build-asan -DCMAKE_BUILD_TYPE=Sanitize "-DCMAKE_CXX_FLAGS_SANITIZE=-O1 -g1 -DNDEBUG" \
  -DBI_SANITIZE=ON -DBI_BUILD_TESTS=ON -DBI_BUILD_BENCH=OFF -DBI_FUZZ=OFF
echo "== tests (ASan + UBSan) =="
# Long-running suites label themselves `slow` and run only in the optimised build.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  run_tests sanitizers build-asan --timeout 900 -LE slow

echo "== fuzz (short) =="
# Every reader's target for 10 s: enough to replay the seeds and catch a regression quickly;
# scripts/fuzz.sh with its default 60 s (or more) is the real search.
bash scripts/fuzz.sh 10
echo "== all tests passed =="
