#!/usr/bin/env bash
# bench/run.sh BUILD_DIR RESULTS_DIR — Shoal's foundation benchmarks (`make bench`).
#
#  (a) realtime control loop latency of scenarios/one-troop.yaml at 20 Hz, beside a
#      raw Fast DDS ping-pong of the same payload and QoS (shoal-bench-pingpong);
#  (b) lockstep ticks per second for 7, 14 and 28 robots, one agent process each
#      (bench/scenarios/lockstep-N.yaml);
#  (c) World::step time for 100, 1000 and 10000 robots (shoal-bench-world);
#  (d) the two-troop sweep (shoal sweep), (e) lost leaders (bench/loss.sh, loss.md) and lost
#      robots of two troops (loss-two-troops.md),
#  (f) scale (bench/scale.sh), (g) the fault matrix (bench/faults.sh, faults.md),
#  (h) the cost of DDS-Security (bench/security.sh, security.md).
#
# Writes RESULTS_DIR/foundation.json and RESULTS_DIR/foundation.md. Every DDS run
# gets its own domain id, derived from this script's pid. Nothing here asserts on
# time; the script fails only when a run fails (exit code, missing report).
# Environment: SHOAL_BENCH_SAMPLES (ping-pong round trips per pacing, default 400),
# SHOAL_BENCH_KEEP=1 keeps the run folders (printed at the end).
set -euo pipefail

# shellcheck source=bench/dirs.sh
source "$(dirname "${BASH_SOURCE[0]}")/dirs.sh"
SAMPLES="${SHOAL_BENCH_SAMPLES:-400}"
RATE=20
COMMAND="bench/run.sh $*"
VIA_MAKE="${MAKELEVEL:+1}"

for exe in shoal shoal-bench-pingpong shoal-bench-world; do
  [[ -x "$BIN/$exe" ]] || { echo "bench: $BIN/$exe is missing: build first" >&2; exit 2; }
done

WORK="$(mktemp -d "${TMPDIR:-/tmp}/shoal-bench.XXXXXX")"
cleanup() {
  # Never `fastdds shm clean`: it cuts live processes of other runs off their peers.
  local domains=()
  [[ -n "${D0:-}" ]] && for d in $(seq "$D0" $((D0 + 4))); do domains+=(--domain "$d"); done
  "$BIN/shoal" shm-clean --quiet "${domains[@]}" || true
  if [[ "${SHOAL_BENCH_KEEP:-0}" == 1 ]]; then
    echo "bench: run folders kept in $WORK"
  else
    rm -rf "$WORK"
  fi
}
trap cleanup EXIT

# Five consecutive domain ids of this run's own, in [201, 230]: above the tests'
# [1, 200] (tests/support/test_domain.h), so a bench beside `make test` hears nothing.
D0=$((201 + ($$ % 6) * 5))
STARTED="$(date -u +%Y-%m-%dT%H:%M:%SZ)"
LOAD_START="$(cut -d' ' -f1-3 /proc/loadavg)"
cd "$ROOT"

declare -A RC
LOADS=""
# Logs the step and the 1-minute load average before it (the machine is shared).
step() {
  echo "bench: $*" >&2
  LOADS+="$(cut -d' ' -f1 /proc/loadavg) "
}

# (a) The baseline first, then the loop, back to back so both see the same machine.
step "ping-pong, domain $D0 ($SAMPLES round trips at $RATE Hz, then back to back)"
RC[pingpong]=0
timeout 300 "$BIN/shoal-bench-pingpong" --domain "$D0" --samples "$SAMPLES" --rate "$RATE" \
  >"$WORK/pingpong.json" 2>"$WORK/pingpong.log" || RC[pingpong]=$?

step "realtime control loop, one-troop at $RATE Hz, domain $((D0 + 1))"
RC[realtime]=0
timeout 300 "$BIN/shoal" run scenarios/one-troop.yaml --mode realtime --rate "$RATE" \
  --domain "$((D0 + 1))" --out "$WORK/realtime" -q || RC[realtime]=$?

# (b) Lockstep throughput.
d=$((D0 + 2))
for n in 7 14 28; do
  step "lockstep, $n robots, domain $d"
  RC[lockstep_$n]=0
  timeout 300 "$BIN/shoal" run "bench/scenarios/lockstep-$n.yaml" --domain "$d" \
    --out "$WORK/lockstep-$n" -q || RC[lockstep_$n]=$?
  d=$((d + 1))
done

# (c) World::step, in-process.
step "World::step (Google Benchmark)"
RC[world]=0
timeout 300 "$BIN/shoal-bench-world" --benchmark_format=json --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true >"$WORK/world.json" 2>"$WORK/world.log" ||
  RC[world]=$?

LOAD_END="$(cut -d' ' -f1-3 /proc/loadavg)"
# 1-minute load average before each step, in order: ping-pong, realtime, lockstep 7/14/28, world.
LOAD_STEPS="$LOADS"
rcs=""
for k in "${!RC[@]}"; do rcs+="$k=${RC[$k]} "; done

step "assembling $OUT/foundation.{json,md}"
BENCH_RCS="$rcs" BENCH_ROOT="$ROOT" BENCH_RATE="$RATE" BENCH_D0="$D0" BENCH_COMMAND="$COMMAND" \
  BENCH_VIA_MAKE="${VIA_MAKE:-0}" \
  BENCH_STARTED="$STARTED" BENCH_LOAD_START="$LOAD_START" BENCH_LOAD_END="$LOAD_END" \
  BENCH_LOAD_STEPS="$LOAD_STEPS" \
  python3 - "$WORK" "$OUT" <<'PY'
import json, os, platform, subprocess, sys

work, out = sys.argv[1], sys.argv[2]
E = os.environ
RATE = int(E["BENCH_RATE"])
D0 = int(E["BENCH_D0"])
rcs = dict(kv.split("=") for kv in E["BENCH_RCS"].split())
rcs = {k: int(v) for k, v in rcs.items()}

def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None

def sh(*cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None

def ratio(a, b):
    return a / b if a is not None and b else None

cpu = None
try:
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
except OSError:
    pass

git_rev = sh("git", "-C", E["BENCH_ROOT"], "rev-parse", "--short", "HEAD")
dirty = sh("git", "-C", E["BENCH_ROOT"], "status", "--porcelain")
machine = {
    "nproc": os.cpu_count(),
    "nproc_available": int(sh("nproc") or 0),
    "cpu": cpu,
    "kernel": platform.release(),
    "fastdds": sh("dpkg-query", "-W", "-f=${Version}", "libfastrtps2.9"),
    "loadavg_start": E["BENCH_LOAD_START"],
    "loadavg_end": E["BENCH_LOAD_END"],
}
step_names = ["pingpong", "realtime", "lockstep_7", "lockstep_14", "lockstep_28", "world"]
machine["loadavg_1min_before"] = dict(zip(step_names, map(float, E["BENCH_LOAD_STEPS"].split())))
meta = {
    "command": E["BENCH_COMMAND"].strip(),
    "via_make_bench": E["BENCH_VIA_MAKE"] == "1",
    "started_utc": E["BENCH_STARTED"],
    "finished_utc": sh("date", "-u", "+%Y-%m-%dT%H:%M:%SZ"),
    "git": (git_rev or "?") + ("+dirty" if dirty else ""),
    "domains": list(range(D0, D0 + 5)),
    "machine": machine,
    "exit_codes": rcs,
}

# (a) realtime loop and ping-pong
pp = load(os.path.join(work, "pingpong.json"))
rt = load(os.path.join(work, "realtime", "report.json"))
loop = None
if rt:
    w = rt["wall_clock"]
    lat = w.get("loop_latency_us") or {}
    loop = {
        "scenario": "scenarios/one-troop.yaml",
        "mode": "realtime",
        "rate_hz": RATE,
        "ticks_per_second": w.get("ticks_per_second"),
        "seconds": w.get("seconds"),
        "held_commands": w.get("held_commands"),
        "late_commands": w.get("late_commands"),
        "commands_expected": w.get("commands_expected"),
        "median_us": lat.get("median"),
        "p99_us": lat.get("p99"),
        "max_us": lat.get("max"),
        "samples": lat.get("samples"),
        "all_arrived": rt["summary"].get("all_arrived"),
        "collisions": rt["summary"].get("collisions"),
        "exit_code": rcs.get("realtime"),
    }
paced = pp["paced"] if pp else None
b2b = pp["back_to_back"] if pp else None
control_loop = {
    "loop": loop,
    "pingpong": pp,
    "ratio_median": ratio(loop and loop["median_us"], paced and paced["median_us"]),
    "ratio_p99": ratio(loop and loop["p99_us"], paced and paced["p99_us"]),
    "ratio_median_vs_back_to_back": ratio(loop and loop["median_us"], b2b and b2b["median_us"]),
    "ratio_definition": "loop median / ping-pong median (and loop p99 / ping-pong p99), "
                        "ping-pong paced at the loop's rate; the back-to-back ratio is "
                        "loop median / back-to-back ping-pong median",
}

# (b) lockstep
lockstep = []
for n in (7, 14, 28):
    r = load(os.path.join(work, f"lockstep-{n}", "report.json"))
    row = {"robots": n, "scenario": f"bench/scenarios/lockstep-{n}.yaml",
           "exit_code": rcs.get(f"lockstep_{n}"), "report": r is not None}
    if r:
        w, s = r["wall_clock"], r["summary"]
        lat = w.get("loop_latency_us") or {}
        procs = r.get("meta", {}).get("processes", [])
        row.update({
            "processes": len(procs) + 1,  # the Ready senders (agents, coordinator) + the simulator
            "coordinator": any(p.get("role") == "coordinator" for p in procs),
            "ticks": s.get("ticks"),
            "seconds": w.get("seconds"),
            "ticks_per_second": w.get("ticks_per_second"),
            "loop_median_us": lat.get("median"),
            "loop_p99_us": lat.get("p99"),
            "loop_max_us": lat.get("max"),
            "loop_samples": lat.get("samples"),
            "all_arrived": s.get("all_arrived"),
            "collisions": s.get("collisions"),
            "end": s.get("end"),
        })
    lockstep.append(row)

# (c) World::step
wb = load(os.path.join(work, "world.json"))
world = {"context": None, "rows": []}
if wb:
    ctx = wb.get("context", {})
    world["context"] = {k: ctx.get(k) for k in ("num_cpus", "mhz_per_cpu", "library_build_type",
                                                 "cpu_scaling_enabled")}
    for b in wb.get("benchmarks", []):
        if b.get("aggregate_name") != "median":
            continue
        n = int(b["robots"])
        unit = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b.get("time_unit", "ns")]
        step_us = b["real_time"] * unit
        world["rows"].append({
            "robots": n,
            "repetitions": b.get("repetitions"),
            "iterations": b.get("iterations"),
            "step_us": step_us,
            "cpu_step_us": b["cpu_time"] * unit,
            "ns_per_robot_step": step_us * 1e3 / n,
            "robot_steps_per_second": b.get("items_per_second"),
            "ray_hit_fraction": b.get("ray_hit_fraction"),
            "contacts_per_1k_steps": b.get("contacts_per_1k_steps"),
        })
    world["rows"].sort(key=lambda r: r["robots"])
    world["statistic"] = "median of the repetitions"

result = {"meta": meta, "control_loop": control_loop, "lockstep": lockstep, "world_step": world}
with open(os.path.join(out, "foundation.json"), "w") as f:
    json.dump(result, f, indent=2)
    f.write("\n")

# ---- Markdown: every figure below comes from result ----
def f(x, nd=0):
    if x is None:
        return "n/a"
    if isinstance(x, bool):
        return "yes" if x else "no"
    return f"{x:,.{nd}f}"

md = []
md.append("# Shoal foundation benchmarks")
md.append("")
produced = (f"`make bench`, which ran `{meta['command']}`," if meta["via_make_bench"]
            else f"`{meta['command']}`")
md.append(f"Produced by {produced} started "
          f"{meta['started_utc']}, finished {meta['finished_utc']}, at commit {meta['git']}.")
md.append(f"Machine: nproc {machine['nproc_available']} ({machine['cpu'] or 'cpu unknown'}), "
          f"Linux {machine['kernel']}, Fast DDS {machine['fastdds'] or '?'}; load average "
          f"{machine['loadavg_start']} at the start, {machine['loadavg_end']} at the end "
          "(the machine is shared, so other work may be in these figures; the load average "
          "also counts this benchmark's own processes).")
md.append(f"DDS domains {meta['domains'][0]}-{meta['domains'][-1]}, one per run. "
          "No figure here is asserted on; the raw data is in foundation.json.")
md.append("")
md.append("## (a) Realtime control loop vs raw Fast DDS ping-pong")
md.append("")
md.append("Loop: `shoal run scenarios/one-troop.yaml --mode realtime --rate "
          f"{RATE}` (7 agent processes + the simulator); a sample is RobotState(k) "
          "published by the simulator -> that robot's WheelCommand(k) taken by it "
          "(report `wall_clock.loop_latency_us`). Ping-pong: `shoal-bench-pingpong`, two "
          "processes, RobotState on bench/ping (partition shoal/troop/1, state_writer/"
          "state_reader) answered by WheelCommand on bench/pong (shoal/actuation, "
          "command_writer/command_reader), the same default.xml profiles; a sample is "
          "write() returned -> reply taken. Quantiles are nearest-rank on both sides.")
md.append("")
md.append("| measurement | samples | median (µs) | p99 (µs) | max (µs) |")
md.append("|---|---:|---:|---:|---:|")
if loop:
    md.append(f"| control loop, realtime {RATE} Hz | {f(loop['samples'])} | "
              f"{f(loop['median_us'])} | {f(loop['p99_us'])} | {f(loop['max_us'])} |")
else:
    md.append(f"| control loop, realtime {RATE} Hz | run failed (exit {rcs.get('realtime')}) "
              "| | | |")
for name, p in (("ping-pong, paced " + str(RATE) + " Hz", paced),
                ("ping-pong, back to back", b2b)):
    if p:
        md.append(f"| {name} | {f(p['samples'])} (lost {p['lost']}) | {f(p['median_us'])} | "
                  f"{f(p['p99_us'])} | {f(p['max_us'])} |")
    else:
        md.append(f"| {name} | run failed (exit {rcs.get('pingpong')}) | | | |")
md.append("")
md.append("Ratios (baseline = the ping-pong paced at the loop's rate):")
md.append("")
md.append(f"- **loop median / ping-pong median = {f(control_loop['ratio_median'], 2)}**")
md.append(f"- loop p99 / ping-pong p99 = {f(control_loop['ratio_p99'], 2)}")
md.append(f"- loop median / back-to-back ping-pong median = "
          f"{f(control_loop['ratio_median_vs_back_to_back'], 2)}")
if loop:
    md.append("")
    md.append(f"The realtime run took {f(loop['seconds'], 1)} s at "
              f"{f(loop['ticks_per_second'], 2)} ticks/s; held commands "
              f"{f(loop['held_commands'])}, late commands {f(loop['late_commands'])} of "
              f"{f(loop['commands_expected'])} expected; all arrived: "
              f"{f(loop['all_arrived'])}, collisions {f(loop['collisions'])}.")
md.append("")
md.append("## (b) Lockstep throughput")
md.append("")
md.append("`shoal run bench/scenarios/lockstep-N.yaml --domain D -q`: troops of 7 in a wedge "
          "(spacing 0.12 m, cruise 0.08 m/s) on parallel straight routes 2.5 m apart, 1.5 m "
          "to go; one agent process per robot, plus the simulator (and a coordinator when the "
          f"launcher starts one). {machine['nproc_available']} cores for all of them; 1-minute "
          "load average before each run: " + ", ".join(
              f"{n} robots {machine['loadavg_1min_before'].get(f'lockstep_{n}', 'n/a')}"
              for n in (7, 14, 28)) + ".")
md.append("")
md.append("| robots | processes | ticks | seconds | ticks/s | loop median (µs) | loop p99 (µs) "
          "| all arrived | collisions | exit |")
md.append("|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|")
for r in lockstep:
    if not r["report"]:
        md.append(f"| {r['robots']} | | | | no report | | | | | {r['exit_code']} |")
        continue
    md.append(f"| {r['robots']} | {r['processes']} | {f(r['ticks'])} | {f(r['seconds'], 2)} | "
              f"{f(r['ticks_per_second'], 1)} | {f(r['loop_median_us'])} | "
              f"{f(r['loop_p99_us'])} | {f(r['all_arrived'])} | {f(r['collisions'])} | "
              f"{r['exit_code']} |")
ok = [r for r in lockstep if r["report"] and r.get("ticks_per_second")]
if len(ok) >= 2:
    base = ok[0]
    md.append("")
    md.append("Robot-ticks per second (robots x ticks/s): " + ", ".join(
        f"{r['robots']} robots {f(r['robots'] * r['ticks_per_second'], 0)}" for r in ok) +
        f"; ticks/s relative to {base['robots']} robots: " + ", ".join(
        f"{r['robots']}: {f(r['ticks_per_second'] / base['ticks_per_second'], 2)}" for r in ok) +
        ".")
md.append("")
md.append("## (c) World::step")
md.append("")
md.append("`shoal-bench-world --benchmark_format=json --benchmark_repetitions=3` (Google "
          "Benchmark, one thread): N robots on a jittered 0.25 m grid with random headings, "
          "driving arcs (v 0.05-0.10 m/s, turning radius 0.1-0.5 m), so rays and contacts "
          "are exercised; median of 3 repetitions. Time is wall clock (per robot-step = time per "
          "step / N, and robot-steps/s come from it); CPU is the process's CPU time. "
          "Ray hit fraction: rays that see a body at the end of a run; contacts: new body "
          "overlaps (World counts them, bodies pass through).")
md.append("")
md.append("| robots | time per step (µs) | CPU per step (µs) | per robot-step (ns) | "
          "robot-steps/s | ray hit fraction | new contacts per 1000 steps |")
md.append("|---:|---:|---:|---:|---:|---:|---:|")
for r in world["rows"]:
    md.append(f"| {r['robots']} | {f(r['step_us'], 1)} | {f(r['cpu_step_us'], 1)} | "
              f"{f(r['ns_per_robot_step'], 0)} | "
              f"{f(r['robot_steps_per_second'], 0)} | {f(r['ray_hit_fraction'], 3)} | "
              f"{f(r['contacts_per_1k_steps'], 1)} |")
if not world["rows"]:
    md.append(f"| run failed (exit {rcs.get('world')}) | | | | | |")
md.append("")
with open(os.path.join(out, "foundation.md"), "w") as fh:
    fh.write("\n".join(md))
PY

# (d) Two troops meeting at every angle, speed ratio, size and strategy
# (in-process over the cores, a seeded sample confirmed through DDS processes).
step "sweep: shoal sweep --out $OUT"
# SHOAL_BENCH_SKIP_SWEEP=1 leaves it out (about a minute in-process on 2 cores, then the DDS sample).
if [[ "${SHOAL_BENCH_SKIP_SWEEP:-0}" != 1 ]]; then
  RC[sweep]=0
  "$BIN/shoal" sweep --out "$OUT" --domain "$D0" || RC[sweep]=$?
fi

# (e) A troop's leader lost mid-run, at every tick of a grid (in-process, a few minutes).
step "lost leaders: bench/loss.sh $BIN $OUT/loss.md"
RC[loss]=0
"$ROOT/bench/loss.sh" "$BIN" "$OUT/loss.md" >"$WORK/loss.log" 2>&1 || RC[loss]=$?
# Any robot of two troops lost in their meeting: a follower, a sub-leader, a leader.
step "lost robots of two troops: bench/loss.sh $BIN $OUT/loss-two-troops.md"
RC[loss_two]=0
SCENARIOS="paper-head-on paper-oblique paper-same-direction paper-head-on-6x6 paper-oblique-6x6" \
  ROBOTS=all TICKS="60 100 140 180 220 260 300 340" TITLE="A robot of two troops lost in their meeting" \
  "$ROOT/bench/loss.sh" "$BIN" "$OUT/loss-two-troops.md" >"$WORK/loss-two.log" 2>&1 || RC[loss_two]=$?

# (f) Scale: robots per machine, each figure beside its baselines (bench/scale.sh, scale.md).
step "scale: bench/scale.sh $BUILD $OUT"
RC[scale]=0
"$ROOT/bench/scale.sh" "$BUILD" "$OUT" >"$WORK/scale.log" 2>&1 || RC[scale]=$?

# (g) The fault matrix: kills, stalls, packet loss, tracking delay (bench/faults.sh, faults.md).
step "faults: bench/faults.sh $BUILD $OUT"
RC[faults]=0
SHOAL_BENCH_D0="$D0" "$ROOT/bench/faults.sh" "$BUILD" "$OUT" >"$WORK/faults.log" 2>&1 ||
  RC[faults]=$?

# (h) The cost of DDS-Security: secure beside unsecured (bench/security.sh, security.md).
step "security: bench/security.sh $BUILD $OUT"
RC[security]=0
"$ROOT/bench/security.sh" "$BUILD" "$OUT" >"$WORK/security.log" 2>&1 || RC[security]=$?

failed=0
for k in "${!RC[@]}"; do
  if [[ "${RC[$k]}" != 0 ]]; then
    echo "bench: $k exited with ${RC[$k]}" >&2
    failed=1
  fi
done
step "wrote $OUT/foundation.json and $OUT/foundation.md"
exit "$failed"
