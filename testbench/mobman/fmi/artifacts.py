"""Sizes of what a user downloads: each ``.fmu`` and the binaries inside it.

``mobman bench`` prints them and a test compares them with the figures the platforms page
(``docs/explanation/platforms.md``) quotes, so the two cannot drift apart.

"""

import zipfile
from pathlib import Path

from mobman.fmi.description import fmu_dir

#: The binaries an ``.fmu`` carries, by the ``binaries/`` folder of either edition, and how a
#: line names them.
KINDS = {
    "linux64": "x86-64 `.so`",
    "x86_64-linux": "x86-64 `.so`",
    "win64": "`.dll`",
    "x86_64-windows": "`.dll`",
    "aarch64-linux": "aarch64 `.so`",
}


def sizes(fmus=None, fmi_version=2):
    """``{kind: [bytes, ...]}`` over the ``.fmu`` files of a directory: ``"fmu"`` the archives,
    each of :data:`KINDS`' names the libraries in its ``binaries/`` folders (uncompressed).

    Parameters
    ----------
    fmus : path-like, optional
        The directory of the ``.fmu`` files (default: :func:`mobman.fmi.description.fmu_dir`).
    fmi_version : {2, 3}
        The edition, when ``fmus`` is not given.
    """
    out = {"fmu": [], **{kind: [] for kind in KINDS.values()}}
    for path in sorted(Path(fmu_dir(fmus, fmi_version)).glob("*.fmu")):
        out["fmu"].append(path.stat().st_size)
        with zipfile.ZipFile(path) as z:
            for info in z.infolist():
                parts = Path(info.filename).parts
                if len(parts) == 3 and parts[0] == "binaries" and parts[1] in KINDS:
                    out[KINDS[parts[1]]].append(info.file_size)
    return out


def format_sizes(found, digits=2):
    """One line: the range of each kind in MB (1e6 bytes).

    Parameters
    ----------
    found : dict
        ``{kind: [bytes, ...]}`` (:func:`sizes`).
    digits : int, optional
        Decimals of the megabytes (the documentation quotes one, which a change of a few
        kilobytes leaves as it is; ``mobman bench`` prints two).

    Returns
    -------
    str
    """

    def span(values):
        low, high = (f"{v / 1e6:.{digits}f}" for v in (min(values), max(values)))
        return f"{low} MB" if low == high else f"{low}-{high} MB"

    kinds = [*dict.fromkeys(KINDS.values()), "fmu"]
    parts = [f"each {'`.fmu`' if k == 'fmu' else k} {span(found[k])}" for k in kinds if found[k]]
    return ", ".join(parts)
