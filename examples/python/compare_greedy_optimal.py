"""Greedy against the exact optimum over random planning steps, as in the paper's Fig. 9."""

import statistics

import mrtt

rows = mrtt.compare(team_size=2, targets=range(1, 7), trials=10, algorithms=["greedy", "optimal"], threads=2)

value = {(r["targets"], r["trial"], r["algorithm"]): r["value"] for r in rows}
print(" M  mean greedy  mean optimal  worst greedy/optimal")
for m in range(1, 7):
    greedy = [value[m, t, "greedy"] for t in range(10)]
    optimal = [value[m, t, "optimal"] for t in range(10)]
    worst = min(g / o for g, o in zip(greedy, optimal))
    print(f"{m:2d}  {statistics.mean(greedy):11.4f}  {statistics.mean(optimal):12.4f}  {worst:20.4f}")
    assert 1 / 3 <= worst <= 1 + 1e-12  # Algorithm 2's guarantee

try:
    frame = mrtt.compare_frame(team_size=2, targets=range(1, 7), trials=10, algorithms=["greedy", "optimal"])
except ImportError:
    print("pandas is not installed: skipping the DataFrame view")
else:
    print(frame.pivot_table(index="targets", columns="algorithm", values="value", aggfunc="mean"))
