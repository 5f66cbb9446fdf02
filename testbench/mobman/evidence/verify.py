"""``mobman verify``: every experiment an FMU's FMI-LS-REF manifest lists, run and held against
its reference result; one line each.

What runs: our experiment files (:mod:`mobman.evidence.experiment`) with their parameter sets,
inputs and results, in the interface each names when the FMU offers it; every ``parameter`` set
checked to apply (each name a variable of the FMU); and a ``result`` no experiment names taken
for the default experiment's output, as the Modelica Reference FMUs ship theirs: the FMU run
alone with its start values in Co-Simulation (Model Exchange when it has no Co-Simulation) at
the result's own output interval, compared at the result's times. Other experiment formats are
named in a warning and left out.

Exit status (:attr:`Verification.code`): 0 when everything run passed, 1 when something failed,
2 for bad input (no such file, not an FMU, a manifest that is not XML), 3 when an FMU has no
manifest or nothing this can run.
"""

import json
import tempfile
import time
import zipfile
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from mobman.evidence.compare import compare
from mobman.evidence.experiment import TYPE, Experiment, Tolerance, parse_experiment, read_csv, read_ssv
from mobman.evidence.manifest import BadManifest, NoManifest, read_manifest
from mobman.evidence.run import UnpackedFmu
from mobman.present import junit

#: The tolerance of a result that comes with no experiment of its own.
DEFAULT_TOLERANCE = Tolerance(relative=1e-6, absolute=1e-12)


@dataclass(frozen=True)
class Outcome:
    """One check of one FMU.

    Parameters
    ----------
    fmu : str
        The FMU's file name.
    name : str
        The experiment, parameter set or result (its ``source``).
    kind : str
        Its role, and the interface it ran (``experiment/validation, ModelExchange``).
    passed : bool
    detail : str
        The largest deviation and where, or why it failed.
    seconds : float
        How long it took.
    """

    fmu: str
    name: str
    kind: str
    passed: bool
    detail: str
    seconds: float = 0.0

    def line(self):
        """The outcome as the command prints it."""
        return (
            f"{'passed' if self.passed else 'failed'}  {self.fmu}  {self.name} ({self.kind}): {self.detail}"
        )


@dataclass
class Verification:
    """Everything checked, warned about and refused.

    Parameters
    ----------
    outcomes : list of Outcome
    warnings : list of str
        Lines: what a manifest's schema would refuse, what cannot be run.
    refused : list of str
        Lines: FMUs that could not be read (bad input).
    empty : list of str
        Lines: FMUs with no manifest or nothing to run.
    """

    outcomes: list = field(default_factory=list)
    warnings: list = field(default_factory=list)
    refused: list = field(default_factory=list)
    empty: list = field(default_factory=list)

    @property
    def code(self):
        """The exit status: 2 bad input, 1 a failure, 3 nothing to run, else 0."""
        if self.refused:
            return 2
        if any(not o.passed for o in self.outcomes):
            return 1
        return 3 if self.empty or not self.outcomes else 0


def _describe(comparison, text=()):
    if comparison.signal is None:
        return comparison.where()
    left_out = f"; not numbers, not compared: {', '.join(text)}" if text else ""
    if comparison.deviation == 0:
        where = comparison.where().partition(" at t = ")[2].partition(";")[2]
        return f"every value exact{';' + where if where else ''}{left_out}"
    return (
        f"largest deviation {comparison.deviation:.3g} ({comparison.ratio:.3g} of the tolerance) "
        f"at {comparison.where()}{left_out}"
    )


def _experiment(fmu, related, experiment, tolerance):
    """Runs one of our experiment files (``experiment``, parsed): ``(name, kind, passed, detail)``."""
    kind = f"{related.role}, {experiment.interface}"
    if experiment.interface not in fmu.interfaces():
        return None, f"{related.source}: the FMU offers no {experiment.interface}: not run"
    values = {}
    for ssv in experiment.parameters:
        values.update(read_ssv(fmu.member(ssv, "the parameter set"), ssv))
    inputs = None
    if experiment.inputs:
        table = read_csv(fmu.member(experiment.inputs, "the input file"), experiment.inputs)
        unknown = [n for n in table.dtype.names[1:] if n not in fmu.variables]
        if unknown:
            raise ValueError(f"{experiment.inputs}: {', '.join(unknown)} are not variables of the FMU")
        inputs = table
    text = []
    reference = read_csv(fmu.member(experiment.result, "the result"), experiment.result, text)
    if tolerance is not None:
        experiment = replace(experiment, tolerance=replace(experiment.tolerance, relative=tolerance))
    comparison = compare(fmu.run(experiment, values, inputs, reference), reference, experiment.tolerance)
    return (related.source, kind, comparison.passed, _describe(comparison, text)), None


def _default_experiment(fmu, related, tolerance):
    """Runs the default experiment for a result that no experiment names."""
    text = []
    reference = read_csv(fmu.member(related.member, "the result"), related.member, text)
    times = reference["time"]
    steps = np.diff(times)
    steps = steps[steps > 1e-12 * max(1.0, float(times[-1]))]
    if len(steps) == 0:
        raise ValueError(f"{related.source}: one time point, no output interval")
    default = fmu.description.defaultExperiment
    start = float(default.startTime) if default and default.startTime is not None else float(times[0])
    stop = float(times[-1])
    interface = fmu.interfaces()[0]
    experiment = Experiment(
        interface=interface,
        start=start,
        stop=stop,
        step=float(np.min(steps)),
        output_interval=float(np.min(steps)),
        parameters=(),
        inputs=None,
        result=related.member,
        tolerance=DEFAULT_TOLERANCE,
        solver_tolerance=float(default.tolerance) if default and default.tolerance else None,
    )
    if tolerance is not None:
        experiment = replace(experiment, tolerance=replace(DEFAULT_TOLERANCE, relative=tolerance))
    comparison = compare(
        fmu.run(experiment, {}, None, reference), reference, experiment.tolerance, lenient=True
    )
    kind = f"{related.role}: the default experiment, {interface}"
    return related.source, kind, comparison.passed, _describe(comparison, text)


def _parameter_set(fmu, related):
    values = read_ssv(fmu.member(related.member, "the parameter set"), related.member)
    unknown = sorted(set(values) - set(fmu.variables))
    if unknown:
        return related.source, related.role, False, f"names {', '.join(unknown)}: not variables of the FMU"
    return related.source, related.role, True, f"applies: {len(values)} values, each a variable of the FMU"


def _parsed(fmu, related):
    """Our experiment file parsed, or the ValueError saying why it cannot be."""
    try:
        return parse_experiment(json.loads(fmu.member(related.member, "the experiment")), related.member)
    except ValueError as exc:  # json.JSONDecodeError is one
        return exc


def _checks(manifest, fmu, tolerance):
    """Every check the manifest allows: ``(entry, callable)`` in manifest order. Our
    experiments are parsed once; the results they name are theirs, the other results are
    default experiments' outputs."""
    ours = {
        r.member: _parsed(fmu, r) for r in manifest.with_role("experiment") if r.type == TYPE and r.member
    }
    named = {e.result for e in ours.values() if isinstance(e, Experiment)}
    for related in manifest.related:
        if related.member is None:
            continue
        if related.main_role == "parameter" and related.member.endswith(".ssv"):
            yield related, lambda r=related: (_parameter_set(fmu, r), None)
        elif related.main_role == "experiment":
            if related.type != TYPE:
                yield (
                    related,
                    lambda r=related: (None, f"{r.source}: experiments of type {r.type} cannot be run here"),
                )
            else:
                yield related, lambda r=related: _experiment(fmu, r, _raise(ours[r.member]), tolerance)
        elif (
            related.main_role == "result" and related.member.endswith(".csv") and related.member not in named
        ):
            yield related, lambda r=related: (_default_experiment(fmu, r, tolerance), None)


def _raise(parsed):
    if isinstance(parsed, Exception):
        raise parsed
    return parsed


def verify_fmu(path, verification, tolerance=None, echo=None, workdir=None):
    """Verifies one FMU, adding to ``verification``.

    Parameters
    ----------
    path : str or path-like
        The ``.fmu``.
    verification : Verification
        Where the outcomes, warnings and refusals go.
    tolerance : float, optional
        Every comparison's relative tolerance instead of the experiments' own.
    echo : callable, optional
        Called with each outcome's and warning's line as it comes (e.g. ``print``); the
        refusals are in ``verification``.
    workdir : str, optional
        Where the FMU is unpacked (a temporary folder by default).
    """
    echo = echo or (lambda _line: None)
    name = Path(path).name
    try:
        fmu = UnpackedFmu(path, workdir)
        manifest = read_manifest(fmu.archive)
    except NoManifest as exc:
        verification.empty.append(f"{name}: {exc}")
        return
    except (BadManifest, OSError, zipfile.BadZipFile, ValueError, KeyError) as exc:
        what = "not a readable zip archive" if isinstance(exc, zipfile.BadZipFile) else exc
        verification.refused.append(f"{name}: {what}")
        return
    for warning in manifest.warnings:
        verification.warnings.append(f"warning  {name}: {warning}")
        echo(verification.warnings[-1])
    ran = 0
    for related, check in _checks(manifest, fmu, tolerance):
        started = time.perf_counter()
        try:
            done, warning = check()
        except Exception as exc:  # an FMU that fails in any way fails its check, with why
            done, warning = (related.source, related.role, False, f"{type(exc).__name__}: {exc}"), None
        if warning:
            verification.warnings.append(f"warning  {name}: {warning}")
            echo(verification.warnings[-1])
            continue
        outcome = Outcome(name, *done, seconds=time.perf_counter() - started)
        ran += related.main_role != "parameter"
        verification.outcomes.append(outcome)
        echo(outcome.line())
    if not ran:
        verification.empty.append(f"{name}: its manifest lists nothing this can run")


def verify(paths, tolerance=None, echo=None):
    """Verifies every FMU of ``paths``.

    Parameters
    ----------
    paths : sequence of str or path-like
        The ``.fmu`` files.
    tolerance : float, optional
        Every comparison's relative tolerance instead of the experiments' own.
    echo : callable, optional
        Called with each line as it comes.

    Returns
    -------
    Verification
    """
    verification = Verification()
    with tempfile.TemporaryDirectory(prefix="mobman-verify-") as workdir:
        for path in paths:
            if not Path(path).is_file():
                verification.refused.append(f"{Path(path).name}: no such file")
                continue
            verify_fmu(path, verification, tolerance, echo, workdir)
    return verification


def write_junit(path, verification):
    """Writes the outcomes as JUnit XML: one ``testcase`` per check, classed by FMU; an FMU
    that could not be read or has nothing to run is a failed case of its own.

    Parameters
    ----------
    path : str or path-like
        The XML file.
    verification : Verification
    """
    cases = [
        junit.Case(f"{o.name} ({o.kind})", o.fmu, None if o.passed else o.detail)
        for o in verification.outcomes
    ]
    for line in verification.refused + verification.empty:
        fmu, _, why = line.partition(": ")
        cases.append(junit.Case("manifest", fmu, why))
    seconds = sum(o.seconds for o in verification.outcomes)
    junit.write(path, "mobman verify", cases, seconds)
