#!/usr/bin/env bash
# bench/loss.sh BIN_DIR [OUT.md] — a robot lost mid-run (`make bench`).
#
# By default, for four-way, six-ring and eight-random: every troop's leader, lost with
# `--lose ROBOT@TICK` at each tick of TICKS (in-process, lockstep: each run is
# reproducible, and the same over DDS). A run counts as survived when every
# robot not lost arrives with no collision. Prints one line per run and a
# table per scenario; with OUT.md, writes the table there too. Each run is
# made again with --no-coordinator: the leaders' fallback, a successor's
# included, must move every robot the same (the recordings compared byte for
# byte). Nothing here is tuned on these runs: the ticks are a grid over the
# meeting phase.
# Environment: TICKS (default "200 350 500 650 800 950"), SCENARIOS, ROBOTS
# (leaders, the default: each troop's first robot; all: every robot of the
# scenario, followers and sub-leaders too), TITLE (OUT.md's heading).
set -euo pipefail
BIN="$(cd "${1:?usage: bench/loss.sh BIN_DIR [OUT.md]}" && pwd)"
OUT="${2:-}"
TICKS="${TICKS:-200 350 500 650 800 950}"
SCENARIOS="${SCENARIOS:-four-way six-ring eight-random}"
ROBOTS="${ROBOTS:-leaders}"
TITLE="${TITLE:-A leader lost mid-run}"
case "$ROBOTS" in
  leaders | all) ;;
  *) echo "bench/loss.sh: ROBOTS is '$ROBOTS'; expected leaders or all" >&2 && exit 2 ;;
esac
WORK="$(mktemp -d "${TMPDIR:-/tmp}/shoal-loss.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT

table="| scenario | runs | survived | with a collision | survivors short of their goal | same without the coordinator |\n|---|---|---|---|---|---|\n"
for s in $SCENARIOS; do
  "$BIN/shoal" run "$s" --in-process --out "$WORK/$s-none" -q >/dev/null || true
  victims=$(python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
ids = [t['robots'][0] for t in r['troops']] if sys.argv[2] == 'leaders' else [b['id'] for b in r['robots']]
print(' '.join(str(i) for i in ids))" "$WORK/$s-none/report.json" "$ROBOTS")
  runs=0 ok=0 coll=0 short=0 same=0
  for l in $victims; do
    for t in $TICKS; do
      dir="$WORK/$s-$l-$t"
      "$BIN/shoal" run "$s" --in-process --lose "$l@$t" --out "$dir" -q >/dev/null 2>&1 || true
      "$BIN/shoal" run "$s" --in-process --lose "$l@$t" --no-coordinator --out "$dir-nc" -q \
        >/dev/null 2>&1 || true
      fallback="differs without the coordinator"
      if cmp -s "$dir/recording.csv" "$dir-nc/recording.csv"; then
        same=$((same + 1))
        fallback="the same without the coordinator"
      fi
      # An arrived robot lost later counts as lost: "missing" are the live ones not home.
      read -r alive missing collisions < <(python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
live = [b for b in r['robots'] if not b['lost']]
print(len(live), sum(1 for b in live if not b['arrived']), r['summary']['collisions'])" "$dir/report.json")
      runs=$((runs + 1))
      [[ "$collisions" -gt 0 ]] && coll=$((coll + 1))
      [[ "$missing" -gt 0 ]] && short=$((short + 1))
      [[ "$collisions" -eq 0 && "$missing" -eq 0 ]] && ok=$((ok + 1))
      echo "$s --lose $l@$t: $((alive - missing))/$alive survivors arrived, $collisions collision(s), $fallback"
      rm -rf "$dir" "$dir-nc"
    done
  done
  table+="| $s | $runs | $ok | $coll | $short | $same |\n"
done
printf "%b" "$table"
if [[ -n "$OUT" ]]; then
  {
    echo "# $TITLE"
    echo
    echo "\`bench/loss.sh $BIN\` on $(date -u +%Y-%m-%d) (ROBOTS=$ROBOTS): each robot lost at ticks $TICKS, in-process."
    echo
    printf "%b" "$table"
  } >"$OUT"
fi
