#!/usr/bin/python3
"""Work split of the DEM contact phase over 2 threads for a snapshot of a ch2 run
(docs/benchmarks.md, "DEM in the ch2 cases").

    benchmarks/dem_thread_balance.py RUN/series/snapshot_NNNN.csv TOL

The contact phase walks the half neighbour list (partners j > i, pairs with surface gap < 2 TOL)
in particle order. For the particles of the snapshot (in their order in the run) it prints the
share of the work each thread gets when the threads take equal particle counts and when they take
equal estimated work (DemSystem: particle i costs 1 + 4 x its listed pairs), and the speed-up
bound 1 / largest share. The work is taken as 1 per touching pair plus 0.05 per listed pair and
0.25 per particle (a touching pair runs the contact laws; a listed one only the distance test).
"""
import sys

import numpy as np

snapshot, tol = sys.argv[1], float(sys.argv[2])
a = np.genfromtxt(snapshot, delimiter=",", names=True)
x = np.stack([a[c] for c in ("x_m", "y_m", "z_m") if c in a.dtype.names], 1)
r = a["r_m"]
n = len(r)
listed = np.zeros(n)
touching = np.zeros(n)
for i in range(n):
    gap = np.sqrt(((x[i + 1:] - x[i]) ** 2).sum(1)) - r[i] - r[i + 1:]
    listed[i] = (gap < 2 * tol).sum()
    touching[i] = (gap < 0).sum()
work = 0.25 + touching + 0.05 * listed
estimate = np.concatenate([[0], np.cumsum(1 + 4 * listed)])


def shares(boundary):
    return work[:boundary].sum() / work.sum(), work[boundary:].sum() / work.sum()


equal = shares(n // 2)
balanced = shares(int(np.searchsorted(estimate, estimate[-1] / 2)))
print(f"{snapshot}: {n} particles, {touching.sum():.0f} contacts; equal counts: shares "
      f"{equal[0]:.2f} / {equal[1]:.2f} (bound {1 / max(equal):.2f}x); split by work: "
      f"{balanced[0]:.2f} / {balanced[1]:.2f} (bound {1 / max(balanced):.2f}x)")
