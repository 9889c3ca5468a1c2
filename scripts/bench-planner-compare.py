#!/usr/bin/env python3
"""Reknit's planner against pyperplan and Fast Downward on the same problems, taking turns (ABAB...), so that
every ratio compares runs made at the same load. Part of scripts/bench-planner.

For each round and each problem, in turn: Reknit breadth-first and A* with h_max (warm calls in one JVM that
PlannerBenchmark's serve mode keeps running), pyperplan (bfs, then astar with hmax; positive-only PDDL) and
Fast Downward (astar(blind()), then astar(hmax())). Prints a Markdown table of medians over the rounds and
the ratios, and checks that every optimal plan length agrees.

usage: bench-planner-compare.py PDDL_DIR VENV_DIR JAVA_CLASSPATH ROUNDS PROBLEM... [--big PROBLEM...]
Problems after --big get one round and no A* runs (they take minutes each in pyperplan).
"""
import glob
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

TIMEOUT_S = 1200


def run(cmd, cwd):
    start = time.perf_counter()
    try:
        proc = subprocess.run(["nice", "-n", "10"] + cmd, cwd=cwd, capture_output=True, text=True, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return time.perf_counter() - start, "TIMEOUT"
    return time.perf_counter() - start, proc.stdout + proc.stderr


def pyperplan(venv, domain, problem, search, heuristic=None):
    if not os.path.exists(domain):
        return {"error": "needs negation/exists"}
    cmd = [os.path.join(venv, "bin", "pyperplan"), "-s", search]
    if heuristic:
        cmd += ["-H", heuristic]
    with tempfile.TemporaryDirectory() as tmp:
        prob = os.path.join(tmp, "problem.pddl")
        with open(problem) as src, open(prob, "w") as dst:
            dst.write(src.read())
        wall, out = run(cmd + [domain, prob], tmp)
    if out == "TIMEOUT":
        return {"error": f"> {TIMEOUT_S} s"}
    length = re.search(r"Plan length: (\d+)", out)
    search_time = re.search(r"Search time: ([0-9.eE+-]+)", out)
    expanded = re.search(r"(\d+) Nodes expanded", out)
    if not length:
        return {"error": "no plan" if "No solution" in out else out.strip().splitlines()[-1][:80]}
    return {"wall_ms": wall * 1000, "search_ms": float(search_time.group(1)) * 1000, "length": int(length.group(1)),
            "states": int(expanded.group(1))}


def fast_downward(venv, domain, problem, search):
    script = glob.glob(os.path.join(venv, "lib", "python*", "site-packages", "up_fast_downward", "downward",
                                    "fast-downward.py"))
    if not script:
        return {"error": "fast-downward.py not found"}
    with tempfile.TemporaryDirectory() as tmp:
        wall, out = run([os.path.join(venv, "bin", "python"), script[0], "--plan-file", "plan", domain, problem,
                         "--search", search], tmp)
    if out == "TIMEOUT":
        return {"error": f"> {TIMEOUT_S} s"}
    length = re.search(r"Plan length: (\d+) step", out)
    search_time = re.search(r"Search time: ([0-9.]+)s", out)
    generated = re.search(r"\] Generated (\d+) state", out)
    if not length:
        return {"error": "no plan" if "unsolvable" in out.lower() else out.strip().splitlines()[-1][:80]}
    return {"wall_ms": wall * 1000, "search_ms": float(search_time.group(1)) * 1000, "length": int(length.group(1)),
            "states": int(generated.group(1))}


class Ours:
    """PlannerBenchmark serve: one JVM, warm planners, one request line per measurement."""

    def __init__(self, classpath):
        self.proc = subprocess.Popen(["nice", "-n", "10", "java", "-Xmx6g", "-cp", classpath,
                                      "org.reknit.symbolic.bench.PlannerBenchmark", "serve"],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        assert self.proc.stdout.readline().strip() == "ready"

    def measure(self, name, strategy, runs, budget_ms):
        self.proc.stdin.write(f"{name} {strategy} {runs} {budget_ms}\n")
        self.proc.stdin.flush()
        f = self.proc.stdout.readline().rstrip("\n").split("\t")
        if len(f) < 8:
            return {"error": "planner server stopped"}
        status, length, states, search_wall_us, search_cpu_us = f[2], int(f[3]), int(f[4]), int(f[8]), int(f[9])
        if status != "FOUND":
            return {"error": status}
        # CPU time, as pyperplan (time.process_time) and Fast Downward report theirs; wall time beside it
        return {"search_ms": search_cpu_us / 1000, "call_ms": search_wall_us / 1000, "length": length, "states": states}

    def close(self):
        self.proc.stdin.close()
        self.proc.wait(timeout=60)


def median_of(samples):
    good = [s for s in samples if "error" not in s]
    if not good:
        return samples[0]
    out = {"search_ms": statistics.median(s["search_ms"] for s in good), "length": good[0]["length"],
           "states": good[0]["states"], "rounds": len(good)}
    if "call_ms" in good[0]:
        out["call_ms"] = statistics.median(s["call_ms"] for s in good)
    return out


def fmt_ms(r):
    if "error" in r:
        return r["error"]
    ms = r["search_ms"]
    return f"{ms:.0f}" if ms >= 100 else f"{ms:.2f}"


def ratio(a, b):
    if "error" in a or "error" in b or b["search_ms"] <= 0:
        return "n/a"
    return f"{a['search_ms'] / b['search_ms']:.2f}"


def main():
    args = sys.argv[1:]
    pddl, venv, classpath, rounds = os.path.abspath(args[0]), os.path.abspath(args[1]), args[2], int(args[3])
    rest = args[4:]
    big = rest[rest.index("--big") + 1:] if "--big" in rest else []
    small = rest[:rest.index("--big")] if "--big" in rest else rest
    ours = Ours(classpath)
    print("| problem | length | states: ours BFS / pyperplan bfs (expanded) / FD blind (generated) "
          "| ms search CPU: ours BFS (wall) / pyperplan bfs / FD blind | ours/pyperplan | ours/FD "
          "| A* h_max states: ours / FD | ms CPU: ours A* (wall) / pyperplan astar hmax / FD astar(hmax) "
          "| ours A*/pyperplan A* | ours A*/FD A* | rounds | load |", flush=True)
    print("|---|---|---|---|---|---|---|---|---|---|---|---|", flush=True)
    disagreements = 0
    plan = [(name, rounds, True) for name in small] + [(name, 1, False) for name in big]
    # one problem at a time, its rounds in turn (ABAB...), its row printed as soon as it is done
    for name, wanted, with_astar in plan:
        samples = {}
        for round_no in range(wanted):
            full = (os.path.join(pddl, name + "-domain.pddl"), os.path.join(pddl, name + "-problem.pddl"))
            pos = (os.path.join(pddl, name + "-pos-domain.pddl"), os.path.join(pddl, name + "-pos-problem.pddl"))
            runs = {
                "ours_bfs": lambda: ours.measure(name, "BREADTH_FIRST", 10 if with_astar else 1, 2000),
                "pyp_bfs": lambda: pyperplan(venv, *pos, "bfs"),
                "fd_blind": lambda: fast_downward(venv, *full, "astar(blind())"),
            }
            if with_astar:
                runs.update({
                    "ours_astar": lambda: ours.measure(name, "ASTAR_HMAX", 10, 2000),
                    "pyp_astar": lambda: pyperplan(venv, *pos, "astar", "hmax"),
                    "fd_hmax": lambda: fast_downward(venv, *full, "astar(hmax())"),
                })
            for key, measure in runs.items():
                samples.setdefault(key, []).append(measure())
        load = open("/proc/loadavg").read().split()[0]
        m = {k: median_of(v) for k, v in samples.items()}
        lengths = {r["length"] for r in m.values() if "error" not in r}
        agree = len(lengths) == 1
        disagreements += 0 if agree else 1
        length = str(lengths.pop()) if agree else "DISAGREE " + str(sorted(lengths))

        def states(key):
            r = m.get(key)
            return "-" if r is None else (r["error"] if "error" in r else str(r["states"]))

        def ms(key):
            if key not in m:
                return "-"
            r = m[key]
            whole = f" ({r['call_ms']:.2f})" if "call_ms" in r and r["call_ms"] < 100 else (
                f" ({r['call_ms']:.0f})" if "call_ms" in r else "")
            return fmt_ms(r) + whole

        def rat(a, b):
            return "-" if a not in m or b not in m else ratio(m[a], m[b])

        print(f"| {name} | {length} | {states('ours_bfs')} / {states('pyp_bfs')} / {states('fd_blind')} "
              f"| {ms('ours_bfs')} / {ms('pyp_bfs')} / {ms('fd_blind')} | {rat('ours_bfs', 'pyp_bfs')} "
              f"| {rat('ours_bfs', 'fd_blind')} | {states('ours_astar')} / {states('fd_hmax')} "
              f"| {ms('ours_astar')} / {ms('pyp_astar')} / {ms('fd_hmax')} | {rat('ours_astar', 'pyp_astar')} "
              f"| {rat('ours_astar', 'fd_hmax')} | {m['ours_bfs'].get('rounds', 0)} | {load} |", flush=True)
    ours.close()
    print()
    print(f"optimal plan lengths disagree on {disagreements} problem(s)")
    return 1 if disagreements else 0


if __name__ == "__main__":
    sys.exit(main())
