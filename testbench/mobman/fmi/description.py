"""Finding the FMUs and reading what their model descriptions say: the folder of an edition,
the closed loop's three ``.fmu`` files by role, the variables' names and the checks of the
values a user sets.
"""

import functools
import os
import re
from pathlib import Path

from fmpy import read_model_description

from mobman.core.docstrings import FMUS, PLATFORM, parameters


def read_description(path):
    """The model description of the ``.fmu`` (or XML) at ``path``, read as fmpy reads it; a file
    that is not one is a one-line ``ValueError`` naming the file and the part at fault: not a
    zip archive, no ``modelDescription.xml``, XML that breaks (at which line and column), an FMI
    version this test-bench does not run, or the first of the schema's objections.

    Parameters
    ----------
    path : str or path-like
        An ``.fmu`` file or a ``modelDescription.xml``.

    Returns
    -------
    fmpy.model_description.ModelDescription
    """
    stat = os.stat(path)
    return _read_description(os.path.realpath(path), stat.st_mtime_ns, stat.st_size)


@functools.lru_cache(maxsize=64)
def _read_description(path, _mtime_ns, _size):
    """:func:`read_description` of a file as it is (a rebuilt file is read again): a command
    asks for the same three descriptions a dozen times before its first run, each a zip read and
    a schema check."""
    from fmpy.model_description import ValidationError

    where, xml = _description_bytes(Path(path))
    version = _declared_version(where, xml)
    try:
        return read_model_description(path)
    except ValidationError as exc:
        more = f" (and {len(exc.problems) - 1} more)" if len(exc.problems) > 1 else ""
        first = exc.problems[0] if exc.problems else "no reason given"
        raise ValueError(f"{where} breaks the FMI {version} schema: {first}{more}") from None


_REBUILD = "rebuild it with `make fmus`"


def _description_bytes(path):
    """``(where, bytes)`` of the model description at ``path``: ``where`` names it in messages."""
    import zipfile

    if path.suffix.lower() != ".fmu" and path.is_file() and not zipfile.is_zipfile(path):
        return str(path), path.read_bytes()
    try:
        with zipfile.ZipFile(path) as archive:
            return f"{path}: modelDescription.xml", archive.read("modelDescription.xml")
    except (zipfile.BadZipFile, KeyError) as exc:
        why = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        raise ValueError(f"{path} is not a valid .fmu ({why}); {_REBUILD}") from None


def _declared_version(where, xml):
    """The ``fmiVersion`` the XML declares, after checking that it parses and is one of 2.0, 3.x."""
    from lxml import etree

    try:
        root = etree.fromstring(xml)
    except etree.XMLSyntaxError as exc:
        line, column = exc.position
        why = re.sub(r", line \d+, column \d+$", "", exc.msg)  # lxml repeats the position
        raise ValueError(f"{where} breaks at line {line}, column {column} ({why}); {_REBUILD}") from None
    if root.tag != "fmiModelDescription":
        raise ValueError(f"{where} is not an FMI model description (its root is <{root.tag}>)")
    version = root.get("fmiVersion")
    if version != "2.0" and not (version or "").startswith("3."):
        declared = f'declares fmiVersion="{version}"' if version else "declares no fmiVersion"
        raise ValueError(f"{where} {declared}: this test-bench runs FMI 2.0 and 3.0 FMUs")
    return version


#: Where a wheel carries the FMUs (`make wheel`), as package data.
PACKAGED = Path(__file__).resolve().parents[1] / "fmus"


def fmu_dir(fmus=None, fmi_version=2):
    """The directory of the FMUs: ``fmus`` itself, the folder of ``fmus["plant"]`` when it is a
    dict of paths, ``$MOBMAN_FMUS``, the FMUs an installed wheel carries, or the repository's
    ``dist/``; for ``fmi_version=3``, the ``fmi3/`` folder of the last three (where ``make
    fmus`` writes the FMI 3.0 editions).

    Parameters
    ----------
    fmus : str, path-like or dict, optional
        A directory, or a dict of paths by role (``"plant"``, ``"controller"``,
        ``"trajectory"``).
    fmi_version : {2, 3}
        The edition.

    Returns
    -------
    pathlib.Path
    """
    if isinstance(fmus, dict):
        return Path(fmus["plant"]).parent
    if fmus is not None:
        return Path(fmus)
    edition = "fmi3" if int(fmi_version) == 3 else ""
    env = os.environ.get("MOBMAN_FMUS")
    if env:
        return Path(env) / edition
    if (PACKAGED / "mobman_plant.fmu").exists():
        return PACKAGED / edition
    return Path(__file__).resolve().parents[3] / "dist" / edition


#: The model identifier of each role of the closed loop, per platform: the paper's differential
#: drive (``"diff"``) and the car-like platform of spec §8 (``"car"``); one trajectory plans both.
MODEL_IDENTIFIERS = {
    "diff": {"plant": "mobman_plant", "controller": "mobman_controller", "trajectory": "mobman_trajectory"},
    "car": {
        "plant": "mobman_car_plant",
        "controller": "mobman_car_controller",
        "trajectory": "mobman_trajectory",
    },
}


def find_fmus(dist=None, fmi_version=2, platform="diff"):
    """Paths of the closed loop's three FMUs of ``platform`` in ``dist`` (default:
    :func:`fmu_dir` of the edition).

    Parameters
    ----------
    dist : str or path-like, optional
        The directory (see :func:`fmu_dir`).
    fmi_version : {2, 3}
        The edition.
    platform : {"diff", "car"}
        The differential drive or the car-like platform.

    Returns
    -------
    dict
        ``{"plant": path, "controller": path, "trajectory": path}``.

    Raises
    ------
    FileNotFoundError
        If one is missing (build them with ``make fmus``).
    ValueError
        If ``fmi_version`` is not 2 or 3, or ``platform`` not ``"diff"`` or ``"car"``.
    """
    if int(fmi_version) not in (2, 3):
        raise ValueError(f"fmi_version must be 2 or 3, not {fmi_version}")
    if platform not in MODEL_IDENTIFIERS:
        raise ValueError(f"platform must be one of {tuple(MODEL_IDENTIFIERS)}, not {platform!r}")
    root = fmu_dir(dist, fmi_version)
    paths = {}
    for role, model_identifier in MODEL_IDENTIFIERS[platform].items():
        path = root / f"{model_identifier}.fmu"
        if not path.exists():
            raise FileNotFoundError(f"{path} is missing: build the FMUs with `make fmus`")
        paths[role] = path
    return paths


def edition_dir(fmus, fmi_version):
    """The directory of the FMUs of edition ``fmi_version`` (:func:`fmu_dir`); a directory that
    holds the other edition is a ``ValueError`` saying where the right one is.

    Parameters
    ----------
    fmus : str, path-like or dict, optional
        As for :func:`fmu_dir`.
    fmi_version : {2, 3}

    Returns
    -------
    pathlib.Path
    """
    path = fmu_dir(fmus, fmi_version)
    plant = path / "mobman_plant.fmu"
    if plant.exists():
        found = 3 if read_description(plant).fmiVersion.startswith("3") else 2
        if found != int(fmi_version):
            hint = f"; the FMI 3.0 editions are in {path / 'fmi3'}" if int(fmi_version) == 3 else ""
            raise ValueError(f"--fmi {fmi_version}, but {plant} is the FMI {found}.0 edition{hint}")
    return path


#: What ``trajectory.platform = N`` plans, and the option that runs that plan.
PLATFORM_OPTION = {
    1: ("diff", "the differential drive", "leave out --platform car"),
    2: ("car", "the car-like platform", "run it with --platform car"),
}


@parameters(FMUS, PLATFORM)
def variable_names(fmus, fmi_version, platform, role):
    """The variable names of ``role``'s FMU on ``platform``, or None when it cannot be read (a
    run then says what is wrong).

    Parameters
    ----------
    fmi_version : {2, 3}
    role : {"plant", "controller", "trajectory"}

    Returns
    -------
    set of str or None
    """
    import zipfile

    try:
        return {v.name for v in read_description(find_fmus(fmus, fmi_version, platform)[role]).modelVariables}
    except (OSError, ValueError, KeyError, zipfile.BadZipFile):
        return None


@parameters(FMUS, PLATFORM)
def check_settings(settings, fmus, fmi_version, platform):
    """Each ``(role, name, value)`` of ``settings`` names a variable of the FMU that runs on
    ``platform``: a plan of the other platform, or a variable only the other platform's FMU
    has, is a ``ValueError`` naming the option that runs it.

    Parameters
    ----------
    settings : iterable of (str, str, float)
        ``(role, variable name, value)``, as ``--set role.name=value`` gives them.
    fmi_version : {2, 3}

    Raises
    ------
    ValueError
        Naming the option (``--platform``) under which the setting would run.
    """
    other = "car" if platform == "diff" else "diff"
    for role, name, value in settings:
        if role == "trajectory" and name == "platform" and value in PLATFORM_OPTION:
            runs, what, fix = PLATFORM_OPTION[int(value)]
            if runs != platform:
                raise ValueError(f"--set trajectory.platform={value:g} plans {what}: {fix}")
            continue
        names = variable_names(fmus, fmi_version, platform, role)
        if names is None or name in names:
            continue
        hint = ""
        if name in (variable_names(fmus, fmi_version, other, role) or ()):
            hint = f"; {MODEL_IDENTIFIERS[other][role]} has it (--platform {other})"
        raise ValueError(
            f"--set {role}.{name}: {MODEL_IDENTIFIERS[platform][role]} has no variable {name}{hint}"
        )
