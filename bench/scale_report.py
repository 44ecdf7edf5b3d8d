#!/usr/bin/env python3
"""bench/scale_report.py ROWS.jsonl OUT_DIR COMMAND: scale.json, scale.md and scale.svg.

Each Shoal row is set beside its baseline of the same run: the bare loop of the same
shape (lockstep and realtime rows) and the in-process run of the same scenario.
"""
import json
import os
import sys

rows_file, out, command = sys.argv[1:4]
rows = {}
for line in open(rows_file):
    r = json.loads(line)
    rows[r["name"]] = r

# Shoal row -> (bare-loop row, in-process row)
PAIRS = {
    "lockstep-7": ("bare-7", "inproc-7"),
    "lockstep-28": ("bare-28", "inproc-28"),
    "lockstep-98": ("bare-98-k1", "inproc-98"),
    "packed-98": ("bare-98-k7", "inproc-98"),
    "realtime-28": ("bare-rt-28", None),
    "realtime-98-packed": ("bare-rt-98-k7", None),
    "packed-meet-216": (None, "inproc-meet-216"),
    "realtime-2000-packed": ("bare-rt-2000-k50", "inproc-2000"),
}


def rate(r):
    return None if r is None or r.get("failed") else r.get("ticks_per_second")


def ratio(a, b):
    return None if a is None or not b else a / b


def median_latency(r):
    if r is None or r.get("failed"):
        return None
    lat = r.get("latency_us") or {}
    return lat.get("median")


summary = []
for name, (bare_name, ip_name) in PAIRS.items():
    s, b = rows.get(name), rows.get(bare_name) if bare_name else None
    ip = rows.get(ip_name) if ip_name else None
    summary.append({
        "row": name,
        "robots": (s or {}).get("robots") or (b or {}).get("robots"),
        "processes": (s or {}).get("processes"),
        "ticks_per_second": rate(s),
        "bare_ticks_per_second": rate(b),
        "in_process_ticks_per_second": rate(ip),
        "of_bare": ratio(rate(s), rate(b)),
        "of_in_process": ratio(rate(s), rate(ip)),
        "latency_median_us": median_latency(s),
        "bare_latency_median_us": median_latency(b),
        "latency_of_bare": ratio(median_latency(s), median_latency(b)),
        "late_pct": (s or {}).get("late_pct"),
        "held_pct": (s or {}).get("held_pct"),
        "startup_s": (s or {}).get("startup_s"),
        "cpu_s_per_tick": (s or {}).get("cpu_s_per_tick"),
        "peak_rss_kib": (s or {}).get("peak_rss_kib"),
        "arrived": (s or {}).get("arrived"),
        "collisions": (s or {}).get("collisions"),
        "lost": (s or {}).get("lost"),
        "failed": bool((s or {}).get("failed")),
        "load": (s or {}).get("load"),
    })

with open(os.path.join(out, "scale.json"), "w") as f:
    json.dump({"command": command, "rows": list(rows.values()), "summary": summary}, f,
              indent=2)


def fmt(x, spec="{:.1f}"):
    return "–" if x is None else spec.format(x)


md = ["# Scale", "", f"Written by `{command}` (`make bench`). Machine: 2 cores, shared; the",
      "1-minute load average before each run is quoted. Ratios are to baselines of the same",
      "run: the bare loop (shoal-bench-bare, Shoal's shape with no computation) and the",
      "in-process run of the same scenario.", "",
      "| row | robots | procs | ticks/s | bare | of bare | in-proc | of in-proc | "
      "latency median (ms) | of bare | late % | held % | start-up (s) | CPU s/tick | "
      "peak RSS (MiB) | arrived | lost | collisions | load |",
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
for r in summary:
    lat = r["latency_median_us"]
    md.append("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |".format(
        r["row"] + (" (failed)" if r["failed"] else ""), fmt(r["robots"], "{}"),
        fmt(r["processes"], "{}"), fmt(r["ticks_per_second"]), fmt(r["bare_ticks_per_second"]),
        fmt(r["of_bare"], "{:.2f}"), fmt(r["in_process_ticks_per_second"]),
        fmt(r["of_in_process"], "{:.2f}"), fmt(None if lat is None else lat / 1000, "{:.2f}"),
        fmt(r["latency_of_bare"], "{:.2f}"), fmt(r["late_pct"], "{:.2f}"),
        fmt(r["held_pct"], "{:.2f}"), fmt(r["startup_s"]), fmt(r["cpu_s_per_tick"], "{:.4f}"),
        fmt(None if r["peak_rss_kib"] is None else r["peak_rss_kib"] / 1024, "{:.0f}"),
        fmt(r["arrived"], "{}"), fmt(r["lost"], "{}"), fmt(r["collisions"], "{}"),
        fmt(r["load"], "{:.2f}")))
md += ["", "Peak RSS is the largest single process of the run (GNU time's %M over the",
       "launcher and its children). A row marked failed did not start or wrote no report",
       "(SHOAL_BENCH_KEEP=1 keeps its logs).", ""]
with open(os.path.join(out, "scale.md"), "w") as f:
    f.write("\n".join(md))

# scale.svg: lockstep ticks/s against robots, one line per hosting mode (log-log).
import math

series = {
    "one process per robot": [("lockstep-7", 7), ("lockstep-28", 28), ("lockstep-98", 98)],
    "bare loop, one per robot": [("bare-7", 7), ("bare-28", 28), ("bare-98-k1", 98)],
    "packed (agent per troop)": [("packed-98", 98), ("packed-meet-216", 216)],
    "in-process": [("inproc-7", 7), ("inproc-28", 28), ("inproc-98", 98),
                   ("inproc-meet-216", 216), ("inproc-2000", 2000)],
}
colours = ["#1f77b4", "#7f7f7f", "#d62728", "#2ca02c"]
W, H, L, B = 640, 400, 70, 50
xs = [math.log10(5), math.log10(3000)]
vals = [rate(rows.get(n)) for s in series.values() for n, _ in s]
vals = [v for v in vals if v]
ys = [math.log10(min(vals) / 2), math.log10(max(vals) * 2)] if vals else [0, 3]


def px(n, v):
    x = L + (math.log10(n) - xs[0]) / (xs[1] - xs[0]) * (W - L - 20)
    y = H - B - (math.log10(v) - ys[0]) / (ys[1] - ys[0]) * (H - B - 20)
    return x, y


svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
       f'<rect width="{W}" height="{H}" fill="white"/>',
       f'<text x="{W/2}" y="14" text-anchor="middle">lockstep ticks/s against robots (log-log)</text>',
       f'<line x1="{L}" y1="{H-B}" x2="{W-20}" y2="{H-B}" stroke="black"/>',
       f'<line x1="{L}" y1="20" x2="{L}" y2="{H-B}" stroke="black"/>']
for n in (7, 28, 98, 216, 2000):
    x, _ = px(n, 10 ** ys[0])
    svg.append(f'<text x="{x}" y="{H-B+16}" text-anchor="middle">{n}</text>')
for e in range(math.ceil(ys[0]), math.floor(ys[1]) + 1):
    _, y = px(7, 10 ** e)
    svg.append(f'<text x="{L-6}" y="{y+4}" text-anchor="end">{10**e:g}</text>')
for i, (label, pts) in enumerate(series.items()):
    p = [px(n, rate(rows.get(name))) for name, n in pts if rate(rows.get(name))]
    c = colours[i]
    if len(p) > 1:
        svg.append('<polyline fill="none" stroke="{}" stroke-width="2" points="{}"/>'.format(
            c, " ".join(f"{x:.1f},{y:.1f}" for x, y in p)))
    for x, y in p:
        svg.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="4" fill="{c}"/>')
    svg.append(f'<text x="{L+10}" y="{40+16*i}" fill="{c}">{label}</text>')
svg.append(f'<text x="{W/2}" y="{H-10}" text-anchor="middle">robots</text></svg>')
with open(os.path.join(out, "scale.svg"), "w") as f:
    f.write("\n".join(svg))
