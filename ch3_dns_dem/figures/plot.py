#!/usr/bin/env python3
"""Figures of thesis ch. 3 (DNS of the square duct) from a ch3_dns_dem run folder.

    python3 ch3_dns_dem/figures/plot.py RUN_FOLDER [RUN_FOLDER ...]

An `mms` run gives fig3_1.png; a `duct_single_phase` run gives fig3_2b.png (mean secondary flow),
fig3_3.png (two-point correlations R_ww), fig3_4.png … fig3_7.png (quadrant-averaged profiles of
U, u_rms, V, v_rms at five z/h, normalised by the centreline velocity u_c as in the thesis) and
history.png (transition to turbulence), and fig3_wall_units.png: the wall-bisector profile (z/h = 0.5)
in wall units against the law of the wall, the comparison Gavrilakis (1992) makes with plane
channel data (its numbers are printed). The instantaneous field of Fig. 3.2a is vtk/flow.pvd (open
it in ParaView). PNGs go to RUN_FOLDER/figures/.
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


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    data = np.array([[float(x) if x not in ("", "nan") else np.nan for x in r] for r in rows[1:]])
    return {name: data[:, i] for i, name in enumerate(rows[0])}


def plot_mms(run, out):
    d = read(os.path.join(run, "series", "mms.csv"))
    fig, axes = plt.subplots(1, 2, figsize=(9, 4))
    for ax, key, title in zip(axes, ["convection_error_m_s2", "divergence_error_1_s"],
                              ["convective operator", "divergence operator"]):
        h, e = d["h_m"], d[key]
        ax.loglog(h, e, "o-", label="second order (this code)")
        ax.loglog(h, e[-1] * (h / h[-1]) ** 2, "k--", lw=0.8, label="slope 2")
        ax.set_xlabel("mesh size h [m]")
        ax.set_ylabel("L-inf error")
        ax.set_title(title)
        ax.legend()
    fig.suptitle("Fig. 3.1: errors vs mesh size (manufactured solution)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig3_1.png"), dpi=120)


def centreline_velocity(sec):
    y, z, U = sec["y_m"], sec["z_m"], sec["U_m_s"]
    h = y.max() + y.min()
    near = np.hypot(y - h / 2, z - h / 2)
    return U[near <= near.min() * (1 + 1e-9)].mean(), h


def plot_duct(run, out):
    sec = read(os.path.join(run, "series", "secondary_flow.csv"))
    uc, h = centreline_velocity(sec)
    ny = len(np.unique(sec["y_m"]))
    shape = (-1, ny)  # rows: z, columns: y
    Y, Z = sec["y_m"].reshape(shape) / h, sec["z_m"].reshape(shape) / h
    U, V, W = (sec[k].reshape(shape) for k in ("U_m_s", "V_m_s", "W_m_s"))
    fig, ax = plt.subplots(figsize=(5.5, 5))
    cs = ax.contourf(Y, Z, U / uc, levels=20, cmap="viridis")
    step = max(1, ny // 20)
    ax.quiver(Y[::step, ::step], Z[::step, ::step], V[::step, ::step], W[::step, ::step],
              color="w", scale=None)
    fig.colorbar(cs, label="U / u_c")
    ax.set_aspect("equal")
    ax.set_xlabel("y / h")
    ax.set_ylabel("z / h")
    ax.set_title("Fig. 3.2b: mean secondary flow (quadrant-averaged)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig3_2b.png"), dpi=120)

    tp = read(os.path.join(run, "series", "two_point.csv"))
    fig, ax = plt.subplots(figsize=(6, 4))
    for k in tp:
        if k.startswith("R_ww"):
            ax.plot(tp["dx_over_h"], tp[k], label=k.replace("R_ww_", "").replace("_", " "))
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("dx / h")
    ax.set_ylabel("R_ww")
    ax.set_title("Fig. 3.3: streamwise two-point correlations")
    ax.legend(fontsize=7, ncol=3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig3_3.png"), dpi=120)

    profiles = sorted(glob.glob(os.path.join(run, "series", "profiles_z*.csv")))
    panels = [("fig3_4.png", "U_m_s", "U / u_c", "mean streamwise velocity"),
              ("fig3_5.png", "u_rms_m_s", "u_rms / u_c", "rms of streamwise velocity"),
              ("fig3_6.png", "V_m_s", "V / u_c", "mean lateral velocity"),
              ("fig3_7.png", "v_rms_m_s", "v_rms / u_c", "rms of lateral velocity")]
    number = {"fig3_4.png": "3.4", "fig3_5.png": "3.5", "fig3_6.png": "3.6", "fig3_7.png": "3.7"}
    for name, key, label, title in panels:
        fig, axes = plt.subplots(1, len(profiles), figsize=(3 * len(profiles), 3.5), sharey=True)
        axes = np.atleast_1d(axes)
        for ax, path in zip(axes, profiles):
            p = read(path)
            ax.plot(p["y_over_h"], p[key] / uc, "-")
            ax.set_title("z/h = %.2f" % p["z_over_h"][0])
            ax.set_xlabel("y / h")
        axes[0].set_ylabel(label)
        fig.suptitle("Fig. %s: quadrant-averaged %s (this DNS)" % (number[name], title))
        fig.tight_layout()
        fig.savefig(os.path.join(out, name), dpi=120)

    bisector = [path for path in profiles if abs(read(path)["z_over_h"][0] - 0.5) < 1e-6]
    if bisector:
        plot_wall_units(read(bisector[0]), read_case_viscosity(run), out)

    hist = read(os.path.join(run, "series", "history.csv"))
    fig, axes = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    axes[0].plot(hist["t_s"], hist["bulk_velocity_m_s"])
    axes[0].set_ylabel("U_b [m/s]")
    axes[1].plot(hist["t_s"], hist["u_tau_wall_m_s"])
    axes[1].set_ylabel("u_tau (wall) [m/s]")
    axes[2].semilogy(hist["t_s"], hist["dt_s"])
    axes[2].set_ylabel("dt [s]")
    axes[2].set_xlabel("t [s]")
    fig.suptitle("Transition of the perturbed laminar duct flow (Re_tau = 300)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "history.png"), dpi=120)


def read_case_viscosity(run):
    """Kinematic viscosity [m²/s] from the run's case.toml ([fluid] viscosity)."""
    with open(os.path.join(run, "case.toml"), "rb") as f:
        return tomllib.load(f)["fluid"]["viscosity"]


def plot_wall_units(p, nu, out):
    """Wall-bisector profile in wall units of the local wall shear (U = a y + b y² fitted through
    the wall and the first three cells), against U+ = y+ and the log law 2.5 ln y+ + 5.5."""
    y, U = p["y_m"], p["U_m_s"]
    slope = np.linalg.lstsq(np.vstack([y[:3], y[:3] ** 2]).T, U[:3], rcond=None)[0][0]
    u_tau = np.sqrt(nu * slope)
    yp = y * u_tau / nu
    rms = {k: p[k + "_rms_m_s"] / u_tau for k in "uvw"}
    peak = int(np.argmax(rms["u"]))
    print("wall bisector: local u_tau %.5f m/s, peak u_rms+ %.2f at y+ %.1f, U+ at y+ = 100: %.2f "
          "(log law %.2f)" % (u_tau, rms["u"][peak], yp[peak], np.interp(100, yp, U / u_tau),
                              2.5 * np.log(100) + 5.5))
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    axes[0].semilogx(yp, U / u_tau, "-", label="this DNS, z/h = 0.5")
    axes[0].semilogx(yp[yp < 12], yp[yp < 12], "k:", label="U+ = y+")
    axes[0].semilogx(yp[yp > 20], 2.5 * np.log(yp[yp > 20]) + 5.5, "k--", label="2.5 ln y+ + 5.5")
    axes[0].set_xlabel("y+")
    axes[0].set_ylabel("U+")
    axes[0].legend()
    for k, label in zip("uvw", ["u_rms+ (streamwise)", "v_rms+ (wall-normal)", "w_rms+ (spanwise)"]):
        axes[1].plot(yp, rms[k], label=label)
    axes[1].set_xlabel("y+")
    axes[1].set_ylabel("rms / u_tau")
    axes[1].legend()
    fig.suptitle("Wall bisector in wall units (local u_tau = %.4f m/s)" % u_tau)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig3_wall_units.png"), dpi=120)


def main(runs):
    for run in runs:
        out = os.path.join(run, "figures")
        os.makedirs(out, exist_ok=True)
        if os.path.exists(os.path.join(run, "series", "mms.csv")):
            plot_mms(run, out)
        if os.path.exists(os.path.join(run, "series", "secondary_flow.csv")):
            plot_duct(run, out)
        print("figures in", out)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
