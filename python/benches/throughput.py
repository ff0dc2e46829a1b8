"""Rigid-block steps per second of seisfe.rocking.block_ensemble (Cpu backend) under Kobe
1995 Takatori 090, the run of ``cargo run --release -p seisfe-gpu --example throughput --
N threads``: ``python benches/throughput.py [N] [threads]``."""

import os
import sys
import time
from pathlib import Path

import numpy as np

from seisfe import rocking

DATA = Path(os.environ.get("SEISFE_DATA", Path(__file__).resolve().parents[2].parent / "shared"))


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    threads = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    dt, acc = rocking.read_record(DATA / "ground_motions/RSN1120_KOBE_TAK090.AT2")
    f = np.arange(n) / n
    p, alpha = rocking.block_from_dimensions(0.4 + 0.4 * f, 1.5 + 2.0 * (1.0 - f))
    start = time.perf_counter()
    r = rocking.block_ensemble(p, alpha, acc, dt, threads=threads)
    s = time.perf_counter() - start
    print(f"{r['backend']}: N = {n}, {r['n_steps']} steps, {s:.3f} s, "
          f"{n * r['n_steps'] / s:.3e} block-steps/s, {int(r['overturned'].sum())} overturned")


if __name__ == "__main__":
    main()
