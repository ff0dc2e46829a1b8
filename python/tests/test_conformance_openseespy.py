"""A conformance subset run side by side: each script of tests/conformance (written for
OpenSeesPy, ``import openseespy.opensees as ops``) through real OpenSeesPy and through
``python -m seisfe.opensees``; the JSON each prints must agree to 1e-8 of the largest
magnitude of each quantity (the tolerance of the Tcl conformance suite's scripts with
nonlinear materials).

OpenSeesPy: the interpreter of ``$OPENSEESPY_PYTHON``, else this one when it has the
``openseespylinux`` package (its bundled library folder goes on LD_LIBRARY_PATH, see the
data folder's reference/README.md); otherwise the tests are skipped."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
SCRIPTS = sorted((HERE / "conformance").glob("*.py"))
FIND_LIB = ("import importlib.util, os; s = importlib.util.find_spec('openseespylinux'); "
            "print(os.path.dirname(s.origin) if s else '')")


def openseespy():
    """(python, env) that runs real OpenSeesPy, or None."""
    python = os.environ.get("OPENSEESPY_PYTHON", sys.executable)
    o = subprocess.run([python, "-c", FIND_LIB], capture_output=True, text=True)
    lib = o.stdout.strip()
    if o.returncode != 0 or not lib:
        return None
    env = dict(os.environ)
    env["LD_LIBRARY_PATH"] = os.pathsep.join(
        p for p in (os.path.join(lib, "lib"), env.get("LD_LIBRARY_PATH", "")) if p)
    return python, env


def result(cmd, env, cwd):
    o = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=cwd, timeout=600)
    assert o.returncode == 0, o.stdout[-2000:] + o.stderr[-2000:]
    return json.loads(o.stdout.strip().splitlines()[-1])


def compare(a, b, where):
    if isinstance(b, dict):
        assert sorted(a) == sorted(b), where
        for k in b:
            compare(a[k], b[k], f"{where}.{k}")
        return
    if isinstance(b, bool) or isinstance(b, str):
        assert a == b, f"{where}: {a} vs {b}"
        return
    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert x.shape == y.shape, f"{where}: shape {x.shape} vs {y.shape}"
    if x.ndim == 2:  # rows: compare each column against its own peak
        for j in range(y.shape[1]):
            compare(x[:, j], y[:, j], f"{where}[:, {j}]")
        return
    scale = max(float(np.max(np.abs(y), initial=0.0)), 1e-300)
    d = float(np.max(np.abs(x - y), initial=0.0))
    assert d <= 1e-8 * scale, f"{where}: max diff {d:e} (peak {scale:e})"


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_script_agrees_with_openseespy(script, tmp_path):
    real = openseespy()
    if real is None:
        pytest.skip("openseespy not installed (set OPENSEESPY_PYTHON)")
    python, env = real
    expected = result([python, str(script)], env, tmp_path)
    ours = result([sys.executable, "-m", "seisfe.opensees", str(script)], dict(os.environ),
                  tmp_path)
    compare(ours, expected, script.stem)
