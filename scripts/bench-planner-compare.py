#!/usr/bin/env python3
"""Runs pyperplan (bfs) and Fast Downward (astar(blind())) on the PDDL that PlannerBenchmark exported and
prints a Markdown table next to Reknit's warm in-process figures. Part of scripts/bench-planner.

usage: bench-planner-compare.py OURS.tsv PDDL_DIR VENV_DIR [RUNS]
"""
import glob
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time


def run(cmd, cwd):
    start = time.perf_counter()
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=600)
    return time.perf_counter() - start, proc.stdout + proc.stderr


def pyperplan(venv, domain, problem, runs):
    exe = os.path.join(venv, "bin", "pyperplan")
    results = []
    for _ in range(runs):
        with tempfile.TemporaryDirectory() as tmp:
            prob = os.path.join(tmp, "problem.pddl")
            with open(problem) as src, open(prob, "w") as dst:
                dst.write(src.read())
            wall, out = run([exe, "-s", "bfs", domain, prob], tmp)
            length = re.search(r"Plan length: (\d+)", out)
            search = re.search(r"Search time: ([0-9.e-]+)", out)
            expanded = re.search(r"(\d+) Nodes expanded", out)
            if not length:
                return {"error": "no plan" if "No solution" in out else out.strip().splitlines()[-1][:80]}
            results.append((wall, float(search.group(1)), int(length.group(1)), int(expanded.group(1))))
    return summarise(results, "expanded")


def fast_downward(venv, domain, problem, runs):
    script = glob.glob(os.path.join(venv, "lib", "python*", "site-packages", "up_fast_downward", "downward",
                                    "fast-downward.py"))
    if not script:
        return {"error": "fast-downward.py not found"}
    results = []
    for _ in range(runs):
        with tempfile.TemporaryDirectory() as tmp:
            wall, out = run([os.path.join(venv, "bin", "python"), script[0], "--plan-file", "plan",
                             domain, problem, "--search", "astar(blind())"], tmp)
            length = re.search(r"Plan length: (\d+) step", out)
            search = re.search(r"Search time: ([0-9.]+)s", out)
            generated = re.search(r"\] Generated (\d+) state", out)
            if not length:
                return {"error": "no plan" if "unsolvable" in out.lower() else out.strip().splitlines()[-1][:80]}
            results.append((wall, float(search.group(1)), int(length.group(1)), int(generated.group(1))))
    return summarise(results, "generated")


def summarise(results, count_kind):
    return {
        "wall_ms": statistics.median(r[0] for r in results) * 1000,
        "search_ms": statistics.median(r[1] for r in results) * 1000,
        "length": results[0][2],
        "states": results[0][3],
        "kind": count_kind,
    }


def fmt(x, digits=2):
    return "n/a" if x is None else f"{x:.{digits}f}"


def main():
    ours_tsv, pddl, venv = (os.path.abspath(a) for a in sys.argv[1:4])
    runs = int(sys.argv[4]) if len(sys.argv) > 4 else 3
    ours = {}
    with open(ours_tsv) as f:
        header = f.readline().rstrip("\n").split("\t")
        for line in f:
            row = dict(zip(header, line.rstrip("\n").split("\t")))
            ours[row["problem"]] = row
    print("| problem | length ours / pyperplan / FD | states ours (generated) / pyperplan (expanded) / FD (generated)"
          " | ms: ours whole warm plan() call (median, min) / pyperplan search / FD search"
          " | ours/pyperplan (median-based, min-based) | ours/FD (median, min) | process ms pyperplan / FD"
          " | lengths agree |")
    print("|---|---|---|---|---|---|---|---|")
    disagreements = 0
    for name, row in ours.items():
        full_d, full_p = os.path.join(pddl, name + "-domain.pddl"), os.path.join(pddl, name + "-problem.pddl")
        pos_d, pos_p = os.path.join(pddl, name + "-pos-domain.pddl"), os.path.join(pddl, name + "-pos-problem.pddl")
        pyp = pyperplan(venv, pos_d, pos_p, runs) if os.path.exists(pos_d) else {"error": "needs negation/exists"}
        fd = fast_downward(venv, full_d, full_p, runs)
        ours_ms = int(row["median_us"]) / 1000
        ours_min = int(row["min_us"]) / 1000
        ours_len = int(row["length"])
        lengths = [ours_len] + [r["length"] for r in (pyp, fd) if "length" in r]
        agree = "yes" if len(set(lengths)) == 1 else "NO"
        if agree == "NO":
            disagreements += 1

        def cell(r, key, digits=2):
            return r["error"] if "error" in r else (fmt(r[key], digits) if isinstance(r[key], float) else str(r[key]))

        def ratio(r):
            if "search_ms" not in r or r["search_ms"] <= 0:
                return "n/a"
            return f"{ours_ms / r['search_ms']:.1f}, {ours_min / r['search_ms']:.1f}"

        ratio_p = ratio(pyp)
        ratio_f = ratio(fd)
        print(f"| {name} | {ours_len} / {cell(pyp, 'length')} / {cell(fd, 'length')} "
              f"| {row['states']} / {cell(pyp, 'states')} / {cell(fd, 'states')} "
              f"| {ours_ms:.2f}, {ours_min:.2f} / {cell(pyp, 'search_ms', 3)} / {cell(fd, 'search_ms', 3)} "
              f"| {ratio_p} | {ratio_f} | {cell(pyp, 'wall_ms', 0)} / {cell(fd, 'wall_ms', 0)} | {agree} |")
    print()
    print(f"optimal plan lengths disagree on {disagreements} problem(s)")
    return 1 if disagreements else 0


if __name__ == "__main__":
    sys.exit(main())
