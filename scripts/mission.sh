#!/usr/bin/env bash
# Sets everything up and runs the main job on the paper's five-span bridge, writing the results
# to out/paper-five-span/. Pass a different bridge file as the first argument to run your own.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release -DBI_BUILD_TESTS=OFF -DBI_BUILD_BENCH=OFF

bridge="${1:-examples/paper-five-span.yaml}"
name=$(basename "$bridge" .yaml)
out="out/$name"
mkdir -p "$out"

build/bin/bridgeinspect validate "$bridge"
build/bin/bridgeinspect surfaces "$bridge"
build/bin/bridgeinspect surfaces "$bridge" --json >"$out/surfaces.json"
echo "mission: surfaces written to $out/surfaces.json"
