#!/usr/bin/env python3
"""The sparse section of docs/performance.md from one run of mrtt_sparse_benchmarks.

Usage: sparse_report.py OUT_DIR. Reads OUT_DIR/sparse.json (Google Benchmark, every repetition
kept), OUT_DIR/sparse-peak-kib.txt and OUT_DIR/sparse-command.txt; writes the log-log plot to
docs/figures/sparse-scaling.svg and prints the markdown section.
"""
import json
import math
import statistics
import sys

out = sys.argv[1]
bench = json.load(open(f"{out}/sparse.json"))
peak_mib = int(open(f"{out}/sparse-peak-kib.txt").read().split()[-1]) / 1024
command = open(f"{out}/sparse-command.txt").read().strip()
runs, cpu = {}, {}  # name -> [ms per repetition], wall and CPU time
for b in bench["benchmarks"]:
    if b.get("run_type") != "iteration" or b.get("error_occurred"):
        continue
    scale = {"ms": 1.0, "us": 1e-3, "ns": 1e-6, "s": 1e3}[b["time_unit"]]
    runs.setdefault(b["run_name"], []).append(b["real_time"] * scale)
    cpu.setdefault(b["run_name"], []).append(b["cpu_time"] * scale)


def case_order(name):
    """The benchmark's own order whatever the files' order: per kind, n = 2 then n = 1, N increasing."""
    kind, *parts = name.split("/")
    fields = dict(part.split(":") for part in parts)
    return kind, -int(fields["n"]), int(fields["N"])


runs = dict(sorted(runs.items(), key=lambda item: case_order(item[0])))


def median(name):
    return statistics.median(runs[name])


def spread(name):
    return f"{min(runs[name]):.1f}–{max(runs[name]):.1f}"


def case(kind, n, N, M):
    return f"{kind}/n:{n}/N:{N}/M:{M}"


def series(kind, n):
    points = []
    for name in runs:
        if name.startswith(f"{kind}/n:{n}/"):
            fields = dict(part.split(":") for part in name.split("/")[1:])
            points.append((int(fields["N"]), median(name)))
    return sorted(points)


lines = ["", "## Sparse quality table at scale (issue 20)", "",
         "Robots and targets uniform in a square whose side grows with √N (1,000 robots per 400 m × 400 m), "
         "sensing range 15 m, the paper's 9 actions, seed 1; n = 2 has M = N / 2 range sensors, n = 1 has M = N "
         "range-bearing sensors. Each case is table + algorithm from the instance, 1 thread, wall time: the median "
         f"of {len(next(iter(runs.values())))} repetitions with their min–max, each case in a process of its own "
         "(`build/bench/bench/mrtt_sparse_benchmarks --benchmark_filter=^CASE$`; the same instances come from "
         "`mrtt random-instance --density 0.00625 --max-range 15 --seed 1`). The CPU column is the same "
         "repetitions' CPU time, which leaves out the time the process waited for a core on a loaded machine.", "",
         "| case | sparse median (ms) | min–max | CPU median (ms) | dense median (ms) |", "|---|---|---|---|---|"]
for kind, label in [("sparse_table_and_greedy", "table + greedy"), ("sparse_table_and_optimal", "table + optimal (proven)")]:
    for name in runs:
        if not name.startswith(kind + "/"):
            continue
        fields = dict(part.split(":") for part in name.split("/")[1:])
        dense = name.replace("sparse_", "dense_", 1)
        dense_cell = f"{median(dense):.1f}" if dense in runs else "—"
        lines.append(f"| {label}, n = {fields['n']}, N = {fields['N']}, M = {fields['M']} | {median(name):.2f} | "
                     f"{spread(name)} | {statistics.median(cpu[name]):.2f} | {dense_cell} |")


def growth(points):
    """Least-squares slope of log(time) on log(N): the exponent of the growth."""
    xs = [math.log(N) for N, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = statistics.mean(xs), statistics.mean(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def met(ok):
    return "met" if ok else "**not met**"


targets = [
    ("n = 2, N = 1,000, M = 500: table + greedy", case("sparse_table_and_greedy", 2, 1000, 500), 5.0),
    ("n = 2, N = 10,000, M = 5,000: table + greedy", case("sparse_table_and_greedy", 2, 10000, 5000), 100.0),
    ("n = 1, N = M = 100,000: table + greedy", case("sparse_table_and_greedy", 1, 100000, 100000), 300.0),
    ("n = 2, N = 1,000, M = 500: proven optimum", case("sparse_table_and_optimal", 2, 1000, 500), 1000.0),
    ("n = 1, N = M = 10,000: proven optimum", case("sparse_table_and_optimal", 1, 10000, 10000), 200.0),
]
lines += ["", "| target | median | CPU median | target | |", "|---|---|---|---|---|"]
for label, name, limit in targets:
    value, cpu_value = median(name), statistics.median(cpu[name])
    verdict = met(value <= limit) + (" (met in CPU time)" if cpu_value <= limit < value else "")
    lines.append(f"| {label} | {value:.1f} ms ({spread(name)}) | {cpu_value:.1f} ms | ≤ {limit:g} ms | {verdict} |")
lines.append(f"| peak memory, n = 2, N = 10,000, M = 5,000 (`{command}`) | {peak_mib:.0f} MiB | | ≤ 500 MB | "
             f"{met(peak_mib * 1.048576 <= 500)} |")
slopes = {f"{k} n = {n}": growth(series(k, n)) for k in ("sparse_table_and_greedy",) for n in (1, 2)}
lines += ["", "Growth at constant density, the least-squares exponent of time in N over the table + greedy cases "
          "(1 is linear; N log N over this range fits about 1.1): "
          + ", ".join(f"n = {k[-1]}: {v:.2f}" for k, v in slopes.items())
          + f". Plot: time against N, log-log ([figures/sparse-scaling.svg](figures/sparse-scaling.svg)).", "",
          "![sparse scaling](figures/sparse-scaling.svg)", ""]

# The log-log plot.
width, height, left, bottom, top, right = 640, 420, 70, 50, 20, 180
plot = [("sparse_table_and_greedy", 2, "#1f77b4", "sparse greedy, n = 2"),
        ("sparse_table_and_greedy", 1, "#ff7f0e", "sparse greedy, n = 1"),
        ("sparse_table_and_optimal", 2, "#2ca02c", "sparse optimal, n = 2"),
        ("sparse_table_and_optimal", 1, "#d62728", "sparse optimal, n = 1"),
        ("dense_table_and_greedy", 2, "#9467bd", "dense greedy, n = 2"),
        ("dense_table_and_greedy", 1, "#8c564b", "dense greedy, n = 1")]
all_points = [p for kind, n, _, _ in plot for p in series(kind, n)]
x0, x1 = math.log10(min(N for N, _ in all_points)), math.log10(max(N for N, _ in all_points))
y0, y1 = math.floor(math.log10(min(t for _, t in all_points))), math.ceil(math.log10(max(t for _, t in all_points)))
def sx(N): return left + (math.log10(N) - x0) / (x1 - x0) * (width - left - right)
def sy(t): return height - bottom - (math.log10(t) - y0) / (y1 - y0) * (height - bottom - top)
svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="12">',
       f'<rect width="{width}" height="{height}" fill="white"/>']
for e in range(int(y0), int(y1) + 1):
    y = sy(10 ** e)
    svg.append(f'<line x1="{left}" y1="{y:.1f}" x2="{width - right}" y2="{y:.1f}" stroke="#ddd"/>')
    svg.append(f'<text x="{left - 6}" y="{y + 4:.1f}" text-anchor="end">{10 ** e:g} ms</text>')
for N in sorted({N for N, _ in all_points}):
    x = sx(N)
    svg.append(f'<line x1="{x:.1f}" y1="{top}" x2="{x:.1f}" y2="{height - bottom}" stroke="#eee"/>')
    svg.append(f'<text x="{x:.1f}" y="{height - bottom + 16}" text-anchor="middle">{N:g}</text>')
svg.append(f'<text x="{(left + width - right) / 2}" y="{height - 12}" text-anchor="middle">robots N (constant density)</text>')
for k, (kind, n, colour, label) in enumerate(plot):
    points = series(kind, n)
    if not points:
        continue
    path = " ".join(f"{sx(N):.1f},{sy(t):.1f}" for N, t in points)
    svg.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="2"/>')
    for N, t in points:
        svg.append(f'<circle cx="{sx(N):.1f}" cy="{sy(t):.1f}" r="3" fill="{colour}"/>')
    ly = top + 16 * k + 10
    svg.append(f'<line x1="{width - right + 10}" y1="{ly}" x2="{width - right + 30}" y2="{ly}" stroke="{colour}" stroke-width="2"/>')
    svg.append(f'<text x="{width - right + 35}" y="{ly + 4}">{label}</text>')
# A reference N log N line through the first n = 2 greedy point.
ref = series("sparse_table_and_greedy", 2)
if ref:
    N0, t0 = ref[0]
    Ns = [N0, max(N for N, _ in all_points)]
    pts = " ".join(f"{sx(N):.1f},{sy(t0 * N * math.log(N) / (N0 * math.log(N0))):.1f}" for N in Ns)
    svg.append(f'<polyline points="{pts}" fill="none" stroke="#999" stroke-dasharray="5,4"/>')
    ly = top + 16 * len(plot) + 10
    svg.append(f'<line x1="{width - right + 10}" y1="{ly}" x2="{width - right + 30}" y2="{ly}" stroke="#999" stroke-dasharray="5,4"/>')
    svg.append(f'<text x="{width - right + 35}" y="{ly + 4}">∝ N log N</text>')
svg.append("</svg>")
open("docs/figures/sparse-scaling.svg", "w").write("\n".join(svg) + "\n")
print("\n".join(lines))
