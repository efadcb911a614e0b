#!/usr/bin/env python3
"""Where a kernel's warps wait, from benchmarks/gpu_kernel_stalls.sh's files of one tree.

    benchmarks/ncu_stalls.py <tree>_source.csv [<tree>_raw.csv] [--top 20]

Prints the average cycles a warp spends per issued instruction in each stall reason (from the raw
page: smsp__average_warps_issue_stalled_<reason>_per_issue_active), then the SASS instructions
with the most stall samples (the instruction that waits, not the one it waits for) with their
share of all samples and how often they ran. Standard library only; .gz files are read too.
"""
import argparse

from ncu_summary import read_rows as rows


def number(text):
    try:
        return float(text.replace(',', ''))
    except ValueError:
        return 0.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('source')
    parser.add_argument('raw', nargs='?')
    parser.add_argument('--top', type=int, default=20)
    args = parser.parse_args()

    if args.raw:
        table = rows(args.raw)
        values, units = dict(zip(table[0], table[2])), dict(zip(table[0], table[1]))
        prefix, suffix = 'smsp__average_warps_issue_stalled_', '_per_issue_active.ratio'
        reasons = {k[len(prefix):-len(suffix)]: number(v) for k, v in values.items()
                   if k.startswith(prefix) and k.endswith(suffix)}
        print(f"kernel: {values.get('Kernel Name', '?')[:100]}")
        duration = 'gpu__time_duration.sum'
        print(f"duration: {values.get(duration, '?')} {units.get(duration, '')}")
        print('stall reason: warp cycles per issued instruction')
        for name, cycles in sorted(reasons.items(), key=lambda kv: -kv[1]):
            if cycles >= 0.05:
                print(f'  {name:24s} {cycles:7.2f}')

    table = rows(args.source)
    header = next(r for r in table if 'Address' in r and 'Source' in r)
    data = table[table.index(header) + 1:]
    source = header.index('Source')
    samples = header.index('Warp Stall Sampling (All Samples)')
    executed = header.index('Instructions Executed')
    listed = [(int(number(r[samples])), k, r[source].strip(), int(number(r[executed])))
              for k, r in enumerate(data) if len(r) > max(samples, executed)]
    total = sum(s for s, *_ in listed) or 1
    print(f'{len(listed)} instructions, {total} stall samples; the {args.top} with the most:')
    for count, index, text, runs in sorted(listed, reverse=True)[:args.top]:
        print(f'  {100 * count / total:5.1f} %  #{index:<5d} executed {runs:8d}  {text[:80]}')


if __name__ == '__main__':
    main()
