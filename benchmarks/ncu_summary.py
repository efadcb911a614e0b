#!/usr/bin/env python3
"""Summarises an Nsight Compute CSV (`ncu --csv --page details`, as the `profile` stage of
scripts/gpu_build_and_test.sh writes it) per kernel launch, and per kernel over its launches.

    benchmarks/ncu_summary.py <ncu csv, or .csv.gz> [--launches <summary csv>] [--peak-tb-s 3.35]

Prints a Markdown table: each kernel's mean duration, DRAM throughput (TB/s, and its fraction of
--peak-tb-s: 3.35 for the H100, 4.8 for the H200), L1 and L2 hit rates, achieved and theoretical
occupancy, registers per thread. --launches writes one row per launch. Standard library only.
e.g. benchmarks/ncu_summary.py docs/gpu/h100_ncu_die2d_60000_2026-12-22.csv.gz
"""
import argparse
import collections
import csv
import gzip
import re
import statistics

COLUMNS = {  # summary column: ncu metric name (units as ncu writes them in --csv)
    'duration_ns': 'Duration',
    'dram_percent_of_peak': 'DRAM Throughput',
    'memory_throughput_byte_s': 'Memory Throughput byte/s',
    'achieved_occupancy_percent': 'Achieved Occupancy',
    'theoretical_occupancy_percent': 'Theoretical Occupancy',
    'registers': 'Registers Per Thread',
    'l1_hit_percent': 'L1/TEX Hit Rate',
    'l2_hit_percent': 'L2 Hit Rate',
}

# The names a reader knows: the pfdem kernel, or CUB's kernel without its template arguments.
KNOWN = re.compile(r'(contact_forces|gather_and_integrate|check_state|fill_neighbours|count_neighbours|'
                   r'link_mirrors|pair_items|cell_keys|cell_ranges|position_of_id|set_reference|motion_only|'
                   r'diagnostics|sum_partials|Device\w+Kernel|gather)')


def read_rows(path):
    """The rows of an ncu CSV, plain or .gz (also used by ncu_stalls.py)."""
    opener = gzip.open if path.endswith('.gz') else open
    with opener(path, 'rt', newline='') as f:
        return list(csv.reader(f))


def launches(path):
    """{(launch id, kernel name, grid blocks): {metric: value}} in launch order."""
    rows = read_rows(path)
    header = next(i for i, r in enumerate(rows) if r and r[0] == 'ID')
    names = rows[header]
    out = collections.OrderedDict()
    for r in rows[header + 1:]:
        d = dict(zip(names, r))
        if not d.get('Metric Name'):
            continue
        key = (int(d['ID']), d['Kernel Name'], int(d['Grid Size'].strip('()').split(',')[0]))
        metric = d['Metric Name'] + (' byte/s' if d['Metric Unit'] == 'byte/s' else '')
        value = d['Metric Value'].replace(',', '')
        try:
            out.setdefault(key, {})[metric] = float(value)
        except ValueError:
            out.setdefault(key, {})[metric] = value
    return out


def short_name(kernel):
    m = KNOWN.search(kernel)
    return m.group(1) if m else kernel.split('(')[0][-40:]


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('csv')
    p.add_argument('--launches', help='write one row per launch to this CSV')
    p.add_argument('--peak-tb-s', type=float, default=3.35, help='DRAM peak for the TB/s column')
    a = p.parse_args()
    data = launches(a.csv)
    if a.launches:
        with open(a.launches, 'w', newline='') as f:
            w = csv.writer(f)
            w.writerow(['launch', 'kernel', 'grid_blocks', *COLUMNS])
            for (i, kernel, grid), m in data.items():
                w.writerow([i, short_name(kernel), grid, *(m.get(metric, '') for metric in COLUMNS.values())])
    groups = collections.OrderedDict()
    for (i, kernel, grid), m in data.items():
        groups.setdefault((short_name(kernel), grid), []).append(m)
    print(f'| kernel | blocks | launches | duration | DRAM TB/s (of {a.peak_tb_s}) '
          '| L1 hit | L2 hit | occupancy achieved / theoretical | registers |')
    print('|---|---|---|---|---|---|---|---|---|')
    for (name, grid), ms in groups.items():
        def mean(metric):
            values = [m[metric] for m in ms if isinstance(m.get(metric), float)]
            return statistics.mean(values) if values else float('nan')
        rate = mean('Memory Throughput byte/s') / 1e12
        print(f"| `{name}` | {grid} | {len(ms)} | {mean('Duration') / 1e3:.1f} µs "
              f"| {rate:.2f} ({100 * rate / a.peak_tb_s:.0f} %) | {mean('L1/TEX Hit Rate'):.0f} % | {mean('L2 Hit Rate'):.0f} % "
              f"| {mean('Achieved Occupancy'):.0f} / {mean('Theoretical Occupancy'):.0f} % | {mean('Registers Per Thread'):.0f} |")


if __name__ == '__main__':
    main()
