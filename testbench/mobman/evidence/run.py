"""An experiment through fmpy: the FMU unpacked once, its parameter sets applied by name, the
inputs interpolated linearly between their rows and set at every communication point
(Co-Simulation) or output point (Model Exchange: explicit Euler, one step per point, or
CVode)."""

import tempfile
import zipfile
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu


def run(unpacked, description, experiment, start_values, inputs, outputs):
    """One run of an experiment.

    Parameters
    ----------
    unpacked : str or path-like
        The FMU's unpacked folder (``fmpy.extract``).
    description : fmpy.model_description.ModelDescription
        Its model description.
    experiment : mobman.evidence.experiment.Experiment
        What to run.
    start_values : dict
        The parameter sets' values, by variable name, set over the model description's start
        values (which are set first, as an importer that reads them does).
    inputs : numpy.ndarray or None
        ``time`` and one field per input variable.
    outputs : sequence of str
        The variables to record.

    Returns
    -------
    numpy.ndarray
        ``time`` and the ``outputs``, at every communication (output) point.
    """
    known = {v.name for v in description.modelVariables}
    unknown = sorted(set(start_values) - known)
    if unknown:
        raise ValueError(f"the parameter set names {', '.join(unknown)}: not variables of the FMU")
    options = {}
    if experiment.interface == "ModelExchange":
        options = {"solver": experiment.solver, "relative_tolerance": experiment.solver_tolerance}
        if experiment.solver == "Euler":
            options["step_size"] = experiment.step
    return simulate_fmu(
        str(unpacked),
        validate=False,
        fmi_type=experiment.interface,
        start_time=experiment.start,
        stop_time=experiment.stop,
        output_interval=experiment.step,
        start_values={**description_starts(description), **start_values},
        input=inputs,
        output=list(outputs),
        model_description=description,
        **{k: v for k, v in options.items() if v is not None},
    )


_CASTS = {
    **dict.fromkeys(("Real", "Float64", "Float32"), float),
    **dict.fromkeys(
        ("Integer", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64"), int
    ),
    "Enumeration": int,
    "Boolean": lambda s: s in ("true", "1"),
    "String": str,
}


def description_starts(description):
    """The start values the model description declares for its scalar parameters and inputs:
    what an importer that reads them sets (fmpy leaves them to the FMU), so that a start value
    changed in the XML but not in the binary shows.

    Parameters
    ----------
    description : fmpy.model_description.ModelDescription

    Returns
    -------
    dict of str to float, int, bool or str
    """
    out = {}
    for v in description.modelVariables:
        settable = v.causality in ("parameter", "input") and v.variability != "constant"
        if (
            settable
            and v.start is not None
            and not v.dimensions
            and v.initial != "calculated"
            and v.type in _CASTS
        ):
            try:
                out[v.name] = _CASTS[v.type](v.start)
            except ValueError:
                continue
    return out


def sample(result, times):
    """Rows of ``result`` at ``times``: the row at the same time (the k-th of equal times for
    the k-th repeated time, as at an event), else linear interpolation.

    Parameters
    ----------
    result : numpy.ndarray
        A run, ``time`` increasing.
    times : numpy.ndarray
        The reference's times.

    Returns
    -------
    dict of str to numpy.ndarray
        Each recorded signal at ``times``.
    """
    t = np.asarray(result["time"], dtype=float)
    scale = 1e-9 * max(1.0, float(np.max(np.abs(times))) if len(times) else 1.0)
    index = np.full(len(times), -1)
    seen = {}
    for i, ti in enumerate(times):
        k = seen.get(ti, 0)
        seen[ti] = k + 1
        lo = np.searchsorted(t, ti - scale)
        hi = np.searchsorted(t, ti + scale, side="right")
        if hi - lo > 0:
            index[i] = lo + min(k, hi - lo - 1)
    out = {}
    for name in result.dtype.names:
        values = np.asarray(result[name], dtype=float)
        column = np.interp(times, t, values)
        found = index >= 0
        column[found] = values[index[found]]
        out[name] = column
    return out


class UnpackedFmu:
    """An FMU open for its experiments: the archive, the model description and the folder it is
    unpacked in (once, for all its runs).

    Parameters
    ----------
    path : str or path-like
        The ``.fmu``.
    workdir : str or None
        Where to unpack it (a new folder inside; the system's temporary folder by default).
    """

    def __init__(self, path, workdir=None):
        self.path = Path(path)
        self.archive = zipfile.ZipFile(self.path)
        self.description = read_model_description(str(self.path), validate=False)
        self.unpacked = extract(str(self.path), unzipdir=tempfile.mkdtemp(dir=workdir))
        self.variables = {v.name: v for v in self.description.modelVariables}

    def interfaces(self):
        """The interfaces the FMU offers, Co-Simulation first.

        Returns
        -------
        list of str
        """
        offered = []
        if self.description.coSimulation is not None:
            offered.append("CoSimulation")
        if self.description.modelExchange is not None:
            offered.append("ModelExchange")
        return offered

    def member(self, name, what):
        """A file of the archive.

        Parameters
        ----------
        name : str
            Its path in the archive.
        what : str
            What it is, for the error.

        Returns
        -------
        bytes
        """
        try:
            return self.archive.read(name)
        except KeyError:
            raise ValueError(f"{what} {name} is not in the archive") from None

    def run(self, experiment, start_values, inputs, reference):
        """:func:`run` of an experiment, recording the reference's signals the FMU has.

        Parameters
        ----------
        experiment : mobman.evidence.experiment.Experiment
        start_values : dict
        inputs : numpy.ndarray or None
        reference : numpy.ndarray
            The result it will be compared with.

        Returns
        -------
        numpy.ndarray
        """
        outputs = [n for n in reference.dtype.names if n != "time" and n in self.variables]
        return run(self.unpacked, self.description, experiment, start_values, inputs, outputs)
