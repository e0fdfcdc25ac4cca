#!/usr/bin/env python3
"""Warp instructions per unit of work by source file and line, from an ncu source-counter
export of one kernel (`ncu --page source --csv --print-source sass`) and nvdisasm's listing
with line info (`nvdisasm --print-line-info`). The export's addresses are absolute; the
listing's are offsets from the kernel's start, so the export's first address is the start.
Used by tools/gpu-profile."""
import argparse
import collections
import csv
import re
import sys


def kernel_name(rows):
    """The mangled name is not in the export; the demangled signature's template argument
    picks the listing's section below."""
    return rows[0][1] if rows and len(rows[0]) > 1 else ""


def listing_lines(path, wanted):
    """{offset: (file, line)} of the first .text section whose mangled name satisfies `wanted`."""
    lines, where, inside, found = {}, ("?", 0), False, False
    for text in open(path, encoding="utf-8", errors="replace"):
        section = re.match(r"\s*\.section\s+\.text\.(\S+?),", text)
        if section:
            if found:
                break
            inside = wanted(section.group(1))
            found = found or inside
            continue
        if not inside:
            continue
        source = re.search(r'//## File "([^"]+)", line (\d+)', text)
        if source:
            where = (source.group(1).split("/")[-1], int(source.group(2)))
            continue
        instruction = re.match(r"\s*/\*([0-9a-f]+)\*/\s+\S", text)
        if instruction:
            lines[int(instruction.group(1), 16)] = where
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("listing")
    ap.add_argument("counts")
    ap.add_argument("--warp-steps", type=float, default=1.0, help="divisor: the launch's units of work")
    ap.add_argument("--lines", type=int, default=40, help="hottest source lines to print")
    args = ap.parse_args()
    rows = list(csv.reader(open(args.counts, encoding="utf-8")))
    header = rows[1]
    address, executed = header.index("Address"), header.index("Instructions Executed")
    data = [r for r in rows[2:] if len(r) > executed]
    # e.g. "rollout_kernel<(int)1, (bool)0>": ILi1ELb0E in the mangled name
    template = re.search(r"<\(int\)(\d+), \(bool\)(\d)>", kernel_name(rows))
    mangled = "ILi%sELb%sE" % template.groups() if template else ""
    lines = listing_lines(args.listing, lambda name: "rollout_kernel" in name and mangled in name)
    if not lines:
        sys.exit("no rollout_kernel%s section in %s" % (mangled, args.listing))
    start = int(data[0][address], 16)
    by_file, by_line, total = collections.Counter(), collections.Counter(), 0
    for r in data:
        count = int(r[executed] or 0)
        where = lines.get(int(r[address], 16) - start, ("?", 0))
        by_file[where[0]] += count
        by_line[where] += count
        total += count
    per = args.warp_steps
    print("warp instructions %d, per unit %.1f" % (total, total / per))
    for name, count in by_file.most_common():
        if count / per >= 0.05:
            print("  %-28s %8.1f" % (name, count / per))
    print("hottest lines:")
    for (name, line), count in by_line.most_common(args.lines):
        print("  %-28s %5d %8.1f" % (name, line, count / per))


if __name__ == "__main__":
    main()
