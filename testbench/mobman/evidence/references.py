"""The inputs and reference results of our FMUs' experiments (``make references``).

The packager writes each FMU's experiments from its variable table (a ``--draft`` ``.fmu``
holds them without inputs and results); this module runs the paper's closed loop on those FMUs
(1 ms steps, exact parameters, 8 s), takes what each FMU received every
20 ms as its inputs (``validation_in.csv``), runs every experiment of the draft
through the same code ``mobman verify`` uses and writes each result (``<experiment>_ref.csv``)
into the FMU crate's ``references/`` folder, from which the packager ships them::

    python -m mobman.evidence.references --fmus target/references --out fmu
"""

import argparse
import csv
import json
import tempfile
from pathlib import Path

import numpy as np
from fmpy import read_model_description

from mobman.evidence.experiment import TYPE, parse_experiment, read_csv, read_ssv
from mobman.evidence.manifest import read_manifest
from mobman.evidence.run import UnpackedFmu, run, sample
from mobman.scenario.master import ClosedLoop

#: Significant digits of the files: beyond what the experiments' tolerance (1e-6) resolves, a
#: third shorter than a double's 17.
DIGITS = 12

#: The FMUs of each platform's loop, by role.
LOOPS = {
    "diff": {"plant": "mobman_plant", "controller": "mobman_controller", "trajectory": "mobman_trajectory"},
    "car": {"plant": "mobman_car_plant", "controller": "mobman_car_controller"},
}


def _write(path, table):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(table.dtype.names)
        for row in table.tolist():
            w.writerow([f"{x:.{DIGITS}g}" for x in row])
    print(path)


def _table(columns):
    table = np.zeros(len(columns["time"]), dtype=[(n, "f8") for n in columns])
    for n, v in columns.items():
        table[n] = v
    return table


def loop_inputs(fmus, platform, interval):
    """What each FMU of the closed loop received, every ``interval``.

    Parameters
    ----------
    fmus : path-like
        The folder of the draft ``.fmu`` files (and ``mobman_scenario.json``).
    platform : {"diff", "car"}
    interval : float
        The sampling (s).

    Returns
    -------
    dict of str to numpy.ndarray
        By model identifier: ``time`` and each input.
    """
    ids = dict(LOOPS[platform], trajectory="mobman_trajectory")
    paths = {role: str(Path(fmus) / f"{fmu_id}.fmu") for role, fmu_id in ids.items()}
    result = ClosedLoop(fmus=paths, platform=platform).run(8.0)
    keep = np.isclose(np.round(result.time / interval) * interval, result.time, rtol=0, atol=1e-9)
    sent = {}
    for name in result.names[1:]:
        signal = name.split(".", 1)[1]
        sent.setdefault(signal, result[name][keep])
    out = {}
    for role in ("plant", "controller"):
        md = read_model_description(paths[role], validate=False)
        names = [v.name for v in md.modelVariables if v.causality == "input"]
        out[ids[role]] = _table({"time": result.time[keep], **{n: sent[n] for n in names}})
    return out


def write_references(fmus, out, interval=0.02):
    """Writes every experiment's inputs and result of the drafts in ``fmus`` into ``out``.

    Parameters
    ----------
    fmus : path-like
        The folder of the draft ``.fmu`` files.
    out : path-like
        The folder of the FMU crates (``fmu/``): each gets ``<crate>/references/``.
    interval : float
        The inputs' sampling (s).
    """
    inputs = {}
    for platform in LOOPS:
        inputs.update(loop_inputs(fmus, platform, interval))
    for path in sorted(Path(fmus).glob("*.fmu")):
        folder = Path(out) / path.stem.removeprefix("mobman_") / "references"
        if path.stem in inputs:
            # The runs read the inputs back, as verify will: the results are of the file's values.
            _write(folder / "validation_in.csv", inputs[path.stem])
            inputs[path.stem] = read_csv((folder / "validation_in.csv").read_bytes(), "inputs")
        with tempfile.TemporaryDirectory() as work:
            fmu = UnpackedFmu(path, work)
            for related in read_manifest(fmu.archive).with_role("experiment"):
                if related.type != TYPE:
                    continue
                experiment = parse_experiment(json.loads(fmu.archive.read(related.member)), related.member)
                values = {}
                for ssv in experiment.parameters:
                    values.update(read_ssv(fmu.archive.read(ssv), ssv))
                outputs = [v.name for v in fmu.description.modelVariables if v.causality == "output"]
                table = inputs.get(path.stem) if experiment.inputs else None
                result = run(fmu.unpacked, fmu.description, experiment, values, table, outputs)
                n = round((experiment.stop - experiment.start) / experiment.output_interval)
                times = experiment.start + np.arange(n + 1) * experiment.output_interval
                sampled = sample(result, times)
                _write(
                    folder / Path(experiment.result).name,
                    _table({"time": times, **{o: sampled[o] for o in outputs}}),
                )


def main(argv=None):
    """``python -m mobman.evidence.references --fmus DIR --out DIR``.

    Parameters
    ----------
    argv : list of str, optional
        The arguments.
    """
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmus", required=True, help="the draft .fmu files (package-<id> fmu --draft)")
    ap.add_argument("--out", default="fmu", help="writes OUT/<crate>/references/")
    args = ap.parse_args(argv)
    write_references(args.fmus, args.out)


if __name__ == "__main__":
    main()
