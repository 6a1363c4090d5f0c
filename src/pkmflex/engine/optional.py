"""The optional dependencies, loaded on first use, and the extra that installs each.

Every module of pkmflex that needs a library beyond NumPy, Numba and ruckig loads it here, so
that a missing one is named with its extra in one wording: ``require("scipy", "integrating
with an adaptive method")`` raises ``ImportError: integrating with an adaptive method needs
scipy: pip install pkmflex[motion]``.
"""

from __future__ import annotations

import sys

#: The extra of ``pyproject.toml`` that installs each optional library (by import name).
EXTRAS = {
    "matplotlib": "plot",
    "PIL": "plot",
    "pyarrow": "io",
    "scipy": "motion",
    "pandas": "sweep",
    "dask": "sweep",
    "distributed": "sweep",
    "tqdm": "sweep",
    "ruckig": None,  # a core dependency: named, in case an installation lost it
}


def _load(module: str):
    """The module ``module``, imported through ``__import__`` as an import statement would be
    (so that what hides a library from import statements hides it here too)."""
    __import__(module)
    return sys.modules[module]


def hint(module: str, extra: str | None = None) -> str:
    """How to install ``module``: ``pip install pkmflex[extra]``, the same for a source
    checkout, and ``[all]``, which has every extra a user needs (or pkmflex itself)."""
    top = module.split(".")[0]
    extra = EXTRAS.get(top) if extra is None else extra
    if not extra:
        return f"pip install pkmflex (or pip install {top})"
    return (
        f"pip install pkmflex[{extra}] (in a source checkout: pip install -e '.[{extra}]'; "
        "pkmflex[all] has every extra, and make reproduce installs it)"
    )


def require(module: str, what: str, extra: str | None = None, alternative: str = ""):
    """Import and return ``module`` (a dotted name gives that submodule).

    Parameters
    ----------
    module : str
        Import name, e.g. ``"scipy.integrate"``.
    what : str
        What needs it, for the message (``"a sweep"``).
    extra : str, optional
        The extra to name; default the one of :data:`EXTRAS`.
    alternative : str
        Appended to the hint, e.g. ``' (or use method="RK4")'``.

    Raises
    ------
    ImportError
        ``"{what} needs {library}: pip install pkmflex[{extra}]"``.
    """
    try:
        return _load(module)
    except ImportError:
        top = module.split(".")[0]
        raise ImportError(f"{what} needs {top}: {hint(module, extra)}{alternative}") from None


def available(module: str):
    """The module if it imports, else None (for a faster path where one is optional)."""
    try:
        return _load(module)
    except ImportError:
        return None


def pyplot():
    """``matplotlib.pyplot`` on the non-interactive Agg backend (extra ``plot``)."""
    matplotlib = require("matplotlib", "drawing figures", alternative=" (or pkmflex[all])")
    matplotlib.use("Agg")
    return _load("matplotlib.pyplot")
