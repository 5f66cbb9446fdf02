"""Sizes of what a user downloads: each ``.fmu`` and the binaries inside it.

``mobman bench`` prints them and a test compares them with the figures the README quotes, so
the two cannot drift apart.
"""

import zipfile
from pathlib import Path

from mobman.fmu import fmu_dir

#: The binaries an ``.fmu`` carries, by file suffix.
KINDS = {".so": "linux", ".dll": "windows"}


def sizes(fmus=None, fmi_version=2):
    """``{kind: [bytes, ...]}`` over the ``.fmu`` files of a directory: ``"fmu"`` the archives,
    ``".so"`` and ``".dll"`` the libraries in their ``binaries/`` folders (uncompressed).

    Parameters
    ----------
    fmus : path-like, optional
        The directory of the ``.fmu`` files (default: :func:`mobman.fmu.fmu_dir`).
    fmi_version : {2, 3}
        The edition, when ``fmus`` is not given.
    """
    out = {"fmu": [], **{suffix: [] for suffix in KINDS}}
    for path in sorted(Path(fmu_dir(fmus, fmi_version)).glob("*.fmu")):
        out["fmu"].append(path.stat().st_size)
        with zipfile.ZipFile(path) as z:
            for info in z.infolist():
                suffix = Path(info.filename).suffix
                if info.filename.startswith("binaries/") and suffix in KINDS:
                    out[suffix].append(info.file_size)
    return out


def format_sizes(found):
    """One line: the range of each kind in MB (1e6 bytes).

    Parameters
    ----------
    found : dict
        ``{kind: [bytes, ...]}`` (:func:`sizes`).

    Returns
    -------
    str
    """

    def span(values):
        low, high = min(values) / 1e6, max(values) / 1e6
        return f"{low:.2f} MB" if f"{low:.2f}" == f"{high:.2f}" else f"{low:.2f}-{high:.2f} MB"

    parts = [
        f"each {kind} {span(v)}"
        for kind, v in (("`.so`", found[".so"]), ("`.dll`", found[".dll"]), ("`.fmu`", found["fmu"]))
        if v
    ]
    return ", ".join(parts)
