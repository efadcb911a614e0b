#!/usr/bin/env python3
"""Figures of a ch5_pibm run folder, named after the thesis figures (DESIGN §1).

    /usr/bin/python3 ch5_pibm/figures/plot.py RUN_FOLDER

RUN_FOLDER is what `--out` named; the study is read from its case.toml. Every run also gets
fig5_1.png (the D3Q15 velocity set, Eq. 5.1) and fig5_2.png (the PIBM stencils, Eq. 5.5, 5.11).
  single_particle:  fig5_3.png (height and vertical velocity vs t, four sizes, Stokes' law),
                    fig5_4.png (the d = 100 um particle over the v_f contours of the mid slice),
                    table5_2.png (Table 5.2: Stokes, thesis, ours)
  sediment_2d:      fig5_5.png, fig5_6.png (discs over the fluid speed at the snapshot times)
  sediment_3d:      fig5_7.png (t = 0), fig5_8.png (next four snapshots), fig5_9.png (vertical
                    velocity vs x), fig5_10.png (mid-slice fluid velocity), fig5_11.png (30 x 30
                    bottom map of the mean vertical velocity), fig5_12.png (later snapshots)
  porosity:         fig5_13.png (lowest particle centre vs t, three porosities)
  cost_scaling:     fig5_14.png (seconds per step vs particle number, PIBM share, IBM vs PIBM)
  hybrid_obstacles: fig5_15.png (particles and obstacles at the snapshot times)
A figure whose snapshots the run did not reach (quick mode) is skipped with a message.
"""
import csv
import glob
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    names = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:]]) if len(rows) > 1 else np.zeros((0, len(names)))
    return {n: data[:, i] for i, n in enumerate(names)}


def case(folder):
    with open(os.path.join(folder, "case.toml"), "rb") as f:
        return tomllib.load(f)


def snapshots(run):
    """[(time, index)] of the run's snapshot files."""
    path = os.path.join(run, "series", "snapshots.csv")
    if not os.path.exists(path):
        return []
    s = read_csv(path)
    return [(t, int(i)) for t, i in zip(s["t_s"], s["index"])]


def snapshot(run, index):
    return read_csv(os.path.join(run, "series", "snapshot_%04d.csv" % index))


def slice_(run, index):
    return read_csv(os.path.join(run, "series", "slice_%04d.csv" % index))


def save(fig, folder, name):
    out = os.path.join(folder, "figures")
    os.makedirs(out, exist_ok=True)
    fig.savefig(os.path.join(out, name), dpi=120, bbox_inches="tight")
    plt.close(fig)
    print("wrote", os.path.join(out, name))


def panels(n):
    fig, axes = plt.subplots(1, n, figsize=(3.8 * n, 3.6), squeeze=False, layout="constrained")
    return fig, axes[0]


def grid_field(s, xa, ya, va):
    x, y = np.unique(s[xa]), np.unique(s[ya])
    return x, y, s[va].reshape(len(y), len(x))


# --- Fig. 5.1, 5.2: the model -----------------------------------------------------------------
def fig5_1(folder):
    e = [(0, 0, 0), (1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    e += [(sx, sy, sz) for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)]
    fig = plt.figure(figsize=(4.5, 4.5))
    ax = fig.add_subplot(projection="3d")
    for k, (x, y, z) in enumerate(e):
        ax.quiver(0, 0, 0, x, y, z, color="C0" if k < 7 else "C1", arrow_length_ratio=0.12)
        if k:
            ax.text(1.1 * x, 1.1 * y, 1.1 * z, str(k), fontsize=8)
    ax.set_title("Fig. 5.1: D3Q15, w = 2/9, 1/9 (axes), 1/72 (corners)")
    ax.set_xlabel("x"), ax.set_ylabel("y"), ax.set_zlabel("z")
    save(fig, folder, "fig5_1.png")


def fig5_2(folder):
    fig, ax = plt.subplots(figsize=(5, 6))
    nodes = np.arange(0, 8)
    xx, yy = np.meshgrid(nodes, nodes)
    ax.plot(xx, yy, "k.", ms=4)
    rng = np.random.default_rng(2)
    p = rng.uniform(1.5, 5.5, size=(30, 2))
    ax.scatter(p[:, 0], p[:, 1], s=40, c="C3", label="PIBM particles (one point each)")
    X = np.array([3.3, 3.6])
    near = np.round(X).astype(int)
    lx, ly = np.meshgrid(near[0] + np.arange(-1, 2), near[1] + np.arange(-1, 2))
    ax.plot(lx.ravel(), ly.ravel(), "s", mfc="none", mec="C0", ms=11, label="3 x 3 Lagrange nodes (Eq. 5.5)")
    first = np.floor(X).astype(int) - 1
    dx, dy = np.meshgrid(first[0] + np.arange(4), first[1] + np.arange(4))
    ax.plot(dx.ravel(), dy.ravel(), "o", mfc="none", mec="C2", ms=16, label="4 x 4 cosine-delta nodes (Eq. 5.11)")
    ax.plot(*X, "*", c="k", ms=14, label="X_l")
    ax.set_aspect("equal")
    ax.set_title("Fig. 5.2: PIBM, interpolation and spreading stencils")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=2, fontsize=7)  # below: off the nodes
    fig.tight_layout()
    save(fig, folder, "fig5_2.png")


# --- single_particle ----------------------------------------------------------------------------
def single_particle(folder, c):
    runs = [r["name"] for r in c.get("runs", [])]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for name in runs:
        path = os.path.join(folder, name, "series", "particles.csv")
        if not os.path.exists(path):
            continue
        p = read_csv(path)
        rc = case(os.path.join(folder, name))
        d = rc["particles"][0]["diameter"]
        label = "%s: d = %g um, tau = %g" % (name, d * 1e6, rc["lattice"]["tau"])
        a.plot(p["t_s"], p["z_m"] * 100, label=label)
        line, = b.plot(p["t_s"], p["w_m_s"] * 100, label=label)
        vs = (rc["particles"][0]["density"] - rc["fluid"]["density"]) * d * d * 9.8 / (18 * rc["fluid"]["viscosity"])
        b.axhline(-vs * 100, color=line.get_color(), ls=":", lw=1)
    a.set_xlabel("t (s)"), a.set_ylabel("z (cm)"), a.set_title("Fig. 5.3a: height")
    b.set_xlabel("t (s)"), b.set_ylabel("w (cm/s)"), b.set_title("Fig. 5.3b: velocity (dotted: Stokes Eq. 5.13)")
    a.legend(fontsize=7)
    save(fig, folder, "fig5_3.png")

    run = os.path.join(folder, "d100")
    snaps = snapshots(run)
    if snaps:
        fig, axes = panels(min(4, len(snaps)))
        for ax, (t, i) in zip(axes, snaps[:4]):
            s = slice_(run, i)
            x, z, w = grid_field(s, "x_m", "z_m", "w_m_s")
            lim = max(np.abs(w).max() * 100, 1e-12)
            m = ax.pcolormesh(x * 100, z * 100, w * 100, shading="auto", cmap="RdBu_r", vmin=-lim, vmax=lim)
            fig.colorbar(m, ax=ax, label="v_f (cm/s)")
            q = snapshot(run, i)
            ax.plot(q["x_m"] * 100, q["z_m"] * 100, "ko", ms=4)
            ax.set_title("t = %.1f s" % t), ax.set_xlabel("x (cm)"), ax.set_ylabel("z (cm)")
            ax.set_aspect("equal")
        fig.suptitle("Fig. 5.4: d = 100 um particle, vertical fluid velocity on the mid slice")
        save(fig, folder, "fig5_4.png")

    path = os.path.join(folder, "series", "table5_2.csv")
    if os.path.exists(path):
        t = read_csv(path)
        fig, ax = plt.subplots(figsize=(6, 3.5))
        k = np.arange(len(t["h_over_d"]))
        ax.bar(k - 0.25, t["stokes_m_s"] * 100, 0.25, label="Stokes Eq. 5.13")
        ax.bar(k, t["thesis_m_s"] * 100, 0.25, label="thesis PIBM")
        ax.bar(k + 0.25, t["pibm_m_s"] * 100, 0.25, label="this code")
        ax.set_xticks(k, ["h/d=%.3g\ntau=%.3g" % (h, tau) for h, tau in zip(t["h_over_d"], t["tau"])], fontsize=7)
        ax.set_yscale("log"), ax.set_ylabel("settling velocity (cm/s)"), ax.legend(fontsize=7)
        ax.set_title("Table 5.2")
        save(fig, folder, "table5_2.png")


# --- sediment 2D -------------------------------------------------------------------------------
def sediment_2d(folder):
    snaps = snapshots(folder)
    for name, part in (("fig5_5.png", snaps[0:4]), ("fig5_6.png", snaps[4:8])):
        if not part:
            print("skipped", name, "(the run did not reach its snapshot times)")
            continue
        fig, axes = panels(len(part))
        for ax, (t, i) in zip(axes, part):
            s = slice_(folder, i)
            x, y, u = grid_field(s, "x_m", "y_m", "u_m_s")
            _, _, v = grid_field(s, "x_m", "y_m", "v_m_s")
            m = ax.pcolormesh(x * 100, y * 100, np.hypot(u, v) * 100, shading="auto", cmap="viridis")
            q = snapshot(folder, i)
            ax.scatter(q["x_m"] * 100, q["y_m"] * 100, s=0.3, c="w")
            ax.set_aspect("equal"), ax.set_title("t = %.1f s" % t)
            fig.colorbar(m, ax=ax, label="|u_f| (cm/s)", fraction=0.046)
        fig.suptitle(("Fig. 5.5" if name == "fig5_5.png" else "Fig. 5.6") + ": 2D sedimentation, discs over the fluid speed")
        save(fig, folder, name)


# --- sediment 3D -------------------------------------------------------------------------------
def scatter3d(fig, pos, q, title, obstacles=None):
    ax = fig.add_subplot(pos, projection="3d")
    move = q["kind"] == 0
    lim = max(np.abs(q["w_m_s"][move]).max(), 1e-30)  # blue sinks, red rises, white at rest
    ax.scatter(q["x_m"][move] * 100, q["y_m"][move] * 100, q["z_m"][move] * 100, s=0.5, c=q["w_m_s"][move],
               cmap="coolwarm", vmin=-lim, vmax=lim)
    fixed = q["kind"] > 0
    if fixed.any():
        ax.scatter(q["x_m"][fixed] * 100, q["y_m"][fixed] * 100, q["z_m"][fixed] * 100,
                   s=(q["r_m"][fixed] / q["r_m"][fixed].min()) ** 2 * 8, c="k")
    ax.set_xlim(0, 0.15), ax.set_ylim(0, 0.15), ax.set_zlim(0, 0.15)
    ax.set_title(title, fontsize=9)
    return ax


def sediment_3d(folder, hybrid=False):
    snaps = snapshots(folder)
    if not snaps:
        return
    if hybrid:
        part = snaps[1:5] or snaps[:1]
        fig = plt.figure(figsize=(3.6 * len(part), 3.6))
        for k, (t, i) in enumerate(part):
            scatter3d(fig, 100 + 10 * len(part) + k + 1, snapshot(folder, i), "t = %.2f s" % t)
        fig.suptitle("Fig. 5.15: particles with obstacles (black: 4 IBM spheres, 27 fixed PIBM points)")
        save(fig, folder, "fig5_15.png")
        return
    fig = plt.figure(figsize=(4, 4))
    scatter3d(fig, 111, snapshot(folder, snaps[0][1]), "Fig. 5.7: t = %.2f s" % snaps[0][0])
    save(fig, folder, "fig5_7.png")
    part = snaps[1:5]
    if not part:
        print("skipped fig5_8-5_11 (no snapshot after t = 0)")
        return
    fig = plt.figure(figsize=(3.6 * len(part), 3.6))
    for k, (t, i) in enumerate(part):
        scatter3d(fig, 100 + 10 * len(part) + k + 1, snapshot(folder, i), "t = %.2f s" % t)
    fig.suptitle("Fig. 5.8: positions (colour: vertical velocity)")
    save(fig, folder, "fig5_8.png")

    fig, axes = panels(len(part))
    for ax, (t, i) in zip(axes, part):
        q = snapshot(folder, i)
        move = q["kind"] == 0
        ax.scatter(q["x_m"][move] * 100, q["w_m_s"][move] * 100, s=1)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel("x (cm)"), ax.set_ylabel("w (cm/s)"), ax.set_title("t = %.2f s" % t)
    fig.suptitle("Fig. 5.9: particle deposition velocity along x")
    save(fig, folder, "fig5_9.png")

    fig, axes = panels(len(part))
    for ax, (t, i) in zip(axes, part):
        s = slice_(folder, i)
        x, z, u = grid_field(s, "x_m", "z_m", "u_m_s")
        _, _, w = grid_field(s, "x_m", "z_m", "w_m_s")
        m = ax.pcolormesh(x * 100, z * 100, np.hypot(u, w) * 100, shading="auto", cmap="viridis")
        ax.quiver(x * 100, z * 100, u, w, color="w")
        ax.set_aspect("equal"), ax.set_title("t = %.2f s" % t), ax.set_xlabel("x (cm)"), ax.set_ylabel("z (cm)")
        fig.colorbar(m, ax=ax, label="|u_f| (cm/s)", fraction=0.046)
    fig.suptitle("Fig. 5.10: fluid velocity on the mid-length slice y = L/2")
    save(fig, folder, "fig5_10.png")

    path = os.path.join(folder, "series", "bottom_map.csv")
    if os.path.exists(path):
        b = read_csv(path)
        fig, axes = panels(len(part))
        for ax, (t, i) in zip(axes, part):
            sel = np.isclose(b["t_s"], t)
            n = int(round(np.sqrt(sel.sum())))
            w = b["mean_w_m_s"][sel].reshape(n, n) * 100
            lim = max(np.nanmax(np.abs(w)), 1e-30)
            m = ax.imshow(w, origin="lower", extent=(0, 0.15, 0, 0.15), cmap="coolwarm", vmin=-lim, vmax=lim)
            ax.set_title("t = %.2f s" % t), ax.set_xlabel("x (cm)"), ax.set_ylabel("y (cm)")
            fig.colorbar(m, ax=ax, label="mean w (cm/s)", fraction=0.046)
        fig.suptitle("Fig. 5.11: mean deposition velocity over 30 x 30 squares of the floor")
        save(fig, folder, "fig5_11.png")

    late = snaps[5:]
    if late:
        fig = plt.figure(figsize=(3.6 * len(late), 3.6))
        for k, (t, i) in enumerate(late):
            scatter3d(fig, 100 + 10 * len(late) + k + 1, snapshot(folder, i), "t = %.1f s" % t)
        fig.suptitle("Fig. 5.12: later stages")
        save(fig, folder, "fig5_12.png")
    else:
        print("skipped fig5_12.png (the run did not reach the later snapshots)")


# --- porosity, cost ------------------------------------------------------------------------------
def porosity(folder, c):
    fig, ax = plt.subplots(figsize=(5, 4))
    for r in c.get("runs", []):
        path = os.path.join(folder, r["name"], "series", "summary.csv")
        if os.path.exists(path):
            s = read_csv(path)
            ax.plot(s["t_s"], s["min_height_m"] * 100, label=r["name"])
    ax.set_xlabel("t (s)"), ax.set_ylabel("minimum particle height (cm)"), ax.legend()
    ax.set_title("Fig. 5.13: initial porosity 0.719 / 0.813 / 0.888")
    save(fig, folder, "fig5_13.png")


def cost(folder):
    s = read_csv(os.path.join(folder, "series", "cost_scaling.csv"))
    n, t = s["n_particles"], s["seconds_per_step"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.plot(n, t * 1e3, "o", label="measured")
    k = np.polyfit(n, t, 1)
    r2 = 1 - np.sum((t - np.polyval(k, n)) ** 2) / np.sum((t - t.mean()) ** 2)
    a.plot(n, np.polyval(k, n) * 1e3, "-", label="line, R^2 = %.3f" % r2)
    if "cpu_seconds_per_step" in s:
        c = s["cpu_seconds_per_step"]
        kc = np.polyfit(n, c, 1)
        r2c = 1 - np.sum((c - np.polyval(kc, n)) ** 2) / np.sum((c - c.mean()) ** 2)
        a.plot(n, c * 1e3, "s", label="CPU time")
        a.plot(n, np.polyval(kc, n) * 1e3, "--", label="line, R^2 = %.4f" % r2c)
    a.set_xlabel("particles"), a.set_ylabel("ms per LBM step"), a.legend()
    a.set_title("Fig. 5.14: cost per step (no collisions)")
    b.plot(n, s["share_fluid_particle_force"] * 100, "s-")
    b.axhline(84.4, color="k", ls=":", label="thesis 84.4 % (8125, t = 30 s)")
    b.set_xlabel("particles"), b.set_ylabel("share in the PIBM coupling (%)"), b.legend()
    save(fig, folder, "fig5_14.png")
    path = os.path.join(folder, "series", "ibm_vs_pibm.csv")
    if os.path.exists(path) and len(read_csv(path)["dim"]):
        v = read_csv(path)
        fig, ax = plt.subplots(figsize=(5, 4))
        for d in (2, 3):
            sel = v["dim"] == d
            ax.bar(np.arange(sel.sum()) + (d - 2.5) * 0.4, v["coupling_speedup"][sel], 0.4,
                   label="%dD (%d points per IBM particle)" % (d, v["points_per_particle"][sel][0]))
        ax.set_yscale("log"), ax.set_ylim(bottom=1), ax.set_ylabel("IBM / PIBM coupling time"), ax.legend(fontsize=8)
        ax.set_xticks(np.arange(int((v["dim"] == 2).sum())), ["%d particles" % x for x in v["n_particles"][v["dim"] == 2]])
        ax.set_title("PIBM vs full IBM, same particles and lattice")
        save(fig, folder, "ibm_vs_pibm.png")


def main(folder):
    c = case(folder)
    study = c.get("validation", {}).get("study", "sediment")
    dim = c.get("lattice", {}).get("dim", 3)
    fig5_1(folder)
    fig5_2(folder)
    if study == "single_particle":
        single_particle(folder, c)
    elif study == "sediment" and dim == 2:
        sediment_2d(folder)
    elif study == "sediment":
        sediment_3d(folder)
    elif study == "hybrid":
        sediment_3d(folder, hybrid=True)
    elif study == "porosity":
        porosity(folder, c)
    elif study == "cost_scaling":
        cost(folder)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
