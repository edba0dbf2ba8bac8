"""Simulate the paper's limited-sensing scenario and plot tracks and uncertainty with matplotlib.

Writes simulation.png into the current directory; without matplotlib it prints the summary only.
"""

import numpy as np

import mrtt

run = mrtt.simulate("paper-limited", steps=120)
trace = np.trace(run.covariance, axis1=2, axis2=3)  # (T+1, M)
error = np.linalg.norm(run.estimate - run.truth, axis=2)  # (T+1, M)
print(f"{run.steps} steps: final mean trace {trace[-1].mean():.4f}, final mean error {error[-1].mean():.4f} m")
assert np.isclose(trace[-1].mean(), run.summary["final_covariance_trace"])

try:
    import matplotlib

    matplotlib.use("Agg")  # files only, no display needed
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: skipping the plot")
else:
    fig, (tracks, uncertainty) = plt.subplots(1, 2, figsize=(11, 5))
    for j in range(run.truth.shape[1]):
        tracks.plot(run.truth[:, j, 0], run.truth[:, j, 1], label=f"target {j}")
        tracks.plot(run.estimate[:, j, 0], run.estimate[:, j, 1], ":", color=tracks.lines[-1].get_color())
    for i in range(run.poses.shape[1]):
        tracks.plot(run.poses[:, i, 0], run.poses[:, i, 1], color="0.6", linewidth=0.8)
    tracks.set(aspect="equal", title="truth (solid), estimate (dotted), robots (grey)", xlabel="x [m]", ylabel="y [m]")
    tracks.legend()
    uncertainty.plot(run.time, trace)
    uncertainty.set(yscale="log", title="covariance trace per target", xlabel="t [s]", ylabel="tr P [m²]")
    fig.tight_layout()
    fig.savefig("simulation.png", dpi=100)
    print("wrote simulation.png")
