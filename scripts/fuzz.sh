#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/), one per reader of user files, with clang,
# AddressSanitizer and UBSan in build-fuzz/, then runs each for SECONDS seconds on seeds made of
# its real examples and the tests' bad-input corpora, with its dictionary:
#   bridge_load_fuzzer       bridge descriptions: examples/*.yaml, tests/bridge/bad/
#   gtsplib_fuzzer           GTSPLIB instances and tours: ../shared/data/gtsplib/, tests/gtsp/bad/
#   lines_scan_fuzzer        the scan JSON of `bridgeinspect lines`: fuzz/corpus/lines/
#   mission_settings_fuzzer  mission files: examples/missions/, fuzz/corpus/mission/
#   scan_log_fuzzer          CARMEN and YDLIDAR logs: the head of each ../shared/data/scans/ log
# Exits non-zero when a target crashes, hangs, leaks or fails to build; the input that did it is
# saved under build-fuzz/artifacts/ (replay it: build-fuzz/bin/TARGET FILE). What a target
# learns stays in build-fuzz/corpus/TARGET/ for the next run.
#   bash scripts/fuzz.sh [SECONDS [TARGET...]]     (default 60 s, every target)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
build_dir=build-fuzz
all_targets=(bridge_load_fuzzer gtsplib_fuzzer lines_scan_fuzzer mission_settings_fuzzer
  scan_log_fuzzer)
targets=("$@")
((${#targets[@]})) || targets=("${all_targets[@]}")

if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found (scripts/setup.sh installs it); skipping the fuzz run" >&2
  exit 0
fi

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # As scripts/build.sh: a second clone reuses the cache (the build has line tables).
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
fi
# The libraries get coverage instrumentation and the sanitizers; the fuzz targets link libFuzzer.
cmake -S . -B "$build_dir" -G Ninja "${launcher[@]}" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all" \
  -DBI_FUZZ=ON -DBI_BUILD_TESTS=OFF -DBI_BUILD_BENCH=OFF -DBI_SANITIZE=OFF >/dev/null
cmake --build "$build_dir" --target "${targets[@]}" --parallel 2

# seed TARGET: fills build-fuzz/seeds/TARGET with that reader's examples and bad inputs.
seed() {
  local dir="$build_dir/seeds/$1" shared=../shared/data
  rm -rf "$dir"
  mkdir -p "$dir"
  case "$1" in
    bridge_load_fuzzer) cp examples/*.yaml tests/bridge/bad/*.yaml "$dir/" ;;
    gtsplib_fuzzer)
      cp tests/gtsp/bad/*.gtsp "$dir/"
      # The library's instances up to the length libFuzzer mutates (-max_len below).
      if [[ -d $shared/gtsplib ]]; then
        find "$shared/gtsplib" -name '*.gtsp' -size -64k -exec cp {} "$dir/" \;
      fi
      ;;
    lines_scan_fuzzer) cp fuzz/corpus/lines/* "$dir/" ;;
    mission_settings_fuzzer) cp examples/missions/*.yaml fuzz/corpus/mission/* "$dir/" ;;
    scan_log_fuzzer)
      # The logs are megabytes: their first lines (header, odometry and laser records) seed.
      local log
      for log in "$shared"/scans/*.log "$shared"/scans/*.dat; do
        [[ -f $log ]] && head -n 12 "$log" >"$dir/$(basename "$log")"
      done
      cp fuzz/corpus/scan_log/* "$dir/"
      ;;
  esac
}

dictionary() {
  case "$1" in
    bridge_load_fuzzer) echo fuzz/bridge.dict ;;
    gtsplib_fuzzer) echo fuzz/gtsplib.dict ;;
    lines_scan_fuzzer) echo fuzz/lines.dict ;;
    mission_settings_fuzzer) echo fuzz/mission.dict ;;
    scan_log_fuzzer) echo fuzz/scan_log.dict ;;
  esac
}

mkdir -p "$build_dir/artifacts"
status=0
for target in "${targets[@]}"; do
  corpus="$build_dir/corpus/$target"
  mkdir -p "$corpus"
  seed "$target"
  echo "fuzz: $target for ${seconds}s"
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$build_dir/bin/$target" "$corpus" "$build_dir/seeds/$target" -dict="$(dictionary "$target")" \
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
