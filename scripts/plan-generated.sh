#!/usr/bin/env bash
# Plans generated bridges (bridgeinspect generate) and says how many plan, how many have every
# requested face planned, why the others do not, and how long the plans took.
#   bash scripts/plan-generated.sh [FIRST_SEED [LAST_SEED [OUT_DIR]]]     (default 1 100 out/plan-generated)
# Needs a built bridgeinspect: build/bin/bridgeinspect (bash scripts/build.sh), or the one
# BI_CLI names. One line per bridge in OUT_DIR/results.tsv: seed, exit code, wall seconds,
# CPU seconds (user + system), refused surfaces. Runs one plan at a time; the load average
# at the start and the end is printed with the times (wall time on a busy machine is
# mostly waiting: the CPU time is the plan's own).
set -euo pipefail
cd "$(dirname "$0")/.."
first="${1:-1}"
last="${2:-100}"
out="${3:-out/plan-generated}"
cli="${BI_CLI:-build/bin/bridgeinspect}"
[[ -x $cli ]] || { echo "plan-generated: $cli not built (bash scripts/build.sh)" >&2; exit 2; }
mkdir -p "$out"
: >"$out/results.tsv"
load_start=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)
for seed in $(seq "$first" "$last"); do
  bridge="$out/gen-$seed.yaml"
  "$cli" generate --seed "$seed" --out "$bridge" 2>/dev/null
  status=0
  # bash's `times` (run in this shell, not a subshell): the children's user and system CPU so far.
  times >"$out/.times"
  before=$(tail -1 "$out/.times")
  start=$EPOCHREALTIME
  "$cli" plan "$bridge" --json >"$out/plan-$seed.json" 2>"$out/plan-$seed.err" || status=$?
  end=$EPOCHREALTIME
  times >"$out/.times"
  after=$(tail -1 "$out/.times")
  refused=$(grep -o '"refused":\[[^]]*\]' "$out/plan-$seed.json" | grep -o '"surface":"[^"]*"' | cut -d'"' -f4 | tr '\n' ' ' || true)
  seconds=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }')
  cpu=$(awk -v a="$before" -v b="$after" 'function s(t,  m) { m = t; sub(/m.*/, "", m); sub(/^[0-9]+m/, "", t); sub(/s$/, "", t); return m * 60 + t }
        BEGIN { split(a, x, " "); split(b, y, " "); printf "%.3f", s(y[1]) + s(y[2]) - s(x[1]) - s(x[2]) }')
  printf '%s\t%s\t%s\t%s\t%s\n' "$seed" "$status" "$seconds" "$cpu" "$refused" >>"$out/results.tsv"
  printf '\rplan-generated: seed %s of %s-%s' "$seed" "$first" "$last" >&2
done
echo >&2
load_end=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)
counts=$(awk -F'\t' '{ n++; if ($2 == 0) { planned++; if ($5 == "") whole++ } }
                     END { printf "%d bridges: %d planned, %d with every requested face planned", n, planned, whole }' "$out/results.tsv")
stats() {  # column → "median M s, max X s (seed S)"
  sort -t$'\t' -k"$1" -g "$out/results.tsv" | awk -F'\t' -v c="$1" '{ t[NR] = $c; s[NR] = $1 }
    END { m = (NR % 2) ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2;
          printf "median %.3f s, max %.3f s (seed %s)", m, t[NR], s[NR] }'
}
echo "$counts"
echo "plan wall time $(stats 3); CPU time $(stats 4); load average $load_start at the start, $load_end at the end"
echo "refused at planning (exit 2):"
awk -F'\t' '$2 != 0 { print $1 }' "$out/results.tsv" | while read -r seed; do
  echo "  seed $seed: $(head -c 240 "$out/plan-$seed.err")"
done
echo "faces not planned (plan.json refused):"
awk -F'\t' '$2 == 0 && $5 != "" { print $1 }' "$out/results.tsv" | while read -r seed; do
  echo "  seed $seed: $(grep -o '"refused":\[.*\]' "$out/plan-$seed.json" | head -c 300)"
done
