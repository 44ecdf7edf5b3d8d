#!/usr/bin/env bash
# bench/security.sh BUILD_DIR RESULTS_DIR — the cost of DDS-Security (`make bench`,
# docs/security.md): the same runs unsecured and with `shoal run --secure`,
# alternated in one sitting so both see the same machine:
#   realtime control-loop latency, scenarios/one-troop.yaml at 20 Hz (wall_clock.loop_latency_us);
#   lockstep ticks per second and start-up time, bench/scenarios/lockstep-7.yaml (7 agents).
# Writes RESULTS_DIR/security.json and security.md. Nothing asserts on time; the
# script fails only when a run fails. SHOAL_BENCH_REPEAT (default 2) runs each pair that often.
set -euo pipefail

# shellcheck source=bench/dirs.sh
source "$(dirname "${BASH_SOURCE[0]}")/dirs.sh"
REPEAT="${SHOAL_BENCH_REPEAT:-2}"
[[ -x "$BIN/shoal" ]] || { echo "bench: $BIN/shoal is missing: build first" >&2; exit 2; }
WORK="$(mktemp -d "${TMPDIR:-/tmp}/shoal-bench-security.XXXXXX")"
trap '"$BIN/shoal" shm-clean --quiet || true; rm -rf "$WORK"' EXIT
# A domain of its own above the tests' [1, 200] and run.sh's [201, 230].
DOMAIN=$((231 + ($$ % 2)))
cd "$ROOT"

# One keystore for all the secure runs of a scenario (made once, as a user would).
for s in scenarios/one-troop.yaml bench/scenarios/lockstep-7.yaml; do
  "$BIN/shoal" keys "$s" --out "$WORK/keys-$(basename "$s" .yaml)" -q
done

failed=0
run() {  # NAME SCENARIO ARGS...
  local name=$1 scenario=$2
  shift 2
  echo "bench: security: $name" >&2
  timeout 600 "$BIN/shoal" run "$scenario" --domain "$DOMAIN" --out "$WORK/$name" -q "$@" ||
    { echo "bench: security: $name exited with $?" >&2; failed=1; }
}
for i in $(seq 1 "$REPEAT"); do
  for secure in plain secure; do
    extra=()
    [[ $secure == secure ]] && extra=(--secure "$WORK/keys-one-troop")
    run "realtime-$secure-$i" scenarios/one-troop.yaml --mode realtime --rate 20 "${extra[@]}"
    for n in 7; do
      extra=()
      [[ $secure == secure ]] && extra=(--secure "$WORK/keys-lockstep-$n")
      run "lockstep-$n-$secure-$i" "bench/scenarios/lockstep-$n.yaml" "${extra[@]}"
    done
  done
done

BENCH_REPEAT="$REPEAT" BENCH_LOAD="$(cut -d' ' -f1-3 /proc/loadavg)" python3 - "$WORK" "$OUT" <<'PY'
import json, os, statistics, sys

work, out = sys.argv[1], sys.argv[2]
repeat = int(os.environ["BENCH_REPEAT"])

def wall(name):
    try:
        with open(os.path.join(work, name, "report.json")) as f:
            return json.load(f)["wall_clock"]
    except (OSError, ValueError, KeyError):
        return None

def median(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None

rows = []
def row(what, unit, pick, names):
    plain = median([pick(wall(n % "plain")) for n in names])
    secure = median([pick(wall(n % "secure")) for n in names])
    ratio = secure / plain if plain and secure is not None else None
    rows.append({"what": what, "unit": unit, "unsecured": plain, "secure": secure,
                 "secure_over_unsecured": ratio})

lat = lambda q: (lambda w: w and w["loop_latency_us"] and w["loop_latency_us"][q])
rt = [f"realtime-%s-{i}" for i in range(1, repeat + 1)]
row("realtime one-troop 20 Hz, loop latency median", "µs", lat("median"), rt)
row("realtime one-troop 20 Hz, loop latency p99", "µs", lat("p99"), rt)
for n in (7,):
    names = [f"lockstep-{n}-%s-{i}" for i in range(1, repeat + 1)]
    row(f"lockstep {n} robots, ticks per second", "ticks/s", lambda w: w and w["ticks_per_second"], names)
    row(f"lockstep {n} robots, start-up (discovery, authentication)", "s",
        lambda w: w and w["startup_seconds"], names)

doc = {"repeat": repeat, "load_at_end": os.environ["BENCH_LOAD"], "rows": rows}
with open(os.path.join(out, "security.json"), "w") as f:
    json.dump(doc, f, indent=2)
    f.write("\n")
fmt = lambda x, d=1: "—" if x is None else f"{x:.{d}f}"
md = ["# The cost of DDS-Security",
      "",
      "`bench/security.sh` (part of `make bench`): each run unsecured and with `shoal run --secure`",
      "(PKI-DH, Access-Permissions, AES-GCM-GMAC; discovery, liveliness and data encrypted),",
      f"alternated, {repeat} of each; medians. Shared-memory transport between the processes",
      "(the default profile); one machine, loaded by others (1/5/15-min load at the end: "
      + os.environ["BENCH_LOAD"] + ").",
      "Every agent starts at once; secure start-up includes the rejoins of agents whose",
      "DDS-Security handshake Fast DDS 2.9.1 left dead (8 s each, comm/handshake_watch.h).",
      "",
      "| what | unit | unsecured | secure | secure / unsecured |",
      "|---|---|---:|---:|---:|"]
for r in rows:
    md.append(f"| {r['what']} | {r['unit']} | {fmt(r['unsecured'])} | {fmt(r['secure'])} | "
              f"{fmt(r['secure_over_unsecured'], 2)} |")
md.append("")
with open(os.path.join(out, "security.md"), "w") as f:
    f.write("\n".join(md))
print("\n".join(md))
PY
exit "$failed"
