"""seisfe.rocking: the ensembles on numpy arrays against the same runs built in Rust alone
(the record read by seisfe_motions::read_record, the systems by the Rust constructors) to
1e-15, bad input raised as SeisfeError naming the parameter, progress and cancel, and the
single-system solvers against closed-form physics."""

import re
import threading

import numpy as np
import pytest

from conftest import data_path
from seisfe import _seisfe, rocking

RECORD = "ground_motions/RSN1120_KOBE_TAK090.AT2"


def read_at2(path):
    """(dt, accelerations in m/s^2) of a PEER AT2 file, parsed here (not by seisfe)."""
    with open(path) as f:
        lines = f.readlines()
    dt = float(re.search(r"DT=\s*([0-9.Ee+-]+)", lines[3]).group(1))
    npts = int(re.search(r"NPTS=\s*(\d+)", lines[3]).group(1))
    acc = np.array([float(x) for line in lines[4:] for x in line.split()][:npts])
    return dt, acc * 9.81


def assert_same(ours, ref, keys):
    for k in keys:
        a, b = np.asarray(ours[k], dtype=float), np.asarray(ref[k], dtype=float)
        assert a.shape == b.shape, k
        both_nan = np.isnan(a) & np.isnan(b)
        diff = np.where(both_nan, 0.0, np.abs(a - b))
        scale = np.maximum(1.0, np.abs(np.where(both_nan, 0.0, b)))
        assert np.all(diff <= 1e-15 * scale), f"{k}: max diff {diff.max()}"


def test_block_ensemble_equals_the_rust_run():
    path = data_path(RECORD)
    dt, acc = read_at2(path)
    n = 200
    f = np.arange(n) / n
    b, h = 0.4 + 0.4 * f, 1.5 + 2.0 * (1.0 - f)
    p, alpha, ref = _seisfe._reference_block_ensemble(b.tolist(), h.tolist(), str(path), 20.0)
    ours = rocking.block_ensemble(np.array(p), np.array(alpha), acc, dt, t_end=20.0,
                                  restitution=1.0 - 1.5 * np.sin(np.array(alpha)) ** 2)
    assert ours["n_steps"] == ref["n_steps"] == 2000
    assert_same(ours, ref, ("peak", "peak_time", "overturned", "overturn_time", "impacts",
                            "final_theta", "final_omega", "final_at_rest", "alpha"))
    assert ours["overturned"].any() and not ours["overturned"].all()
    assert isinstance(ours["peak"], np.ndarray) and ours["peak"].shape == (n,)


def test_column_ensemble_equals_the_rust_run():
    path = data_path(RECORD)
    dt, acc = read_at2(path)
    n = 40
    f = np.arange(n) / n
    params = np.column_stack([1.0 + 9 * f, 0.4 * (1.0 + 9 * f), 0.05 + 0 * f, 2.0 + 4 * f,
                              0.4 + 0.4 * f, 8.0 + 22 * f, 0.02 + 0 * f])
    ref = _seisfe._reference_column_ensemble(params.tolist(), str(path), 10.0, 4)
    ours = rocking.column_ensemble(*params.T, acc, dt, t_end=10.0, substeps=4)
    assert_same(ours, ref, ("peak_theta", "peak_theta_time", "peak_drift", "peak_drift_time",
                            "overturned", "overturn_time", "impacts", "final_state",
                            "final_in_contact", "alpha", "height"))
    assert ours["final_state"].shape == (n, 4)


def test_podium_ensemble_equals_the_rust_run():
    path = data_path(RECORD)
    dt, acc = read_at2(path)
    n = 30
    f = np.arange(n) / n
    params = np.column_stack([0.1 + 0.1 * f, 0.5 + 0 * f, 3.214 + 0 * f])
    ref = _seisfe._reference_podium_ensemble(params.tolist(), 1e-3, str(path), 10.0)
    ours = rocking.podium_ensemble(*params.T, acc, dt, t_end=10.0)
    assert_same(ours, ref, ("peak_tilt", "peak_time", "peak_displacement", "impacts",
                            "overturned", "overturn_time"))


def test_bad_parameters_raise_naming_system_and_parameter():
    acc = np.zeros(100)
    with pytest.raises(rocking.SeisfeError, match=r"system 1.*alpha"):
        rocking.block_ensemble([2.0, 2.0], [0.1, 2.0], acc, 0.01)
    with pytest.raises(rocking.SeisfeError, match="one per system"):
        rocking.block_ensemble([2.0, 2.0], [0.1, 0.2, 0.3], acc, 0.01)
    with pytest.raises(rocking.SeisfeError, match="backend"):
        rocking.block_ensemble([2.0], [0.1], acc, 0.01, backend="tpu")
    with pytest.raises(rocking.SeisfeError, match="motion"):
        rocking.block_ensemble([2.0], [0.1], acc, 0.01, motion=3)
    with pytest.raises(rocking.SeisfeError, match="H"):
        rocking.column_ensemble(1.0, 0.4, 0.05, -2.0, 0.4, 10.0, 0.02, acc, 0.01)
    with pytest.raises(rocking.SeisfeError, match="b"):
        rocking.rigid_block(-0.2, 1.0, acc, 0.01, 1.0)


def test_progress_is_reported_and_an_exception_in_it_cancels_the_run():
    dt = 0.01
    t = np.arange(0, 20, dt)
    acc = 3.0 * np.sin(2 * np.pi * t)
    n = 5000
    p, alpha = np.full(n, 2.0), np.linspace(0.05, 0.3, n)
    calls = []

    def progress(done, total):
        calls.append((done, total))

    rocking.block_ensemble(p, alpha, acc, dt, threads=1, progress=progress,
                           progress_interval=0.01)
    # (0, 0) may come before the backend has started
    assert calls[-1] == (n, n) and all(tot in (0, n) for _, tot in calls)
    done = [d for d, _ in calls]
    assert done == sorted(done)

    class Stop(Exception):
        pass

    def stop(done, total):
        raise Stop()

    with pytest.raises(Stop):
        rocking.block_ensemble(np.full(10 * n, 2.0), np.linspace(0.05, 0.3, 10 * n), acc, dt,
                               threads=1, progress=stop, progress_interval=0.01)


def test_ctrl_c_raises_keyboard_interrupt():
    dt = 0.01
    acc = 3.0 * np.sin(2 * np.pi * np.arange(0, 20, dt))
    n = 400000
    # SIGINT to this (main) thread shortly after the run starts, as Ctrl-C does
    import _thread

    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        rocking.block_ensemble(np.full(n, 2.0), np.linspace(0.05, 0.3, n), acc, dt,
                               threads=1, progress_interval=0.02)
    timer.cancel()


def test_rigid_block_free_rocking_loses_housner_energy_at_each_impact():
    # released from theta0 without ground motion: each impact multiplies the angular
    # velocity by r = 1 - 1.5 sin^2 alpha (Eq. 4.10)
    b, h = 0.2, 1.0
    r = rocking.rigid_block(b, h, np.zeros(1001), 0.01, 5.0, theta0=0.1)
    alpha = np.arctan(b / h)
    assert abs(r["alpha"] - alpha) < 1e-15
    imp = np.asarray(r["impacts"])
    assert len(imp) >= 3
    np.testing.assert_allclose(imp[:, 2] / imp[:, 1], 1 - 1.5 * np.sin(alpha) ** 2, rtol=1e-12)
    assert r["t"].shape == r["theta"].shape == r["omega"].shape
    assert abs(r["theta"][0] - 0.1) < 1e-15 and np.max(np.abs(r["theta"])) <= 0.1 + 1e-12


def test_column_and_podium_histories_are_arrays():
    acc = 4.0 * np.sin(2 * np.pi * np.arange(0, 3, 0.005) / 0.8)
    c = rocking.column(10.0, 2.0, 0.8, 4.0, 1.0, 12.0, 0.02, acc, 0.005, 3.0)
    assert c["t"].shape == c["theta"].shape == c["u"].shape and len(c["t"]) > 100
    p = rocking.podium(0.12225, 0.5, 3.214, acc, 0.005, 3.0)
    assert p["t"].shape == p["theta"].shape == p["phi"].shape
    assert np.all(p["theta"] >= -1e-12)
