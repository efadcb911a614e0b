#!/usr/bin/env python3
"""Where the discs of one die2d_6000 snapshot are (the counts quoted in this folder's README).

    python3 count_discs.py RUN_FOLDER/series/snapshot_NNNN.csv T_SECONDS

The shoe's side walls are at x = 29 / 43 mm at t = 0.03 s and move left at 0.07 m/s; the table
is at y = 9 mm and the die spans x = 20-27 mm below it.
"""
import csv
import sys

path, t = sys.argv[1], float(sys.argv[2])
discs = [(float(r["x_m"]), float(r["y_m"]), int(float(r["type"]))) for r in csv.DictReader(open(path))]
left, right = 0.029 - 0.07 * (t - 0.03), 0.043 - 0.07 * (t - 0.03)
outside = [d for d in discs if d[1] > 0.0092 and (d[0] < left or d[0] > right)]
print(f"t = {t} s, shoe x {left * 1e3:.2f}-{right * 1e3:.2f} mm")
print(f"  in the die (y < 9 mm, 20 < x < 27 mm): {sum(1 for d in discs if d[1] < 0.009 and 0.020 < d[0] < 0.027)}")
print(f"  on the table behind the shoe (x > its right wall): {sum(1 for d in discs if d[1] > 0.009 and d[0] > right)}")
print(f"  above the table outside the shoe: {len(outside)}, light {sum(1 for d in outside if d[2] == 0)}, "
      f"higher than 12 mm {sum(1 for d in outside if d[1] > 0.012)}")
