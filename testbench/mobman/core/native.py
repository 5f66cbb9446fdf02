"""Where the project's compiled helper libraries are: the executor of the master's call schedule
(``fmu/executor``) and the identification's regressors (``fmu/identify``).

A library ``mobman_<name>`` is looked for in ``$MOBMAN_<NAME>`` (a file), beside the package in
``mobman/lib/`` (a wheel carries it there), then in the checkout's ``target/release`` (``make
build``, ``make demo``).

"""

import os
import sys
from pathlib import Path


def file_name(name):
    """The library's file name on this system: ``libmobman_<name>.so`` or ``mobman_<name>.dll``.

    Parameters
    ----------
    name : str
        ``"executor"`` or ``"identify"``.

    Returns
    -------
    str
    """
    return f"mobman_{name}.dll" if sys.platform == "win32" else f"libmobman_{name}.so"


def library_path(name):
    """Where the library ``mobman_<name>`` is, or None.

    Parameters
    ----------
    name : str
        ``"executor"`` or ``"identify"``.

    Returns
    -------
    pathlib.Path or None
    """
    env = os.environ.get(f"MOBMAN_{name.upper()}")
    candidates = [Path(env)] if env else []
    package = Path(__file__).resolve().parents[1]
    target = package.parents[1] / "target"
    file = file_name(name)
    candidates += [package / "lib" / file, target / "release" / file]
    return next((p for p in candidates if p.is_file()), None)
