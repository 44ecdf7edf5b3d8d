#!/usr/bin/env bash
# tests/fuzz/run.sh FUZZ_BUILD_DIR SECONDS RESULTS_MD — `make fuzz`: builds the
# libFuzzer targets (tests/fuzz/fuzz_build.sh), runs each for SECONDS, one
# after the other, and writes RESULTS_MD: per target the executions, exec/s,
# coverage (libFuzzer's cov: edges and ft: features of its final line), the
# corpus it ended with, and crashes (any finding: crash, leak, UB, timeout).
# What each run found stays in FUZZ_BUILD_DIR/fuzz-bench/corpus for the next one.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
dir="$1"
seconds="$2"
results="$3"
case "$dir" in /*) ;; *) dir="$root/$dir" ;; esac
out="$dir/fuzz-bench"
mkdir -p "$out"
"$root/tests/fuzz/fuzz_build.sh" "$root" "$dir"
started="$(date -u +%Y-%m-%dT%H:%M:%SZ)"
load="$(cut -d' ' -f1-3 /proc/loadavg)"
rows=""
failed=0
for target in fuzz_scenario fuzz_wire fuzz_report; do
  rc=0
  # The CPU the run got (user + system s): on a loaded machine, far less than its seconds.
  exec 3>&2
  TIMEFORMAT='%U %S'
  { time "$root/tests/fuzz/fuzz_run.sh" "$root" "$dir" "$target" "$seconds" "$out" 2>&3; } \
    2>"$out/$target.cpu" || rc=$?
  cpu="$(awk '{printf "%.0f", $1 + $2}' "$out/$target.cpu")"
  log="$out/$target.log"
  final="$(grep -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE|INITED)' "$log" | tail -n 1 || true)"
  stat() { grep -E "^stat::$1:" "$log" | awk '{print $2}' | tail -n 1; }
  field() { sed -nE "s/.* $1: ([^ ]+).*/\1/p" <<<"$final"; }
  crashes=0
  [[ $rc -ne 0 ]] && { crashes=1; failed=1; }
  rows+="| \`$target\` | ${seconds} | $cpu | $(stat number_of_executed_units) | $(stat average_exec_per_sec) |"
  rows+=" $(field cov) | $(field ft) | $(field corp) | $(find "$root/tests/fuzz/corpus/$target" -type f | wc -l) | $crashes |"$'\n'
done
{
  echo "# Fuzzing (\`make fuzz\`)"
  echo
  echo "Written by \`tests/fuzz/run.sh\` ($started; load average before: $load, on"
  echo "a machine shared with other builds: exec/s varies with it, CPU s is what the"
  echo "run got of its wall-clock seconds). Each target ran"
  echo "${seconds} s from its seed corpus (tests/fuzz/corpus/) and what earlier runs of"
  echo "this build directory found. libFuzzer with ASan + UBSan (clang 14): a crash,"
  echo "a leak, an UB report or a 10 s input all count as a crash. cov: edges"
  echo "covered, ft: features (edges with hit counts), corpus: inputs/bytes at the"
  echo "end (docs/fuzzing.md)."
  echo
  echo "| target | seconds | CPU s | execs | exec/s | cov | ft | corpus | seeds | crashes |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  printf '%s' "$rows"
} >"$results"
cat "$results"
exit $failed
