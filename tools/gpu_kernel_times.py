#!/usr/bin/env python3
"""Time per kernel over a run, from `ncu --metrics gpu__time_duration.sum --csv`: launches,
total and share, largest first (ncu serialises launches and times them at its own clocks,
so the shares, not the totals, are what to compare with tma-bench). Used by
tools/gpu-profile."""
import collections
import csv
import sys

UNITS_US = {"nsecond": 1e-3, "ns": 1e-3, "usecond": 1.0, "us": 1.0, "msecond": 1e3, "ms": 1e3}


def main():
    rows = [r for r in csv.reader(open(sys.argv[1], encoding="utf-8")) if len(r) > 10]
    header = rows[0]
    name_at, unit_at, value_at = header.index("Kernel Name"), header.index("Metric Unit"), header.index("Metric Value")
    total_us, launches = collections.Counter(), collections.Counter()
    for r in rows[1:]:
        name = r[name_at].split("(")[0].split("<")[0].replace("void ", "").split("::")[-1]
        total_us[name] += float(r[value_at].replace(",", "")) * UNITS_US[r[unit_at]]
        launches[name] += 1
    overall = sum(total_us.values())
    for name, us in total_us.most_common():
        print("  %-28s %6d launches %12.1f us %6.1f %%" % (name, launches[name], us, 100.0 * us / overall))


if __name__ == "__main__":
    main()
