#!/usr/bin/env bash
# bench/scale.sh BUILD_DIR RESULTS_DIR — how many robots one machine holds (`make bench`).
#
# Every DDS figure stands next to a baseline measured in the same run:
#  - the bare loop (shoal-bench-bare): Shoal's processes, topics, partitions, QoS and
#    payload sizes with a null simulator and null agents on WaitSets;
#  - the in-process run of the same scenario (the computation alone).
# Rows: lockstep with one process per robot (7, 28, 98 robots), packed agents (one per
# troop: 98 robots), realtime at 20 Hz, the 216-robot meeting swarm packed, 2 000 robots
# packed at 10 Hz; start-up time, CPU per tick, peak RSS.
# The 98-robot one-process-per-robot row runs with --loss-timeout 30: on two cores its
# first ticks take seconds each, and the 3 s default would declare robots lost.
# Writes RESULTS_DIR/scale.json, scale.md and scale.svg. Nothing asserts on time; a run
# that fails or does not start is reported as such. SHOAL_BENCH_KEEP=1 keeps run folders.
set -euo pipefail

# shellcheck source=bench/dirs.sh
source "$(dirname "${BASH_SOURCE[0]}")/dirs.sh"
for exe in shoal shoal-bench-bare; do
  [[ -x "$BIN/$exe" ]] || { echo "scale: $BIN/$exe is missing: build first" >&2; exit 2; }
done
WORK="$(mktemp -d "${TMPDIR:-/tmp}/shoal-scale.XXXXXX")"
cleanup() {
  # Never `fastdds shm clean`: it cuts live processes of other runs off their peers.
  "$BIN/shoal" shm-clean --quiet || true
  [[ "${SHOAL_BENCH_KEEP:-0}" == 1 ]] && echo "scale: run folders kept in $WORK" || rm -rf "$WORK"
}
trap cleanup EXIT
# Domains above the tests' [1, 200] (tests/support/test_domain.h), one per row, by pid
# so that two benches on one machine do not share one: [201, 215] or [216, 230].
D=$((201 + ($$ % 2) * 15))
cd "$ROOT"

ROWS="$WORK/rows.jsonl"
: >"$ROWS"
load() { cut -d' ' -f1 /proc/loadavg; }

# row NAME KIND ROBOTS PROCS -- COMMAND...: runs COMMAND (timed, with its children's
# peak RSS), then appends what it printed or wrote to rows.jsonl.
bare() {  # [TS=TROOP_SIZE] bare NAME ROBOTS PER_PROCESS [extra args]; troops of 7 by default
  local name=$1 n=$2 k=$3; shift 3
  echo "scale: bare loop $name (load $(load))" >&2
  local l; l=$(load)
  if timeout 600 "$BIN/shoal-bench-bare" --domain "$D" --robots "$n" --troop-size "${TS:-7}" \
    --per-process "$k" "$@" >"$WORK/$name.json" 2>"$WORK/$name.log"; then
    python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); r.update(name=sys.argv[2],kind="bare",load=float(sys.argv[3])); print(json.dumps(r))' \
      "$WORK/$name.json" "$name" "$l" >>"$ROWS"
  else
    echo "{\"name\":\"$name\",\"kind\":\"bare\",\"robots\":$n,\"failed\":true,\"load\":$l}" >>"$ROWS"
  fi
  D=$((D + 1))
}
shoal_run() {  # shoal_run NAME KIND SCENARIO [shoal run args]
  local name=$1 kind=$2 scenario=$3; shift 3
  echo "scale: shoal $name (load $(load))" >&2
  local l; l=$(load)
  local rc=0
  /usr/bin/time -f "%e %U %S %M" -o "$WORK/$name.time" timeout 1200 "$BIN/shoal" run "$scenario" \
    --domain "$D" --out "$WORK/$name" -q "$@" >"$WORK/$name.log" 2>&1 || rc=$?
  python3 - "$WORK/$name" "$name" "$kind" "$l" "$rc" "$WORK/$name.time" >>"$ROWS" <<'PY'
import json, os, sys
run, name, kind, load, rc, timef = sys.argv[1:]
row = {"name": name, "kind": kind, "load": float(load), "exit": int(rc)}
try:
    e, u, s, m = open(timef).read().split()[-4:]
    row.update(wall_s=float(e), cpu_s=float(u) + float(s), peak_rss_kib=int(m))
except (OSError, ValueError):
    pass
try:
    r = json.load(open(os.path.join(run, "report.json")))
    w, s = r["wall_clock"], r["summary"]
    procs = r.get("meta", {}).get("processes", [])
    row.update(robots=s["robots"], ticks=s["ticks"], arrived=s["arrived"],
               collisions=s["collisions"], lost=len(s["lost"]),
               ticks_per_second=w["ticks_per_second"], startup_s=w.get("startup_seconds"),
               held_pct=100.0 * w["held_commands"] / max(1, w["commands_expected"]),
               late_pct=100.0 * w["late_commands"] / max(1, w["commands_expected"]),
               latency_us=w.get("loop_latency_us"), processes=len(procs) + 1)
    if "cpu_s" in row and s["ticks"]:
        row["cpu_s_per_tick"] = row["cpu_s"] / s["ticks"]
except (OSError, ValueError, KeyError):
    row["failed"] = True
print(json.dumps(row))
PY
  D=$((D + 1))
}

# Lockstep, one process per robot, each beside its bare loop and its in-process run.
for n in 7 28; do
  sc=bench/scenarios/lockstep-$n.yaml
  bare "bare-$n" "$n" 1 --ticks 300
  shoal_run "lockstep-$n" lockstep "$sc"
  shoal_run "inproc-$n" in-process "$sc" --in-process
done
# SHOAL_SCALE_QUICK=1: the 7- and 28-robot rows only (a check of the script itself).
if [[ "${SHOAL_SCALE_QUICK:-0}" == 1 ]]; then
  python3 "$ROOT/bench/scale_report.py" "$ROWS" "$OUT" "bench/scale.sh $* (quick)"
  exit 0
fi
# 98 robots: one per process (start-up is the question), packed one agent per troop.
bare "bare-98-k1" 98 1 --ticks 200 --startup-timeout 300
shoal_run "lockstep-98" lockstep bench/scenarios/lanes-98.yaml --ready-timeout 300 \
  --loss-timeout 30
bare "bare-98-k7" 98 7 --ticks 300
shoal_run "packed-98" packed bench/scenarios/lanes-98.yaml --agent-per-troop
shoal_run "inproc-98" in-process bench/scenarios/lanes-98.yaml --in-process
# Realtime at 20 Hz.
bare "bare-rt-28" 28 1 --mode realtime --rate 20 --ticks 400
shoal_run "realtime-28" realtime bench/scenarios/lockstep-28.yaml --mode realtime --rate 20
bare "bare-rt-98-k7" 98 7 --mode realtime --rate 20 --ticks 400
shoal_run "realtime-98-packed" realtime bench/scenarios/lanes-98.yaml --agent-per-troop \
  --mode realtime --rate 20
# Where troops meet: 216 robots in 18 troops of 12, one agent per troop.
shoal_run "packed-meet-216" packed bench/scenarios/meet-216.yaml --agent-per-troop
shoal_run "inproc-meet-216" in-process bench/scenarios/meet-216.yaml --in-process
# 2 000 robots in 40 agents of 50, realtime at 10 Hz.
TS=50 bare "bare-rt-2000-k50" 2000 50 --mode realtime --rate 10 --ticks 300
shoal_run "realtime-2000-packed" realtime bench/scenarios/lanes-2000.yaml --agent-per-troop \
  --mode realtime --rate 10
shoal_run "inproc-2000" in-process bench/scenarios/lanes-2000.yaml --in-process

python3 "$ROOT/bench/scale_report.py" "$ROWS" "$OUT" "bench/scale.sh $*"
echo "scale: wrote $OUT/scale.json, scale.md, scale.svg" >&2
