#!/usr/bin/env python3
"""Times the same Tcl script under OpenSees (OpenSeesRT: `python -m opensees`) and under
`seisfe run`, each in its own empty folder: wall time, peak resident memory (getrusage of
the child), and the largest difference between the files both wrote, relative to the peak
of each file.

    benches/opensees/time_tcl.py SCRIPT [NAME=VALUE ...] [--opensees PYTHON] [--seisfe BIN]
        [--runs N] [--skip-opensees]

NAME=VALUE pairs go to the environment (frame3d.tcl reads NX NY NZ STEPS SYSTEM,
examples/opensees/shear8.tcl reads LOOP). The best of N runs is reported for each code.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def run(cmd, env, cwd):
    """Wall time and peak resident memory (KB) of one run of `cmd` (wait4 on the child)."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, env=env, cwd=cwd, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{p.stderr.read()[-2000:]}")
    return wall, usage.ru_maxrss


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
            best = min(run(cmds[name], env, dirs[name]) for _ in range(a.runs))
            results[name] = best
            print(f"{name}: {best[0]:.2f} s, {best[1] / 1024:.0f} MB", flush=True)
        if "opensees" in results:
            ratio = results["opensees"][0] / results["seisfe"][0]
            mem = results["seisfe"][1] / results["opensees"][1]
            print(f"speed-up {ratio:.1f}x, memory {mem:.2f}x of OpenSees's;"
                  f" files agree to {compare(dirs['opensees'], dirs['seisfe'])}")


if __name__ == "__main__":
    main()
