"""``python -m seisfe.opensees script.py [args]``: runs a script written for OpenSeesPy on
seisfe, unchanged.

The script's ``import openseespy.opensees as ops`` (or ``from openseespy.opensees import *``,
or the platform packages ``openseespylinux.opensees`` ...) resolves to :mod:`seisfe.opensees`
for the run: the names are entered in ``sys.modules`` before the script starts. ``sys.argv``
is ``[script, args...]`` and the script's folder is first on ``sys.path``, as for
``python script.py``.
"""

import os
import runpy
import sys
import types

import seisfe.opensees

#: The OpenSeesPy packages whose ``opensees`` module the run replaces.
PACKAGES = ("openseespy", "openseespylinux", "openseespywin", "openseespymac")


def alias_openseespy():
    """Makes ``<package>.opensees`` (and ``<package>``) of every name in PACKAGES resolve to
    seisfe.opensees."""
    for name in PACKAGES:
        package = types.ModuleType(name, f"{name}, resolved to seisfe.opensees by seisfe")
        package.__path__ = []
        package.opensees = seisfe.opensees
        sys.modules[name] = package
        sys.modules[name + ".opensees"] = seisfe.opensees


def main(argv=None):
    """Runs ``argv[0]`` (a Python script) with the arguments that follow; returns the exit
    status."""
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: python -m seisfe.opensees script.py [args...]", file=sys.stderr)
        return 0 if argv else 2
    script = argv[0]
    if not os.path.isfile(script):
        print(f"seisfe.opensees: cannot open '{script}'", file=sys.stderr)
        return 2
    alias_openseespy()
    sys.argv = list(argv)
    sys.path.insert(0, os.path.dirname(os.path.abspath(script)))
    runpy.run_path(script, run_name="__main__")
    return 0


if __name__ == "__main__":
    sys.exit(main())
