#!/usr/bin/env python3
"""Times the same Tcl script under OpenSees (OpenSeesRT: `python -m opensees`) and under
`seisfe run`, each in its own empty folder: wall time, peak resident memory (getrusage of
the child), and the largest difference between the files both wrote, relative to the peak
of each file.

    benches/opensees/time_tcl.py SCRIPT [NAME=VALUE ...] [--opensees PYTHON] [--seisfe BIN]
        [--runs N] [--skip-opensees] [--timeout S] [--json FILE]

NAME=VALUE pairs go to the environment (frame3d.tcl reads NX NY NZ STEPS GRAV KIND NIP NF
SYSTEM, examples/opensees/shear8.tcl reads LOOP). The best of N runs is reported for each code.
A script that writes the file `$TIMING` (set to `timing.txt` in each run's folder) with
"first_step_s later_steps later_s", as frame3d.tcl does,
also gets its time per step reported: the later steps' time divided by their number.
`--timeout S` stops OpenSees after S seconds (reported as not finished, seisfe still timed).
`--json FILE` appends one line per run of the comparison (both codes) to FILE.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path


def run(cmd, env, cwd, timeout=None):
    """Wall time, peak resident memory (KB) of one run of `cmd` (wait4 on the child) and its
    step times, or None when it ran past `timeout` seconds (then it is killed)."""
    env = dict(env, TIMING=str(Path(cwd, "timing.txt")))
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, env=env, cwd=cwd, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    timer = threading.Timer(timeout, p.kill) if timeout else None
    if timer:
        timer.start()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    if timer:
        timer.cancel()
        if wall >= timeout:
            return None
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{p.stderr.read()[-2000:]}")
    return wall, usage.ru_maxrss, step_times(cwd)


def step_times(cwd):
    """(first step s, later steps' s per step) from the script's timing.txt, if it wrote one."""
    path = Path(cwd, "timing.txt")
    if not path.exists():
        return None
    first, n, later = (float(x) for x in path.read_text().split())
    return first, (later / n if n > 0 else first)


def read(path):
    return [[float(x) for x in line.split()] for line in open(path) if line.strip()]


def compare(a_dir, b_dir):
    worst = 0.0
    for f in sorted(Path(a_dir).glob("*.out")):
        a, b = read(f), read(Path(b_dir) / f.name)
        if len(a) != len(b):
            return f"{f.name}: {len(a)} vs {len(b)} rows"
        peak = max((abs(x) for r in a for x in r), default=0.0) or 1.0
        d = max((abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb)), default=0.0)
        worst = max(worst, d / peak)
    return f"{worst:.1e} of the peak"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("script")
    ap.add_argument("vars", nargs="*")
    ap.add_argument("--opensees", default=os.environ.get("OPENSEES_PYTHON", "python3"))
    ap.add_argument("--seisfe", default="target/release/seisfe")
    ap.add_argument("--runs", type=int, default=1)
    ap.add_argument("--skip-opensees", action="store_true")
    ap.add_argument("--timeout", type=float, help="seconds after which OpenSees is stopped")
    ap.add_argument("--json", help="append the results as one JSON line to this file")
    a = ap.parse_args()
    env = dict(os.environ)
    for v in a.vars:
        k, _, val = v.partition("=")
        env[k] = val
    script = str(Path(a.script).resolve())
    seisfe = str(Path(a.seisfe).resolve())
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        dirs = {"opensees": Path(tmp, "os"), "seisfe": Path(tmp, "sf")}
        for d in dirs.values():
            d.mkdir()
        cmds = {"seisfe": [seisfe, "run", "--quiet", script]}
        if not a.skip_opensees:
            cmds["opensees"] = [a.opensees, "-m", "opensees", script]
        for name in sorted(cmds, reverse=True):  # seisfe first, then opensees
            timeout = a.timeout if name == "opensees" else None
            runs = [run(cmds[name], env, dirs[name], timeout) for _ in range(a.runs)]
            if None in runs:
                print(f"{name}: did not finish within {timeout:.0f} s", flush=True)
                results[name] = None
                continue
            best = min(runs)
            results[name] = best
            steps = "" if best[2] is None else \
                f", first step {best[2][0]:.3g} s, then {best[2][1]:.3g} s/step"
            print(f"{name}: {best[0]:.2f} s, {best[1] / 1024:.0f} MB{steps}", flush=True)
        agree = None
        if results.get("opensees"):
            ratio = results["opensees"][0] / results["seisfe"][0]
            mem = results["seisfe"][1] / results["opensees"][1]
            agree = compare(dirs['opensees'], dirs['seisfe'])
            print(f"speed-up {ratio:.1f}x, memory {mem:.2f}x of OpenSees's; files agree to {agree}")
        if a.json:
            with open(a.json, "a") as f:
                f.write(json.dumps({"script": a.script, "vars": a.vars, "agree": agree,
                                    "load": open("/proc/loadavg").read().split()[:3],
                                    "results": results}) + "\n")


if __name__ == "__main__":
    main()
