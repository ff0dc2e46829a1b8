"""seisfe from Python.

* :mod:`seisfe.opensees`: OpenSeesPy's interface on seisfe (``python -m seisfe.opensees
  script.py`` runs an OpenSeesPy script unchanged);
* :mod:`seisfe.rocking`: the rocking ensembles (rigid blocks, column-foundations, podiums;
  Cpu and Wgpu backends) and the single-system solvers, on numpy arrays.
"""

try:
    from importlib.metadata import version as _version

    __version__ = _version("seisfe")
except Exception:  # not installed as a distribution (e.g. a source tree on sys.path)
    __version__ = "0+unknown"
