"""Fingerprints of what the FMUs compute, to hold a restructuring of their code to the bits
(issue 21): every signal of the closed loop of both platforms, both editions, exact and with
the 3-5 % set, and the Model Exchange plants' derivatives and exact Jacobians at states along
the exact run. Each is the SHA-256 of the IEEE bit patterns, so the comparison is bit for bit;
the numbers are our FMUs' own (pure-Rust libm, no CPU-dependent code path), the same on every
x86-64 machine.

``python fingerprints.py --write`` (in ``tests/``) records them in
``data/fingerprints.json``; ``test_fingerprints.py`` recomputes and compares.
"""

import argparse
import hashlib
import json
from pathlib import Path

import numpy as np

from mobman import ClosedLoop, parameter_error_set
from mobman.analysis.linearize import Linearizer
from mobman.fmi.description import find_fmus
from mobman.scenario.facts import nominal_parameters, paper_relative_errors

STORED = Path(__file__).resolve().parent / "data" / "fingerprints.json"
#: The points of the exact run where the Model Exchange plants are evaluated (s).
POINTS = (0.0, 1.0, 2.5, 4.0, 7.0)


def digest(values):
    return hashlib.sha256(np.ascontiguousarray(values, dtype="<f8").tobytes()).hexdigest()[:32]


def closed_loops(fmi_version):
    out = {}
    for platform in ("diff", "car"):
        paths = find_fmus(fmi_version=fmi_version, platform=platform)
        truth = nominal_parameters(paths, platform)
        errors = paper_relative_errors(paths, platform)
        for case, controller in (("exact", {}), ("param_error", parameter_error_set(truth, errors))):
            loop = ClosedLoop(
                fmi_version=fmi_version, platform=platform, parameters={"controller": controller}
            )
            result = loop.run(8.0)
            out[f"{platform}/{case}"] = {name: digest(result[name]) for name in result.names}
    return out


def model_exchange():
    """The plants' derivatives and full Jacobians (states and torques to derivatives and outputs)
    and the controllers' Jacobians, at states of the exact run (FMI 2.0: the 3.0 edition's are
    tested equal to them)."""
    out = {}
    for platform in ("diff", "car"):
        run = ClosedLoop(platform=platform).run(8.0)
        lin = Linearizer(platform=platform)
        try:
            parts = []
            for t in POINTS:
                k = round(t / (run.time[1] - run.time[0]))
                x = np.array([run[f"plant.{n}"][k] for n in lin.states])
                tau = np.array([run[f"controller.{n}"][k] for n in lin.torques])
                sys = lin.plant(x, tau)
                parts += [sys.A, sys.B, sys.C, sys.D]
                measurement = {n: run[f"plant.{n}"][k] for n in lin.measurement}
                reference = {n: run[f"trajectory.{n}"][k] for n in lin.reference}
                parts += list(lin.controller(measurement, reference))
            out[platform] = digest(np.concatenate([np.ravel(p) for p in parts]))
        finally:
            lin.free()
    return out


def fingerprints():
    return {
        "closed_loop": {f"fmi{e}": closed_loops(e) for e in (2, 3)},
        "model_exchange": model_exchange(),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--write", action="store_true", help=f"record them in {STORED}")
    args = ap.parse_args()
    found = fingerprints()
    if args.write:
        STORED.parent.mkdir(exist_ok=True)
        STORED.write_text(json.dumps(found, indent=1, sort_keys=True) + "\n")
        print(f"wrote {STORED}")
    else:
        print(json.dumps(found, indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
