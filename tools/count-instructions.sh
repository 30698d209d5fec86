#!/usr/bin/env bash
# Instructions per evaluation of the fast RHS, the full Jacobian and the reference RHS, counted by
# callgrind (exact, and independent of the machine's load; for machines whose kernel gives no
# hardware instruction counter, where f15_bench's summary says "unavailable").
#
#   bash tools/count-instructions.sh [path/to/f15_bench] [--parts]
#
# Runs f15_bench's dedicated benchmarks (instructions/fast_rhs, instructions/jacobian,
# instructions/reference_rhs) under callgrind, collecting only the functions count_fast_rhs,
# count_jacobian and count_reference_rhs (a fixed number of evaluations over the benchmark's
# states, after one pass not collected), and prints the collected instructions divided by the
# evaluations. With --parts it also prints the fast forms' instructions per evaluation by function
# (callgrind's exclusive cost: the right-hand side's own code, the alpha polynomial batch, the
# sines and cosines, ...). Callgrind emulates no AVX-512: the batch runs in AVX under it.
set -euo pipefail
cd "$(dirname "$0")/.."
bench=build/checks/bench/f15_bench
parts=0
for a in "$@"; do
  case "$a" in
    --parts) parts=1 ;;
    *) bench="$a" ;;
  esac
done
[ -x "$bench" ] || { echo "count-instructions: $bench not found (build it: cmake --build build --target f15_bench)" >&2; exit 1; }
command -v valgrind >/dev/null || { echo "count-instructions: valgrind not found (apt-get install valgrind)" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-14s %14s %12s   %s\n' form evaluations instr/eval "callgrind collected"
for form in fast_rhs jacobian reference_rhs; do
  out="$work/callgrind.$form"
  valgrind --tool=callgrind --callgrind-out-file="$out" --collect-atstart=no --toggle-collect="count_$form" \
    "$bench" --benchmark_filter="^instructions/$form/" --benchmark_out="$work/$form.json" --benchmark_out_format=json \
    >"$work/$form.log" 2>&1 ||
    { cat "$work/$form.log" >&2; exit 1; }
  evals=$(sed -n 's/.*"evaluations": \([0-9.e+]*\).*/\1/p' "$work/$form.json" | head -1)
  ir=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$out" | head -1)
  [ -n "$ir" ] || ir=$(sed -n 's/^totals: *\([0-9]*\).*/\1/p' "$out" | head -1)
  awk -v f="$form" -v n="$evals" -v ir="$ir" 'BEGIN { printf "%-14s %14d %12.1f   %d Ir\n", f, n, ir / n, ir }'
  if [ "$parts" = 1 ] && [ "$form" != reference_rhs ]; then
    # Exclusive cost per function (summed over the source files it was inlined from), per
    # evaluation, the largest first; functions under 1 % left off.
    callgrind_annotate --auto=no --threshold=100 "$out" 2>/dev/null |
      awk -v n="$evals" -v total="$ir" '
        /^ *[0-9,]+ +(\([^)]*\) +)?[^ ]+:/ {
          c = $1; gsub(",", "", c)
          name = $0; sub(/^ *[0-9,]+ +(\([^)]*\) +)?/, "", name)
          sub(/ \[[^]]*\]$/, "", name); sub(/^[^ :]*:/, "", name)
          gsub(/\(anonymous namespace\)::/, "", name); sub(/\(.*$/, "", name); sub(/^f15::model::/, "", name)
          cost[name] += c
        }
        END {
          for (f in cost) if (cost[f] >= total / 100) printf "    %8.1f  %5.1f %%  %s\n", cost[f] / n, 100 * cost[f] / total, f
        }' | sort -rn
  fi
done
