#!/usr/bin/env bash
# tests/fuzz/fuzz_run.sh SOURCE_DIR FUZZ_BUILD_DIR TARGET SECONDS [OUT_DIR]
# Runs one libFuzzer target for SECONDS from its seed corpus
# (tests/fuzz/corpus/TARGET, never written to: what the run finds goes to a
# scratch corpus). Exits non-zero on any crash, leak, UB report or timeout;
# the input that caused it is kept in OUT_DIR/artifacts (printed). With
# OUT_DIR (tests/fuzz/run.sh), the run's log is OUT_DIR/TARGET.log and what
# it found is kept in OUT_DIR/corpus/TARGET for the next run to start from.
set -euo pipefail
src="$1"
dir="$2"
target="$3"
seconds="$4"
out="${5:-}"
seeds="$src/tests/fuzz/corpus/$target"
exe="$dir/bin/$target"
[[ -x "$exe" ]] || { echo "fuzz_run: $exe is missing: run tests/fuzz/fuzz_build.sh" >&2; exit 2; }
[[ -d "$seeds" ]] || { echo "fuzz_run: no seed corpus $seeds" >&2; exit 2; }
if [[ -n "$out" ]]; then
  scratch="$out/corpus/$target"
  mkdir -p "$scratch"
else
  out="$dir/fuzz-smoke"
  scratch="$(mktemp -d "${TMPDIR:-/tmp}/shoal-fuzz-$target.XXXXXX")"
  trap 'rm -rf "$scratch"' EXIT
fi
mkdir -p "$out/artifacts"
log="$out/$target.log"
# One worker; -timeout: an input that takes 10 s is a hang, a finding too;
# detect_leaks: LeakSanitizer after every input that grew nothing (libFuzzer's default).
rc=0
"$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$out/artifacts/$target-" "$scratch" "$seeds" >"$log" 2>&1 || rc=$?
grep -E '^(#[0-9]+.*DONE|Done [0-9]+ runs|stat::)' "$log" || true
echo "fuzz_run: $target: $(find "$scratch" -type f | wc -l) inputs in the run's corpus," \
  "$(find "$seeds" -type f | wc -l) seeds"
if [[ $rc -ne 0 ]]; then
  echo "fuzz_run: $target FAILED (exit $rc); its log: $log" >&2
  grep -E 'ERROR|SUMMARY|runtime error|artifact_prefix|Test unit written' "$log" >&2 || true
  tail -n 30 "$log" >&2
fi
exit $rc
