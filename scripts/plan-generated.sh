#!/usr/bin/env bash
# Plans generated bridges (bridgeinspect generate) and says how many plan, how many have every
# requested face planned, why the others do not, and how long the plans took.
#   bash scripts/plan-generated.sh [FIRST_SEED [LAST_SEED [OUT_DIR]]]     (default 1 100 out/plan-generated)
# Needs a built build/bin/bridgeinspect (bash scripts/build.sh). One line per bridge in
# OUT_DIR/results.tsv: seed, exit code, wall seconds, refused surfaces.
set -euo pipefail
cd "$(dirname "$0")/.."
first="${1:-1}"
last="${2:-100}"
out="${3:-out/plan-generated}"
cli=build/bin/bridgeinspect
[[ -x $cli ]] || { echo "plan-generated: $cli not built (bash scripts/build.sh)" >&2; exit 2; }
mkdir -p "$out"
: >"$out/results.tsv"
for seed in $(seq "$first" "$last"); do
  bridge="$out/gen-$seed.yaml"
  "$cli" generate --seed "$seed" --out "$bridge" 2>/dev/null
  start=$EPOCHREALTIME
  status=0
  "$cli" plan "$bridge" --json >"$out/plan-$seed.json" 2>"$out/plan-$seed.err" || status=$?
  end=$EPOCHREALTIME
  refused=$(grep -o '"refused":\[[^]]*\]' "$out/plan-$seed.json" | grep -o '"surface":"[^"]*"' | cut -d'"' -f4 | tr '\n' ' ' || true)
  seconds=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }')
  printf '%s\t%s\t%s\t%s\n' "$seed" "$status" "$seconds" "$refused" >>"$out/results.tsv"
  printf '\rplan-generated: seed %s of %s-%s' "$seed" "$first" "$last" >&2
done
echo >&2
counts=$(awk -F'\t' '{ n++; if ($2 == 0) { planned++; if ($4 == "") whole++ } }
                     END { printf "%d bridges: %d planned, %d with every requested face planned", n, planned, whole }' "$out/results.tsv")
times=$(cut -f3 "$out/results.tsv" | sort -g)
median=$(echo "$times" | awk '{ t[NR] = $1 } END { print (NR % 2) ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2 }')
echo "$counts; plan wall time median ${median} s, max $(echo "$times" | tail -1) s"
echo "refused at planning (exit 2):"
awk -F'\t' '$2 != 0 { print $1 }' "$out/results.tsv" | while read -r seed; do
  echo "  seed $seed: $(head -c 240 "$out/plan-$seed.err")"
done
