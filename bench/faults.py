#!/usr/bin/env python3
"""bench/faults.py BIN WORK OUT D0 COMMAND: the fault matrix (called by bench/faults.sh).

Runs every row below, two at a time, row i on domain D0 + (its slot: 0 or 1), and
writes OUT/faults.json and OUT/faults.md. A row whose flag this build's `shoal run`
does not have is reported "not available in this build" and not run. Report fields
are read defensively: branches add fields (stall reporting, the command watchdog)
that an older build's report does not have.
"""
import concurrent.futures
import json
import os
import queue
import re
import subprocess
import sys
import time

BIN, WORK, OUT, D0, COMMAND = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Bounds against a hang, not figures: a lockstep run under 40 % loss is slow.
ROW_TIMEOUT_S = int(os.environ.get("SHOAL_FAULTS_ROW_TIMEOUT", "1800"))
LOSS_TIMEOUT_S = os.environ.get("SHOAL_FAULTS_LOSS_TIMEOUT", "10")
# Lockstep under packet loss is slow: every lost last datagram of a tick waits for
# its repair (20 % loss: about 7 ticks a second on a quiet two-core machine, 40 %:
# about 2; a few times less on a loaded one). The rows run the whole scenario
# unless SHOAL_FAULTS_LOSSY_LOCKSTEP_S gives a shorter time limit; each compares
# with the in-process run of exactly what ran.
LOSSY_LOCKSTEP_S = os.environ.get("SHOAL_FAULTS_LOSSY_LOCKSTEP_S", "")
# The folder of an interrupted run of this matrix (SHOAL_BENCH_KEEP=1 kept it): rows
# found there with their row.json are taken as they are, not run again.
REUSE = os.environ.get("SHOAL_FAULTS_REUSE")


def row(fault, scenario, mode, args=(), at=None, victim=None, expect="lost", loss=None):
    """victim: the robot (or 'coordinator', 'sim') the fault hits; at: its time in s.

    expect: 'lost' (the victim, and only it, in the lost list), 'lost-or-rejoined'
    (a stall: the victim lost, or nobody), 'coordinator' (coordinator_lost_tick set,
    no robot lost), 'sim' (the run ends with exit 1, every process gone), 'none'
    (no robot lost), 'same' (the loss-free run's report, outside wall_clock and meta),
    'named' (any robot lost is in the lost list).
    """
    return dict(fault=fault, scenario=scenario, mode=mode, args=list(args), at=at,
                victim=victim, expect=expect, loss=loss)


# Lockstep runs every fault; realtime (a run takes its scenario's time in wall-clock
# seconds, and more on a loaded machine) the ones whose timing differs there.
REALTIME = {"kill -9 follower", "kill -9 leader, mid-split", "kill -9 coordinator, mid-decision",
            "kill -9 simulator", "SIGSTOP agent 5 s", "packet loss 20 %",
            "tracking delay 4 tick(s), troop 1"}
ROWS = []
for mode in ("lockstep", "realtime"):
    same_or_none = "same" if mode == "lockstep" else "none"
    rows = [
        row("kill -9 follower", "paper-head-on", mode, ["--kill", "3@8"], 8, "3"),
        row("kill -9 follower", "four-way", mode, ["--kill", "102@10"], 10, "102"),
        row("kill -9 leader, in formation", "paper-head-on", mode, ["--kill", "5@3"], 3, "5"),
        row("kill -9 leader, in formation", "four-way", mode, ["--kill", "201@3"], 3, "201"),
        row("kill -9 leader, mid-split", "paper-head-on", mode, ["--kill", "1@8"], 8, "1"),
        row("kill -9 coordinator, mid-decision", "four-way", mode, ["--kill", "coordinator@12"],
            12, "coordinator", "coordinator"),
        row("kill -9 simulator", "paper-head-on", mode, ["--kill", "sim@10"], 10, "sim", "sim"),
        row("SIGSTOP agent 1 s", "paper-head-on", mode, ["--stall", "2@8:1"], 8, "2",
            "lost-or-rejoined"),
        row("SIGSTOP agent 5 s", "paper-head-on", mode, ["--stall", "2@8:5"], 8, "2",
            "lost-or-rejoined"),
        row("SIGSTOP agent 5 s", "four-way", mode, ["--stall", "102@10:5"], 10, "102",
            "lost-or-rejoined"),
        row("packet loss 5 %", "paper-head-on", mode, expect=same_or_none, loss=5),
        row("packet loss 20 %", "paper-head-on", mode, expect=same_or_none, loss=20),
        row("packet loss 40 %", "paper-head-on", mode, expect="named", loss=40),
    ]
    for ticks in (1, 4):
        rows.append(row(f"tracking delay {ticks} tick(s), one robot", "paper-head-on", mode,
                        ["--tracking-delay", f"2={ticks}"], expect="none"))
        troop = [a for r in ("1", "2", "3", "4") for a in ("--tracking-delay", f"{r}={ticks}")]
        rows.append(row(f"tracking delay {ticks} tick(s), troop 1", "paper-head-on", mode,
                        troop, expect="none"))
    if mode == "realtime":
        rows = [r for r in rows if r["fault"] in REALTIME and r["scenario"] == "paper-head-on"
                or r["fault"] == "kill -9 coordinator, mid-decision"]
    ROWS += rows


def slug(r):
    return re.sub(r"[^a-z0-9]+", "-", f"{r['mode']} {r['scenario']} {r['fault']}".lower()).strip("-")


def help_text():
    try:
        return subprocess.run([f"{BIN}/shoal", "run", "--help"], capture_output=True,
                              text=True, timeout=60).stdout
    except (OSError, subprocess.SubprocessError):
        return ""


HELP = help_text()


def available(r):
    """Why this build cannot run the row, or None."""
    if r["loss"] is not None:
        if not os.access(f"{BIN}/shoal-test-lossy-run", os.X_OK):
            return "not available in this build (no shoal-test-lossy-run)"
        if os.geteuid() != 0:
            return "not available here (network namespaces need root)"
        return None
    for flag in r["args"][0::2]:
        if flag not in HELP:
            return "not available in this build"
    if r["victim"] == "sim" and "sim@" not in HELP:
        return "not available in this build"
    return None


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def deterministic(report):
    return {k: v for k, v in (report or {}).items() if k not in ("wall_clock", "meta")}


DOMAINS = queue.Queue()
for slot in range(2):
    DOMAINS.put(D0 + slot)


def run(i, r):
    r = dict(r)
    r["id"] = i
    why = available(r)
    if why:
        r["outcome"] = why
        return r
    d = f"{WORK}/{slug(r)}"
    if REUSE and os.path.exists(f"{REUSE}/{slug(r)}/row.json"):
        # A row of an earlier, interrupted matrix run of this build: its figures as they were.
        d = f"{REUSE}/{slug(r)}"
        r.update(load(f"{d}/row.json"))
        r["report"] = load(f"{d}/report.json")
        r["reference"] = load(f"{d}-reference/report.json")
        r["reused"] = True
        return r
    domain = DOMAINS.get()
    try:
        if r["loss"] is not None:
            cmd = [f"{BIN}/shoal-test-lossy-run", "--scenario",
                   f"{ROOT}/scenarios/{r['scenario']}.yaml", "--out", d, "--domain", str(domain),
                   "--mode", r["mode"], "--loss", str(r["loss"]), "--loss-timeout", "30"]
            if r["mode"] == "lockstep" and LOSSY_LOCKSTEP_S:
                cmd += ["--time-limit", LOSSY_LOCKSTEP_S]
                r["scenario"] += f" (first {LOSSY_LOCKSTEP_S} s)"
        else:
            cmd = [f"{BIN}/shoal", "run", r["scenario"], "--mode", r["mode"], "--out", d,
                   "--domain", str(domain), "--run", f"faults-{i}", "-q",
                   "--loss-timeout", LOSS_TIMEOUT_S] + r["args"]
        r["command"] = " ".join(cmd)
        start = time.monotonic()
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=ROW_TIMEOUT_S)
            r["exit_code"] = p.returncode
            r["stderr_tail"] = p.stderr[-400:]
            m = re.search(r"udp_dropped (\d+)", p.stdout)
            if m:
                r["udp_dropped"] = int(m.group(1))
        except subprocess.TimeoutExpired:
            r["exit_code"] = None
            r["outcome"] = f"did not end within {ROW_TIMEOUT_S} s"
        r["wall_s"] = round(time.monotonic() - start, 1)
    finally:
        DOMAINS.put(domain)
    os.makedirs(d, exist_ok=True)
    with open(f"{d}/row.json", "w") as f:
        json.dump({k: r.get(k) for k in ("command", "exit_code", "wall_s", "udp_dropped",
                                         "stderr_tail", "outcome", "scenario") if k in r}, f)
    r["report"] = load(f"{d}/report.json")
    if r["expect"] == "same" and os.path.exists(f"{d}/scenario.yaml"):
        # The loss-free run of exactly the scenario that ran (time limit included).
        subprocess.run([f"{BIN}/shoal", "run", f"{d}/scenario.yaml", "--in-process", "--out",
                        f"{d}-reference", "-q"], capture_output=True, timeout=600)
        r["reference"] = load(f"{d}-reference/report.json")
    return r


def figures(r):
    rep = r.get("report")
    if not rep:
        r.setdefault("outcome", "no report" if r.get("exit_code") is not None else r.get("outcome"))
        r["report_correct"] = r["expect"] == "sim" and r.get("exit_code") == 1
        r.pop("report", None)
        return r
    s = rep.get("summary", {})
    robots = rep.get("robots", [])
    live = [b for b in robots if not b.get("lost")]
    dt = rep.get("scenario", {}).get("dt") or rep.get("dt") or 0.05
    lost = s.get("lost") or []
    lost_ids = sorted(str(x.get("id")) for x in lost if isinstance(x, dict))
    dists = [x for x in (s.get("min_distance_intra_troop"), s.get("min_distance_inter_troop"))
             if isinstance(x, (int, float))]
    r["arrived"] = sum(1 for b in live if b.get("arrived"))
    r["survivors"] = len(live)
    r["collisions"] = s.get("collisions")
    r["min_distance"] = min(dists) if dists else None
    r["lost"] = lost_ids
    r["held_commands"] = rep.get("wall_clock", {}).get("held_commands")
    # Stall reporting comes with another branch: whatever field names a stall or a rejoin.
    r["stall_report"] = {f"{where}.{k}" if where else k: v
                         for where, part in (("", rep), ("summary", s),
                                             ("wall_clock", rep.get("wall_clock", {})))
                         if isinstance(part, dict)
                         for k, v in part.items() if "stall" in k or "rejoin" in k} or None
    ticks = [x.get("tick") for x in lost if isinstance(x, dict) and str(x.get("id")) == r["victim"]]
    if r["victim"] == "coordinator" and rep.get("coordinator_lost_tick") is not None:
        ticks = [rep["coordinator_lost_tick"]]
    r["detect_s"] = (round(ticks[0] * dt - r["at"], 2)
                     if ticks and r["at"] is not None and isinstance(ticks[0], int) else None)
    e = r["expect"]
    # A loss stamped before the fault is a false alarm, not a detection.
    early = r["detect_s"] is not None and r["detect_s"] < 0
    if e == "lost":
        ok = lost_ids == [r["victim"]] and not early
    elif e == "lost-or-rejoined":
        ok = lost_ids in ([], [r["victim"]])
    elif e == "coordinator":
        ok = rep.get("coordinator_lost_tick") is not None and not lost_ids and not early
    elif e == "sim":
        ok = r.get("exit_code") == 1
    elif e == "same":
        reference = r.pop("reference", None)
        ok = reference is not None and deterministic(rep) == deterministic(reference)
    elif e == "named":
        ok = sorted(str(b.get("id")) for b in robots if b.get("lost")) == lost_ids
    else:
        ok = not lost_ids
    r["report_correct"] = bool(ok)
    if "outcome" not in r:
        r["outcome"] = "ran" if r.get("exit_code") in (0, 1) else f"exit {r.get('exit_code')}"
    r.pop("report", None)
    return r


LOAD_START = f"{os.getloadavg()[0]:.1f}"


def main():
    started = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    t0 = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        done = list(pool.map(lambda a: run(*a), enumerate(ROWS)))
    rows = [figures(r) for r in done]
    total = round(time.monotonic() - t0)
    reused = sum(1 for r in rows if r.get("reused"))
    rows_wall = round(sum(r.get("wall_s") or 0 for r in rows))
    doc = {"command": COMMAND, "started": started, "wall_s": total, "rows_wall_s": rows_wall,
           "rows_reused": reused,
           "domains": [D0, D0 + 1], "rows": rows}
    with open(f"{OUT}/faults.json", "w") as f:
        json.dump(doc, f, indent=2)
        f.write("\n")

    def cell(x, fmt="{}"):
        return "—" if x is None else fmt.format(x)

    lines = [
        "# Fault matrix",
        "",
        f"`{COMMAND}`, started {started}, {total} s in all, two rows at a time on "
        f"domains {D0} and {D0 + 1}"
        + (f" ({reused} rows taken as they were from an interrupted earlier run of the same "
           f"build, SHOAL_FAULTS_REUSE; the rows' own wall times sum to {rows_wall} s)"
           if reused else "")
        + f"; 1-minute load average {LOAD_START} at the start, "
        f"{os.getloadavg()[0]:.1f} at the end (two cores, shared). Each row is one run of `shoal run` with the fault's flag "
        "(packet loss: `shoal-test-lossy-run`, the run across network namespaces with every "
        "host dropping that share of the UDP datagrams it receives). Arrived: robots home of "
        "those not lost. Detect: the victim's loss tick (or `coordinator_lost_tick`) times dt, "
        "minus the fault's time (0 in lockstep: the simulator waits, and the run's clock with it, "
        "for the loss timeout). Report correct: the victim, and only it, is in the lost list "
        "and no loss is stamped before the fault (a stall: it or nobody; the coordinator: `coordinator_lost_tick` set and no robot "
        "lost; the simulator: exit 1; lockstep loss of 5 and 20 %: the loss-free report, "
        "outside wall_clock and meta; 40 %: every lost robot named; delays: nobody lost).",
        "",
        "| fault | scenario | mode | outcome | arrived | collisions | min distance (m) | "
        "lost | detect (s) | held commands | report correct | wall (s) |",
        "|---|---|---|---|---:|---:|---:|---|---:|---:|---|---:|",
    ]
    for r in rows:
        arrived = (f"{r['arrived']}/{r['survivors']}" if r.get("survivors") is not None
                   else "—")
        correct = "—" if r["outcome"].startswith("not available") else (
            "yes" if r.get("report_correct") else "**no**")
        lines.append(
            f"| {r['fault']} | {r['scenario']} | {r['mode']} | {r['outcome']} | {arrived} | "
            f"{cell(r.get('collisions'))} | {cell(r.get('min_distance'), '{:.3f}')} | "
            f"{' '.join(r.get('lost') or []) or ('—' if r.get('survivors') is None else 'none')} | "
            f"{cell(r.get('detect_s'))} | {cell(r.get('held_commands'))} | {correct} | "
            f"{cell(r.get('wall_s'))} |")
    with open(f"{OUT}/faults.md", "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


main()
