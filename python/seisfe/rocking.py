"""The rocking ensembles and single-system solvers of seisfe on numpy arrays.

Ensembles (``seisfe-gpu``: one fixed-step scheme on every backend, ``backend='cpu'``,
``'wgpu'`` or ``'auto'``): :func:`block_ensemble` (rigid blocks, Eq. 4.3-4.10),
:func:`column_ensemble` (deformable column-foundations, Eq. 4.11-4.27) and
:func:`podium_ensemble` (wobbling podiums, Eq. 4.39-4.42). Parameters are given per system
(arrays, or scalars broadcast to every system), records as arrays of ground accelerations
(m/s^2) sampled at ``dt`` (one record: a 1-D array; several: a 2-D array or a list of 1-D
arrays). They run with the GIL released; ``progress(done, total)`` is called every
``progress_interval`` seconds, and Ctrl-C (or an exception raised by ``progress``) cancels
the run and is raised (KeyboardInterrupt).

Single systems (``seisfe-rocking``, adaptive integration with located events):
:func:`rigid_block`, :func:`column`, :func:`podium` return the time histories as arrays.

Every result is a dict of numpy arrays (and a few scalars and strings).
"""

import numpy as np

from seisfe import _seisfe

#: The error of a bad parameter or a failed run (names the system and the parameter).
SeisfeError = _seisfe.SeisfeError

G = 9.81

__all__ = [
    "G",
    "SeisfeError",
    "read_record",
    "block_from_dimensions",
    "block_ensemble",
    "column_ensemble",
    "podium_ensemble",
    "rigid_block",
    "column",
    "podium",
]


def read_record(path):
    """``(dt, accel)`` of a record file (PEER AT2 and the other formats seisfe reads), the
    accelerations in m/s^2 as an array."""
    dt, acc = _seisfe.read_record(str(path))
    return dt, np.asarray(acc)


def block_from_dimensions(b, h, g=G):
    """``(p, alpha)`` of blocks of half-width ``b`` and half-height ``h`` (m):
    ``p = sqrt(3 g / (4 R))``, ``R = sqrt(b^2 + h^2)``, ``alpha = atan(b / h)``."""
    b, h = np.asarray(b, dtype=float), np.asarray(h, dtype=float)
    return np.sqrt(3.0 * g / (4.0 * np.hypot(b, h))), np.arctan(b / h)


def _records(records):
    if isinstance(records, np.ndarray) and records.ndim == 1:
        return [records.astype(float).tolist()]
    if isinstance(records, np.ndarray) and records.ndim == 2:
        return records.astype(float).tolist()
    out = [np.asarray(r, dtype=float) for r in records]
    if any(r.ndim != 1 for r in out):
        raise SeisfeError("records: each record must be a 1-D array of accelerations")
    return [r.tolist() for r in out]


def _per_system(n, **values):
    """Each value broadcast to n systems, as lists."""
    out = {}
    for name, v in values.items():
        a = np.asarray(v)
        if a.ndim == 0:
            a = np.full(n, a.item())
        if a.ndim != 1 or len(a) != n:
            raise SeisfeError(
                f"parameter '{name}': expected a scalar or {n} values (one per system), got shape {a.shape}"
            )
        out[name] = a.tolist()
    return out


def _options(t_end, substeps, g, rest_velocity, max_events_per_step, newton_iterations,
             overturn_angle, history, history_every):
    return dict(
        t_end=t_end,
        substeps=substeps,
        g=g,
        rest_velocity=rest_velocity,
        max_events_per_step=max_events_per_step,
        newton_iterations=newton_iterations,
        overturn_angle=overturn_angle,
        history_systems=None if history is None else [int(i) for i in history],
        history_every=history_every,
    )


def _arrays(result, keep=("backend", "precision", "n_steps", "histories")):
    return {k: (v if k in keep else np.asarray(v)) for k, v in result.items()}


def block_ensemble(p, alpha, records, dt, *, restitution=None, theta0=0.0, omega0=0.0,
                   motion=0, backend="cpu", threads=None, progress=None,
                   progress_interval=0.1, t_end=None, substeps=None, g=None,
                   rest_velocity=None, max_events_per_step=None, newton_iterations=None,
                   overturn_angle=None, history=None, history_every=1):
    """N rigid blocks (frequency parameter ``p``, slenderness ``alpha``; restitution default
    Housner's ``1 - 1.5 sin^2 alpha``) at rest or released from ``theta0, omega0``, block i
    under ``records[motion[i]]``.

    Returns ``peak, peak_time, overturned, overturn_time, impacts, final_theta,
    final_omega, final_at_rest, alpha`` (arrays of N), ``histories`` (a list of dicts
    ``system, t, theta, omega`` for the systems in ``history``), ``backend``,
    ``precision``, ``n_steps``.
    """
    p = np.atleast_1d(np.asarray(p, dtype=float))
    n = len(p)
    a = np.asarray(_per_system(n, alpha=alpha)["alpha"])
    if restitution is None:
        restitution = 1.0 - 1.5 * np.sin(a) ** 2
    v = _per_system(n, alpha=a, restitution=restitution, theta0=theta0, omega0=omega0,
                    motion=np.asarray(motion, dtype=np.int64))
    r = _seisfe.block_ensemble(
        p.tolist(), v["alpha"], v["restitution"], v["theta0"], v["omega0"], v["motion"],
        _records(records), float(dt),
        _options(t_end, substeps, g, rest_velocity, max_events_per_step, newton_iterations,
                 overturn_angle, history, history_every),
        backend, threads, progress, progress_interval)
    out = _arrays(r)
    out["histories"] = [
        dict(system=s, t=np.asarray(t), theta=np.asarray(th), omega=np.asarray(om))
        for s, t, th, om in r["histories"]
    ]
    return out


def column_ensemble(m, m_b, I_bc, H, b, wn, xi, records, dt, *, g=G, initial=None,
                    motion=0, scale=1.0, mechanism="full_contact", backend="cpu",
                    threads=None, progress=None, progress_interval=0.1, t_end=None,
                    substeps=None, rest_velocity=None, max_events_per_step=None,
                    newton_iterations=None, overturn_angle=None):
    """N column-foundations (deck mass ``m``, foundation mass ``m_b`` and inertia ``I_bc``,
    height ``H``, half-width ``b``, fixed-base frequency ``wn``, damping ratio ``xi``,
    gravity ``g``) from ``initial`` rows ``[theta, theta', u, u']`` (default at rest),
    system i under ``scale[i] * records[motion[i]]``; ``mechanism`` ``'full_contact'``
    or ``'check_uplift'``.

    Returns ``peak_theta, peak_theta_time, peak_drift, peak_drift_time, overturned,
    overturn_time, impacts, final_state`` (N x 4), ``final_in_contact, alpha, height``,
    ``backend``, ``precision``, ``n_steps``.
    """
    n = max(np.size(x) for x in (m, m_b, I_bc, H, b, wn, xi, g, motion, scale))
    v = _per_system(n, m=m, m_b=m_b, I_bc=I_bc, H=H, b=b, wn=wn, xi=xi, g=g, scale=scale,
                    motion=np.asarray(motion, dtype=np.int64))
    params = np.column_stack([v[k] for k in ("m", "m_b", "I_bc", "H", "b", "wn", "xi", "g")])
    init = np.zeros((n, 4)) if initial is None else np.broadcast_to(
        np.asarray(initial, dtype=float), (n, 4))
    mech = [mechanism] * n if isinstance(mechanism, str) else list(mechanism)
    r = _seisfe.column_ensemble(
        params.tolist(), init.tolist(), v["motion"], v["scale"], mech, _records(records),
        float(dt),
        _options(t_end, substeps, None, rest_velocity, max_events_per_step,
                 newton_iterations, overturn_angle, None, None),
        backend, threads, progress, progress_interval)
    return _arrays(r)


def podium_ensemble(b, h, gamma, records, dt, *, g=G, band_fraction=1e-3, x=0, y=-1,
                    scale=1.0, backend="cpu", threads=None, progress=None,
                    progress_interval=0.1, t_end=None, substeps=None, rest_velocity=None,
                    max_events_per_step=None, newton_iterations=None, overturn_angle=None):
    """N podiums (column base radius ``b``, half-height ``h``, mass ratio ``gamma``) at rest,
    podium i under ``scale[i] * records[x[i]]`` in x and ``records[y[i]]`` in y (``y < 0``:
    none), with the asymptotic law below ``band_fraction * alpha``.

    Returns ``peak_tilt, peak_time, peak_displacement, impacts, overturned,
    overturn_time`` (NaN where not overturned), ``backend``, ``n_steps``.
    """
    n = max(np.size(v) for v in (b, h, gamma, g, band_fraction, x, y, scale))
    v = _per_system(n, b=b, h=h, gamma=gamma, g=g, band_fraction=band_fraction, scale=scale,
                    x=np.asarray(x, dtype=np.int64), y=np.asarray(y, dtype=np.int64))
    params = np.column_stack([v[k] for k in ("b", "h", "gamma", "g")])
    r = _seisfe.podium_ensemble(
        params.tolist(), v["band_fraction"], v["x"], v["y"], v["scale"], _records(records),
        float(dt),
        _options(t_end, substeps, None, rest_velocity, max_events_per_step,
                 newton_iterations, overturn_angle, None, None),
        backend, threads, progress, progress_interval)
    return _arrays(r)


def _history(r, state):
    out = {k: np.asarray(v) for k, v in r.items() if k not in ("overturned", "alpha")}
    out["overturned"] = r["overturned"]
    out["alpha"] = r["alpha"]
    if state is not None:
        y = out.pop("y").reshape(-1, 4)
        for i, name in enumerate(state):
            out[name] = y[:, i]
    return out


def rigid_block(b, h, accel, dt, t_end, *, restitution=None, g=None, theta0=0.0,
                omega0=0.0, output_dt=1e-3, rtol=1e-10, atol=1e-12, overturn_angle=None):
    """One rigid block of half-width ``b``, half-height ``h`` (m) under ``accel`` (m/s^2,
    step ``dt``) to ``t_end``: ``t, theta, omega`` (every ``output_dt`` and at every
    event), ``impacts`` (rows ``t, omega_before, omega_after``), ``uplifts`` (rows ``t,
    side``), ``overturned`` (time or None), ``alpha``."""
    r = _seisfe.rigid_block(float(b), float(h), np.asarray(accel, dtype=float).tolist(),
                            float(dt), float(t_end), restitution, g, float(theta0),
                            float(omega0), float(output_dt), float(rtol), float(atol),
                            overturn_angle)
    return _history(r, None)


def column(m, m_b, I_bc, H, b, wn, xi, accel, dt, t_end, *, mechanism="full_contact",
           output_dt=1e-3, rtol=1e-10, atol=1e-12, overturn_angle=None):
    """One column-foundation from rest under ``accel`` (m/s^2, step ``dt``): ``t`` and
    ``theta, theta_dot, u, u_dot``, ``impacts`` (rows ``t, side_before``), ``uplifts``,
    ``overturned``, ``alpha``."""
    r = _seisfe.column([float(v) for v in (m, m_b, I_bc, H, b, wn, xi)],
                       np.asarray(accel, dtype=float).tolist(), float(dt), float(t_end),
                       mechanism, float(output_dt), float(rtol), float(atol), overturn_angle)
    return _history(r, ("theta", "theta_dot", "u", "u_dot"))


def podium(b, h, gamma, accel_x, dt, t_end, *, accel_y=None, band_fraction=1e-3,
           output_dt=1e-3, rtol=1e-10, atol=1e-12, overturn_angle=None):
    """One podium at rest under ``accel_x`` (and ``accel_y``), m/s^2, step ``dt``: ``t`` and
    ``theta, theta_dot, phi, phi_dot``, ``impacts`` (rows ``t, omega_before,
    omega_after``), ``uplifts`` (times), ``overturned``, ``alpha``."""
    ay = None if accel_y is None else np.asarray(accel_y, dtype=float).tolist()
    r = _seisfe.podium([float(b), float(h), float(gamma)],
                       np.asarray(accel_x, dtype=float).tolist(), float(dt), float(t_end),
                       ay, float(band_fraction), float(output_dt), float(rtol), float(atol),
                       overturn_angle)
    return _history(r, ("theta", "theta_dot", "phi", "phi_dot"))
