"""Shared helpers of the pytest suite: the data folder (``$SEISFE_DATA``, else ``../shared``
beside the checkout, as the Rust tests find it), reading the stored CSVs, and running a
script through ``python -m seisfe.opensees``."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]


def data_dir():
    d = os.environ.get("SEISFE_DATA")
    return Path(d) if d else REPO.parent / "shared"


def data_path(rel):
    """The file `rel` of the data folder; skips the test when it is missing."""
    p = data_dir() / rel
    if not p.exists():
        pytest.skip(f"{rel} not found in the data folder {data_dir()}")
    return p


def read_csv(path):
    """(header, rows) of a CSV with one header line."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    rows = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return header, rows


def column(header, rows, name):
    return rows[:, header.index(name)]


def run_case(case, tmp_path, args=(), env=None, files=("model.py",)):
    """Copies the case's scripts (not its results) from the data folder's reference/<case>
    into tmp_path (the scripts write beside themselves), runs ``model.py`` through
    ``python -m seisfe.opensees`` there, and returns the folder."""
    src = data_path(f"reference/{case}")
    work = tmp_path / case
    work.mkdir()
    for f in files:
        shutil.copy(src / f, work / f)
    e = dict(os.environ)
    e.update(env or {})
    o = subprocess.run(
        [sys.executable, "-m", "seisfe.opensees", str(work / "model.py"), *map(str, args)],
        cwd=work, env=e, capture_output=True, text=True, timeout=1800)
    assert o.returncode == 0, o.stdout[-3000:] + o.stderr[-3000:]
    return work


def max_diff(a, b):
    """max |a - b| and max |b| over paired samples."""
    n = min(len(a), len(b))
    return float(np.max(np.abs(a[:n] - b[:n]))), float(np.max(np.abs(b[:n])))
