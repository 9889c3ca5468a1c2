#!/usr/bin/env python3
"""Medians of a benchmark's figures before and after, from DIR/before-N.txt and DIR/after-N.txt (see
scripts/bench-before-after). Lines are matched by their words (the text with the numbers taken out) and by
how often those words occurred before in the file; each number that varies is shown as
"before -> after (after/before)", marked when the two sides' ranges do not overlap and the medians differ
by more than 10% ('>' higher after, '<' lower after; the line then starts with '!'). Numbers that are the same in every run (sizes,
counts) are shown once."""
import glob
import os
import re
import statistics
import sys

NUMBER = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?(?![\w.])")


def figures(path):
    """{(words, occurrence): [numbers]} of one run; the load line apart."""
    seen, out, load = {}, {}, None
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("load: "):
                load = line[6:]
                continue
            if line.startswith("machine:") or not NUMBER.search(line):
                continue
            # Padding follows the widths of the numbers: compare the words with single spaces.
            words = " ".join(NUMBER.sub("#", line).split())
            n = seen.get(words, 0)
            seen[words] = n + 1
            out[(words, n)] = [float(x) for x in NUMBER.findall(" ".join(line.split()))]
    return out, load


def show(x):
    if x == int(x):
        return str(int(x))
    return f"{x:.0f}" if abs(x) >= 100 else f"{x:.3g}"


def main(directory):
    sides = {}
    loads = {}
    for side in ("before", "after"):
        runs = [figures(p) for p in sorted(glob.glob(os.path.join(directory, side + "-*.txt")))]
        sides[side] = [r for r, _ in runs]
        loads[side] = [l for _, l in runs]
    for side in ("before", "after"):
        print(f"  load before each {side} run: " + "; ".join(l or "?" for l in loads[side]))
    keys = [k for k in sides["after"][0] if all(k in r for r in sides["before"] + sides["after"])] if sides["after"] else []
    marked = 0
    for key in keys:
        words = key[0]
        columns = []
        mark = ""
        for i in range(len(sides["after"][0][key])):
            try:
                b = [r[key][i] for r in sides["before"]]
                a = [r[key][i] for r in sides["after"]]
            except IndexError:
                columns = None
                break
            if len(set(b + a)) == 1:
                columns.append(show(b[0]))
                continue
            mb, ma = statistics.median(b), statistics.median(a)
            ratio = ma / mb if mb else float("inf") if ma else 1.0
            here = ""
            if min(a) > max(b) and ratio > 1.10:
                here = ">"
            elif max(a) < min(b) and ratio < 1 / 1.10:
                here = "<"
            mark += here
            columns.append(f"{show(mb)} -> {show(ma)} ({ratio:.2f}{here})")
        if columns is None:
            continue
        parts = words.split("#")
        line = parts[0] + "".join(c + p for c, p in zip(columns, parts[1:]))
        marked += bool(mark)
        print(f"{'!' if mark else ' '} {line}")
    only = [k[0] for k in sides["before"][0] if k not in keys] if sides["before"] else []
    if only:
        print(f"  {len(only)} line(s) of the before runs have no match after (the output changed): " + " | ".join(only[:5]))
    print(f"  {marked} line(s) with a figure outside the other side's range by more than 10%")


if __name__ == "__main__":
    main(sys.argv[1])
