"""OpenSeesPy's interface on seisfe.

Every command of seisfe's Tcl front end (``seisfe compatibility`` lists them) is a function
here with OpenSeesPy's name, arguments and return values::

    import seisfe.opensees as ops
    ops.model('basic', '-ndm', 2, '-ndf', 3)
    ops.node(1, 0.0, 0.0)
    ...
    ok = ops.analyze(10, 0.01)        # int, 0 on success
    periods = ops.eigen(3)            # list of eigenvalues
    u = ops.nodeDisp(2, 1)            # float; nodeDisp(2) gives the list

The words go to the same ``seisfe_cli::Session``, command table and registry as the Tcl
front end's, so a script gives the numbers and the errors of its Tcl twin: a bad command
raises :class:`OpenSeesError` whose message names the command and the argument.

Arguments: numbers (ints, floats, numpy scalars), strings, and lists, tuples or numpy arrays
of them (flattened, so ``timeSeries('Path', 1, '-dt', dt, '-values', *acc)`` and
``..., '-values', acc)`` both work). Blocks: ``section('Fiber', tag)`` opens a fiber section
that the following ``patch``/``layer``/``fiber`` calls fill, and ``pattern('Plain', tag,
ts)`` a load pattern filled by ``load``/``sp``, as in OpenSeesPy.

``python -m seisfe.opensees script.py [args]`` runs a script written for OpenSeesPy
(``import openseespy.opensees as ops``) unchanged.
"""

import atexit
import numbers

from seisfe import _seisfe

__all__ = []

#: The error of a failed command (the front end's message: command, argument, problem).
OpenSeesError = _seisfe.SeisfeError

# The block a command opened (the commands that fill it) and how it is closed.
_END_BODY = "__endbody"
_BLOCK_MEMBERS = {
    "section": frozenset({"patch", "layer", "fiber"}),
    "pattern": frozenset({"groundMotion", "imposedMotion", "imposedSupportMotion"}),
}
# Block commands whose type word needs the (empty) body OpenSeesPy does not write.
_BODY_TYPES = {
    "section": frozenset({"Fiber", "fiberSec"}),
    "pattern": frozenset({"MultipleSupport"}),
}

_session = _seisfe.Session()
_open_block = None


def _word(command, position, value):
    if isinstance(value, str):
        return [value]
    if isinstance(value, bool):
        return [str(int(value))]
    if isinstance(value, numbers.Integral):
        return [str(int(value))]
    if isinstance(value, numbers.Real):
        # shortest round-trip form, as Tcl writes a double
        return [repr(float(value))]
    if hasattr(value, "tolist"):  # numpy arrays and scalars
        value = value.tolist()
        if not isinstance(value, list):
            return _word(command, position, value)
    if isinstance(value, (list, tuple)):
        words = []
        for v in value:
            words.extend(_word(command, position, v))
        return words
    raise OpenSeesError(
        f"{command}: argument {position} ({value!r}) is not a number, a string or a list of them"
    )


def _words(command, args):
    words = []
    for i, a in enumerate(args, start=1):
        words.extend(_word(command, i, a))
    return words


def _is_number(word):
    try:
        float(word)
    except ValueError:
        return False
    return True


def _group_lists(words, options):
    """Joins the numbers after each option of `options` into one word (a Tcl list)."""
    out, i = [], 0
    while i < len(words):
        w = words[i]
        out.append(w)
        i += 1
        if w in options:
            j = i
            while j < len(words) and _is_number(words[j]):
                j += 1
            out.append(" ".join(words[i:j]))
            i = j
    return out


def _call(name, words):
    """Runs one command of the front end; returns its reply string."""
    global _open_block
    if _open_block is not None and name not in _open_block:
        _open_block = None
        _session.run(_END_BODY, [])
    opens, value = _session.run(name, words)
    if opens:
        _open_block = _BLOCK_MEMBERS[name]
        return ""
    return value


def _run(name, args):
    words = _words(name, args)
    if name in _BODY_TYPES and words and words[0] in _BODY_TYPES[name]:
        words.append("")
    if name == "timeSeries":
        words = _group_lists(words, ("-values", "-time"))
    return _call(name, words)


def _number(word):
    try:
        return int(word)
    except ValueError:
        return float(word)


def _floats(reply):
    return [float(w) for w in reply.split()]


def _ints(reply):
    return [int(w) for w in reply.split()]


def _generic(reply):
    """None for an empty reply, a number for one word, a list for several."""
    words = reply.split()
    if not words:
        return None
    if len(words) == 1:
        try:
            return _number(words[0])
        except ValueError:
            return words[0]
    try:
        return [_number(w) for w in words]
    except ValueError:
        return reply


def _scalar_or_list(n_args):
    """A float when the component is named (`n_args` arguments or more), else a list."""

    def convert(reply, args):
        values = _floats(reply)
        if len(args) >= n_args and len(values) == 1:
            return values[0]
        return values

    return convert


# OpenSeesPy's return values, by command (the others: `_generic`).
_RETURNS = {
    "analyze": lambda r, a: int(r),
    "eigen": lambda r, a: _floats(r),
    "getTime": lambda r, a: float(r),
    "testIter": lambda r, a: int(r),
    "testNorm": lambda r, a: _floats(r),
    "getNodeTags": lambda r, a: _ints(r),
    "getEleTags": lambda r, a: _ints(r),
    "getPID": lambda r, a: int(r),
    "getNP": lambda r, a: int(r),
    "eleResponse": lambda r, a: _floats(r),
    "nodeDisp": _scalar_or_list(2),
    "nodeVel": _scalar_or_list(2),
    "nodeAccel": _scalar_or_list(2),
    "nodeReaction": _scalar_or_list(2),
    "nodeCoord": _scalar_or_list(2),
    "nodeEigenvector": _scalar_or_list(3),
    "getLoadFactor": lambda r, a: float(r),
    "getStrain": lambda r, a: float(r),
    "getStress": lambda r, a: float(r),
    "getTangent": lambda r, a: float(r),
}

# Front-end commands under another name in OpenSeesPy (`print` would shadow the builtin).
_PY_NAMES = {"print": "printModel"}


def _make(name):
    convert = _RETURNS.get(name)

    def command(*args):
        reply = _run(name, args)
        if convert is not None:
            return convert(reply, args)
        return _generic(reply)

    py_name = _PY_NAMES.get(name, name)
    command.__name__ = command.__qualname__ = py_name
    command.__doc__ = f"OpenSees `{name}` on seisfe (see `seisfe compatibility` for its forms)."
    return py_name, command


for _name, _block in _seisfe.commands():
    _py_name, _fn = _make(_name)
    globals()[_py_name] = _fn
    __all__.append(_py_name)


def version():
    """The version string: seisfe's, in place of OpenSees's."""
    import seisfe

    return "seisfe " + seisfe.__version__


__all__ += ["version", "OpenSeesError"]


def _close():
    # recorders keep their output (envelopes) to the end: write it, as OpenSees does at exit
    try:
        _call("wipe", [])
    except OpenSeesError:
        pass


atexit.register(_close)
