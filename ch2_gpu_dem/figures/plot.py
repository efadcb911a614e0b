#!/usr/bin/env python3
"""Figures of thesis chapter 2 from a ch2_gpu_dem run folder.

    python3 ch2_gpu_dem/figures/plot.py RUN_FOLDER

Writes into RUN_FOLDER/figures/:
  <run.figure>.png                particle snapshots at the thesis times (fig2_9 for die2d_6000,
                                  table2_4 for die2d_60000, fig2_10 for die3d_20000 seen along z)
                                  with the walls at their current place
  <run.figure>_die_fill.png       mass of each species inside the die vs time
  table2_speedup.png              wall time per step of each simulator at each moment (if measured)
  run_rate.png                    wall time per step along the run, and the contacts, with the
                                  fit wall time per step = a + b × contacts (printed too, with the
                                  fits of each half of the run)
"""
import csv
import math
import pathlib
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


COLOURS = ["tab:orange", "tab:blue", "tab:green", "tab:red"]  # by species type


def colour(case, name):
    return COLOURS[case["species"][name]["type"] % len(COLOURS)]


def species_names(case):
    return sorted(case["species"], key=lambda n: case["species"][n]["type"])


def plot_snapshots(run, case, dim, figname):
    index = read_csv(run / "series" / "snapshots.csv")
    if not index:
        return None
    times, ids = index["t_s"], [int(i) for i in index["index"]]
    names = species_names(case)
    cols = 4 if len(ids) > 4 else len(ids)
    rows = (len(ids) + cols - 1) // cols
    lo, hi = case["domain"]["lo"], case["domain"]["hi"]
    aspect = (hi[1] - lo[1]) / (hi[0] - lo[0])
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 4.2 * aspect * rows + 1.0),
                             squeeze=False, layout="constrained")
    for ax in axes.flat:
        ax.set_visible(False)
    for ax, t, i in zip(axes.flat, times, ids):
        ax.set_visible(True)
        snap = read_csv(run / "series" / f"snapshot_{i:04d}.csv")
        # In 3D draw the small particles first so the large ones stay visible (view along z).
        order = sorted(range(len(snap["x_m"])), key=lambda k: -snap["r_m"][k]) if dim == 3 else range(len(snap["x_m"]))
        order = list(order)[::-1] if dim == 3 else list(order)
        xy = [(snap["x_m"][k] * 1e3, snap["y_m"][k] * 1e3) for k in order]
        d = [2e3 * snap["r_m"][k] for k in order]
        c = [COLOURS[int(snap["type"][k]) % len(COLOURS)] for k in order]
        ax.add_collection(EllipseCollection(d, d, 0, units="xy", offsets=xy, transOffset=ax.transData,
                                            facecolors=c, edgecolors="none"))
        walls = run / "series" / f"walls_{i:04d}.csv"
        if walls.exists():
            w = read_csv(walls)
            for x0, y0, x1, y1 in zip(w["x0_m"], w["y0_m"], w["x1_m"], w["y1_m"]):
                ax.plot([x0 * 1e3, x1 * 1e3], [y0 * 1e3, y1 * 1e3], color="k", lw=1.0)
        ax.set_xlim(lo[0] * 1e3, hi[0] * 1e3)
        ax.set_ylim(lo[1] * 1e3, hi[1] * 1e3)
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:.4f} s", fontsize=10)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
    handles = [plt.Line2D([], [], ls="", marker="o", color=colour(case, n), label=n) for n in names]
    axes.flat[0].legend(handles=handles, loc="upper left", ncols=len(handles), fontsize=8)
    fig.suptitle(f"{figname}: particle distributions ({'x–y view' if dim == 3 else '2D'})\n{run.resolve().name}",
                 fontsize=10)
    out = run / "figures" / f"{figname}.png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def plot_die_fill(run, case, figname):
    data = read_csv(run / "series" / "die_fill.csv")
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for name in species_names(case):
        total = data[f"mass_total_{name}_kg"][0]
        ax.plot(data["t_s"], [m / total for m in data[f"mass_in_die_{name}_kg"]], label=name,
                color=colour(case, name))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("mass in the die / mass of the species")
    ax.set_title(f"Die filling ({run.resolve().name})")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    out = run / "figures" / f"{figname}_die_fill.png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def plot_speedup(run):
    path = run / "series" / "speedup.csv"
    if not path.exists():
        return None
    data = read_csv(path)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    moments = data["moment_s"]
    xs = range(len(moments))
    sims = [("cpu_wall_s", "cpu")] + [(k, k[:-7].replace("_", "-")) for k in data if k.endswith("_wall_s") and k != "cpu_wall_s"]
    width = 0.8 / len(sims)
    # cpu and cpu-mt may be timed over fewer steps (--bench-cpu-steps) than gpu: compare per step.
    cpu_steps = data.get("cpu_steps", data["steps"])
    timed = []
    for n, (key, label) in enumerate(sims):
        steps = data["steps"] if key == "gpu_wall_s" else cpu_steps
        per_step = [w / s for w, s in zip(data[key], steps)]
        timed += [p for p in per_step if p > 0]
        ax.bar([x + n * width for x in xs], per_step, width, label=label)
    if timed:  # whole decades, so that both ends of the axis are labelled
        ax.set_ylim(10 ** math.floor(math.log10(min(timed))), 10 ** math.ceil(math.log10(max(timed))))
    ax.set_xticks([x + 0.4 - width / 2 for x in xs], [f"{m:.4g} s" for m in moments])
    ax.set_yscale("log")
    ax.set_ylabel("wall time per step (s)")
    ax.set_title("Tables 2.3/2.4/2.6: wall time per step per simulator", pad=24)
    # Above the axes: inside, it would cover the tallest (cpu) bars.
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=len(sims), frameon=False)
    fig.tight_layout()
    out = run / "figures" / "table2_speedup.png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def step_cost_fit(contacts, per_step):
    """Least squares per_step ≈ a + b × contacts over the intervals (None below 4 intervals or
    without a spread of contacts): a the step without contacts, b the cost of one contact."""
    if len(contacts) < 4 or max(contacts) == min(contacts):
        return None
    x, y = np.asarray(contacts, float), np.asarray(per_step, float)
    slope, intercept = np.polyfit(x, y, 1)
    relative = (intercept + slope * x - y) / y
    return intercept, slope, np.corrcoef(x, y)[0, 1], np.sqrt(np.mean(relative ** 2))


def describe_fit(fit):
    intercept, slope, correlation, scatter = fit
    sign = "+" if slope >= 0 else "−"
    return (f"wall time per step ≈ {intercept:.3g} µs {sign} {abs(slope) * 1e3:.3g} ns × contacts "
            f"(correlation {correlation:.2f}, rms scatter {100 * scatter:.0f} %)")


def plot_run_rate(run):
    """Wall time per step between rows of history.csv (rebuilds, outputs and the speed-up timings
    inside each interval included), beside the contact count: where a run slows down, and whether
    the contacts explain it, with the least-squares line a + b × contacts (step_cost_fit). A
    restart starts its wall clock and rebuild count afresh; the interval across it is left out."""
    data = read_csv(run / "series" / "history.csv")
    if len(data.get("t_s", [])) < 3:
        return None
    t, step, wall = data["t_s"], data["step"], data["wall_time_s"]
    timed = run / "series" / "speedup.csv"  # the intervals that hold a speed-up timing spike
    moments = read_csv(timed).get("moment_s", []) if timed.exists() else []
    # (mid time, µs per step, mean contacts of its two rows, holds a speed-up timing)
    intervals = [(0.5 * (t[k] + t[k - 1]), (wall[k] - wall[k - 1]) / (step[k] - step[k - 1]) * 1e6,
                  0.5 * (data["contacts"][k] + data["contacts"][k - 1]),
                  any(t[k - 1] <= m <= t[k] for m in moments))
                 for k in range(1, len(t)) if step[k] > step[k - 1] and wall[k] > wall[k - 1]]
    fitted = [i for i in intervals if not i[3]]

    def fit_of(part):
        return step_cost_fit([i[2] for i in part], [i[1] for i in part])

    fit = fit_of(fitted)  # written on the figure; printed with each half's
    half = len(fitted) // 2
    for label, part in (("whole run", fitted), ("first half", fitted[:half]),
                        ("second half", fitted[half:])):
        if part_fit := fit_of(part):
            print(f"run rate, {label} (t {part[0][0]:.4g}–{part[-1][0]:.4g} s, speed-up "
                  f"timings left out): {describe_fit(part_fit)}")
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot([i[0] for i in intervals], [i[1] for i in intervals], ".-", color="tab:red",
            label="wall time per step")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("wall time per step (µs)", color="tab:red")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    for n, moment in enumerate(moments):
        ax.axvline(moment, color="grey", ls=":", lw=1, label="speed-up timing" if n == 0 else None)
    ax.legend(loc="upper left", frameon=False)
    contacts = ax.twinx()
    contacts.plot(t, data["contacts"], color="tab:blue", lw=0.8)
    contacts.set_ylabel("particle-particle contacts", color="tab:blue")
    contacts.set_ylim(bottom=0)
    ax.set_title(f"Run rate ({run.resolve().name})")
    if fit:
        ax.text(0.01, 0.01, describe_fit(fit), transform=ax.transAxes, fontsize=7.5,
                va="bottom")
    fig.tight_layout()
    out = run / "figures" / "run_rate.png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = pathlib.Path(sys.argv[1])
    with open(run / "case.toml", "rb") as f:
        case = tomllib.load(f)
    dim = len(case["domain"]["lo"])
    figname = case["run"]["figure"]
    (run / "figures").mkdir(exist_ok=True)
    for out in (plot_snapshots(run, case, dim, figname), plot_die_fill(run, case, figname),
                plot_speedup(run), plot_run_rate(run)):
        if out:
            print(f"wrote {out}")


if __name__ == "__main__":
    main()
