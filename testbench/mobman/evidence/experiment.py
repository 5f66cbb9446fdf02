"""Our experiment format (``application/x-mobman-experiment+json``, described in
``docs/reference/experiments.md``) and the files an experiment names: SSP 1.0 parameter sets,
input and result CSVs.

An experiment is one JSON object: ``format`` ``"mobman-experiment"``, ``version``,
``interfaceType`` (``CoSimulation`` or ``ModelExchange``), ``startTime``, ``stopTime``,
``stepSize`` (the communication step; the output points in Model Exchange), ``outputInterval``
(the result's sampling), ``parameters`` (SSV files applied in order), optional ``inputs`` (a CSV),
``result`` (a CSV), ``tolerance`` (``relative``, optional ``absolute``) and, for Model Exchange,
``solver``: ``{"name": "Euler"}`` (explicit Euler at ``stepSize``) or ``{"name": "CVode",
"relativeTolerance": r}``. Every file name is relative to the experiment file.
"""

import csv
import io
import math
import posixpath
from dataclasses import dataclass
from xml.etree import ElementTree

import numpy as np

#: The MIME type of the format.
TYPE = "application/x-mobman-experiment+json"
#: The versions this module reads.
VERSIONS = ("1.0",)
#: The namespace of SSP 1.0 parameter values.
SSV_NAMESPACE = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
#: The interfaces an experiment can ask for.
INTERFACES = ("CoSimulation", "ModelExchange")
#: The Model Exchange solvers an experiment can ask for (fmpy's).
SOLVERS = ("Euler", "CVode")


@dataclass(frozen=True)
class Tolerance:
    """How far a simulated value may be from the reference: ``|sim - ref| <= absolute +
    relative * (|ref| + max |ref|)``, the maximum over the signal.

    Parameters
    ----------
    relative : float
    absolute : float
    """

    relative: float = 1e-6
    absolute: float = 0.0


@dataclass(frozen=True)
class Experiment:
    """One experiment, its file names resolved to archive members.

    Parameters
    ----------
    interface : {"CoSimulation", "ModelExchange"}
    start, stop, step, output_interval : float
        Seconds.
    parameters : tuple of str
        The SSV files, in the order they apply.
    inputs : str or None
        The input CSV.
    result : str
        The reference result CSV.
    tolerance : Tolerance
    solver : {"Euler", "CVode"}
        Model Exchange: explicit Euler at ``step``, or CVode.
    solver_tolerance : float or None
        CVode's relative tolerance.
    """

    interface: str
    start: float
    stop: float
    step: float
    output_interval: float
    parameters: tuple
    inputs: str | None
    result: str
    tolerance: Tolerance
    solver: str = "CVode"
    solver_tolerance: float | None = None


def _number(doc, key, where, positive=False, default=None):
    value = doc.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"{where}: {key} must be a finite number, not {value!r}")
    if positive and value <= 0:
        raise ValueError(f"{where}: {key} must be > 0, not {value!r}")
    return float(value)


def parse_experiment(doc, member):
    """An experiment from its parsed JSON.

    Parameters
    ----------
    doc : object
        The parsed file.
    member : str
        Its path in the archive (file names are relative to it).

    Returns
    -------
    Experiment

    Raises
    ------
    ValueError
        What is missing or wrong, naming the file.
    """
    if not isinstance(doc, dict) or doc.get("format") != "mobman-experiment":
        raise ValueError(f"{member}: not a mobman-experiment file")
    if doc.get("version") not in VERSIONS:
        raise ValueError(f"{member}: version {doc.get('version')!r}; this reads {', '.join(VERSIONS)}")
    interface = doc.get("interfaceType")
    if interface not in INTERFACES:
        raise ValueError(f"{member}: interfaceType must be one of {INTERFACES}, not {interface!r}")
    start = _number(doc, "startTime", member, default=0.0)
    stop = _number(doc, "stopTime", member)
    if stop <= start:
        raise ValueError(f"{member}: stopTime {stop:g} is not after startTime {start:g}")
    step = _number(doc, "stepSize", member, positive=True)
    interval = _number(doc, "outputInterval", member, positive=True, default=step)
    tolerance = doc.get("tolerance", {})
    if not isinstance(tolerance, dict):
        raise ValueError(f"{member}: tolerance must be an object")
    tolerance = Tolerance(
        _number(tolerance, "relative", member + " tolerance", default=1e-6),
        _number(tolerance, "absolute", member + " tolerance", default=0.0),
    )
    here = posixpath.dirname(member)

    def inside(name):
        if not isinstance(name, str) or not name:
            raise ValueError(f"{member}: a file name must be a non-empty string, not {name!r}")
        path = posixpath.normpath(posixpath.join(here, name))
        if path.startswith("../") or path.startswith("/") or "://" in name:
            raise ValueError(f"{member}: {name!r} points outside the archive")
        return path

    parameters = doc.get("parameters", [])
    if not isinstance(parameters, list):
        raise ValueError(f"{member}: parameters must be a list of SSV files")
    if "result" not in doc:
        raise ValueError(f"{member}: names no result")
    solver = doc.get("solver", {})
    if not isinstance(solver, dict) or solver.get("name", "CVode") not in SOLVERS:
        raise ValueError(f"{member}: solver must be an object naming one of {SOLVERS}")
    return Experiment(
        interface=interface,
        start=start,
        stop=stop,
        step=step,
        output_interval=interval,
        parameters=tuple(inside(p) for p in parameters),
        inputs=inside(doc["inputs"]) if doc.get("inputs") is not None else None,
        result=inside(doc["result"]),
        tolerance=tolerance,
        solver=solver.get("name", "CVode"),
        solver_tolerance=(
            _number(solver, "relativeTolerance", member + " solver", positive=True)
            if "relativeTolerance" in solver
            else None
        ),
    )


def _column(values):
    """A column of numbers (``true``/``false`` as 1 and 0), or None for text."""
    try:
        return [float(x) for x in values]
    except ValueError:
        flags = {"true": 1.0, "false": 0.0}
        if all(x.strip().lower() in flags for x in values):
            return [flags[x.strip().lower()] for x in values]
        return None


def read_csv(data, what, text=None):
    """A CSV of signals: the header names them, the first column is ``time``.

    Parameters
    ----------
    data : bytes
        The file.
    what : str
        Its name, for the errors.
    text : list, optional
        Where to put the names of columns that are neither numbers nor Booleans (strings,
        binaries), which are then left out; without it such a column is an error.

    Returns
    -------
    numpy.ndarray
        A structured array, one float field per column (Booleans as 1 and 0).

    Raises
    ------
    ValueError
        Not a table whose first column is time, increasing.
    """
    rows = [r for r in csv.reader(io.StringIO(data.decode("utf-8-sig"))) if r]
    if len(rows) < 2:
        raise ValueError(f"{what}: no data rows")
    header = [h.strip().strip('"') for h in rows[0]]
    if header[0].lower() != "time" or len(set(header)) != len(header):
        raise ValueError(f"{what}: the header must start with time and name each column once")
    if any(len(r) != len(header) for r in rows[1:]):
        raise ValueError(f"{what}: a row's values do not match the {len(header)} names")
    columns = {}
    for k, name in enumerate(header):
        values = _column([r[k] for r in rows[1:]])
        if values is None:
            if text is None or k == 0:
                raise ValueError(f"{what}: column {name} is not numbers")
            text.append(name)
            continue
        columns["time" if k == 0 else name] = values
    values = np.array(list(columns.values())).T
    if not np.all(np.isfinite(values)) or np.any(np.diff(values[:, 0]) < 0):
        raise ValueError(f"{what}: not finite, or time decreases")
    out = np.zeros(len(values), dtype=[(n, "f8") for n in columns])
    for i, name in enumerate(columns):
        out[name] = values[:, i]
    return out


def read_ssv(data, what):
    """The values of an SSP 1.0 parameter set, by name.

    Parameters
    ----------
    data : bytes
        The ``.ssv`` file.
    what : str
        Its name, for the errors.

    Returns
    -------
    dict of str to float, int, bool or str

    Raises
    ------
    ValueError
        Not an SSV parameter set.
    """
    try:
        root = ElementTree.fromstring(data)
    except ElementTree.ParseError as exc:
        raise ValueError(f"{what}: not XML ({exc})") from None
    ns = {"ssv": SSV_NAMESPACE}
    if root.tag != f"{{{SSV_NAMESPACE}}}ParameterSet":
        raise ValueError(f"{what}: not an SSP 1.0 parameter set")
    values = {}
    for p in root.iterfind("ssv:Parameters/ssv:Parameter", ns):
        for kind, cast in (
            ("Real", float),
            ("Integer", int),
            ("Boolean", lambda s: s == "true"),
            ("String", str),
        ):
            v = p.find(f"ssv:{kind}", ns)
            if v is not None:
                values[p.get("name")] = cast(v.get("value"))
                break
    return values
