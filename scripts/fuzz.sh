#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang, AddressSanitizer and UBSan in build-fuzz/,
# then runs each for SECONDS seconds on a seed corpus made of examples/ and the bad-input corpus
# tests/bridge/bad/. Exits non-zero when a target crashes, hangs or leaks; the input that did
# it is saved under build-fuzz/artifacts/.
#   bash scripts/fuzz.sh [SECONDS]     (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build_dir=build-fuzz

if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found (scripts/setup.sh installs it); skipping the fuzz run" >&2
  exit 0
fi

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# The libraries get coverage instrumentation and the sanitizers; the fuzz targets link libFuzzer.
cmake -S . -B "$build_dir" -G Ninja "${launcher[@]}" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all" \
  -DBI_FUZZ=ON -DBI_BUILD_TESTS=OFF -DBI_BUILD_BENCH=OFF >/dev/null
targets=(bridge_load_fuzzer)
cmake --build "$build_dir" --target "${targets[@]}" --parallel 2

mkdir -p "$build_dir/artifacts"
status=0
for target in "${targets[@]}"; do
  corpus="$build_dir/corpus/$target"
  seeds="$build_dir/seeds/$target"
  mkdir -p "$corpus" "$seeds"
  cp examples/*.yaml tests/bridge/bad/*.yaml "$seeds/"
  echo "fuzz: $target for ${seconds}s"
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$build_dir/bin/$target" "$corpus" "$seeds" -dict=fuzz/bridge.dict \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$build_dir/artifacts/$target-" \
      >"$build_dir/$target.log" 2>&1; then
    echo "fuzz: $target FAILED; see $build_dir/$target.log and $build_dir/artifacts/" >&2
    tail -40 "$build_dir/$target.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build_dir/$target.log" || true
    echo "fuzz: $target ok"
  fi
done
exit $status
