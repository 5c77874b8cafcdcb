#!/usr/bin/env bash
# Sets everything up and runs the main job: a full simulated inspection mission of the paper's
# five-span bridge — plan, fly in closed loop in the simulator, write the report.
#   scripts/mission.sh [BRIDGE.yaml [extra `bridgeinspect simulate` options...]]
# Outputs go to out/<bridge name>/: report.html (open it in a browser), mission.json,
# trajectory.csv, events.csv, plan.json and plan.svg.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
# build/ is shared with scripts/test.sh. Both configure it with the same options, all set
# explicitly (a value cached by an earlier run, e.g. BI_BUILD_TESTS=OFF, would otherwise
# stay), so neither undoes the other's configuration and nothing is rebuilt for nothing;
# the mission builds only the CLI, so it stays quick on a fresh tree.
BI_TARGETS=bridgeinspect bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release \
  -DBI_BUILD_TESTS=ON -DBI_BUILD_BENCH=ON -DBI_SANITIZE=OFF -DBI_FUZZ=OFF

bridge="${1:-examples/paper-five-span.yaml}"
shift || true
name=$(basename "$bridge" .yaml)
out="out/$name"
mkdir -p "$out"

cli=build/bin/bridgeinspect
$cli validate "$bridge"
$cli plan "$bridge" --json >"$out/plan.json"
$cli plan "$bridge" --svg "$out/plan.svg"
status=0
$cli simulate "$bridge" --out "$out" --seed 1 "$@" || status=$?
echo "mission: report at $out/report.html (summary: $out/mission.json)"
exit "$status"
