#!/usr/bin/env bash
# bench/faults.sh BUILD_DIR RESULTS_DIR — the fault matrix (`make bench`, `make bench-faults`).
#
# Kill -9 of a follower, of a leader (in formation, and mid-split), of the
# coordinator and of the simulator; SIGSTOP of one agent for 1 s and 5 s; UDP
# packet loss of 5, 20 and 40 % between hosts (network namespaces and an
# nftables drop rule: tests/hosts, shoal-test-lossy-run); tracking delay of 1
# and 4 ticks on one robot and on a whole troop. On paper-head-on and four-way,
# in lockstep and in realtime. Rows and what each should report: bench/faults.py.
# Writes RESULTS_DIR/faults.json and faults.md. Nothing asserts on time; a row
# whose flag this build lacks says "not available in this build". Needs root
# for the packet-loss rows (ip netns, nft). SHOAL_BENCH_KEEP=1 keeps run folders.
set -euo pipefail

# shellcheck source=bench/dirs.sh
source "$(dirname "${BASH_SOURCE[0]}")/dirs.sh"
[[ -x "$BIN/shoal" ]] || { echo "faults: $BIN/shoal is missing: build first" >&2; exit 2; }
WORK="$(mktemp -d "${TMPDIR:-/tmp}/shoal-faults.XXXXXX")"
cleanup() {
  # Never `fastdds shm clean`: it cuts live processes of other runs off their peers.
  local domains=()
  [[ -n "${F0:-}" ]] && domains=(--domain "$F0" --domain $((F0 + 1)))
  "$BIN/shoal" shm-clean --quiet "${domains[@]}" || true
  [[ "${SHOAL_BENCH_KEEP:-0}" == 1 ]] && echo "faults: run folders kept in $WORK" || rm -rf "$WORK"
}
trap cleanup EXIT

# Two domains (two rows at a time) in [201, 230], above the tests' [1, 200]: a
# block of five of bench/run.sh's scheme (D0 = 201 + 5 k), never the block of
# the run.sh that called this (it passes its D0), else one picked by pid.
if [[ -n "${SHOAL_BENCH_D0:-}" ]]; then
  block=$(((SHOAL_BENCH_D0 - 201) / 5 + 3))
else
  block=$(($$ % 6))
fi
F0=$((201 + (block % 6) * 5))
cd "$ROOT"
python3 "$ROOT/bench/faults.py" "$BIN" "$WORK" "$OUT" "$F0" "bench/faults.sh $*"
