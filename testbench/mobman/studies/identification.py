"""What a real sensor costs: the closed loop with estimates identified from a log with
measurement noise, against the noise's size (the figure of the identification's docs page).

``python -m mobman.studies.identification --out docs/_static`` (``make identification-figure``)
draws ``identification_noise.png`` and writes the table beside it as JSON.

"""

import argparse
import json
import tempfile
from pathlib import Path

import numpy as np

from mobman.analysis.identification import identify_motion, read_motion
from mobman.scenario.facts import nominal_parameters, paper_relative_errors, parameter_error_set
from mobman.scenario.master import ClosedLoop
from mobman.scenario.result import summarize

#: The sensor the study scales: positions and angles, rates, torques.
NOISE = {"q": 1e-4, "v": 1e-3, "tau": 1e-2}

#: The multiples of :data:`NOISE` it tries (0: none).
SCALES = (0.0, 0.1, 0.3, 1.0, 3.0, 10.0)


def _max_error(platform, controller, fmus=None):
    loop = ClosedLoop(fmus=fmus, platform=platform, parameters={"controller": controller})
    return summarize(loop.run(8.0))["max_error_after_1_5_s"]


def noise_study(platform="diff", scales=SCALES, seeds=5, noise=None, fmus=None):
    """The largest error after 1.5 s of the closed loop whose controller has the estimates
    identified from the paper's run with the 3-5 % set, logged with ``noise`` times each scale.

    Parameters
    ----------
    platform : {"diff", "car"}
        Which loop.
    scales : sequence of float
        Multiples of ``noise``.
    seeds : int
        Noise seeds per scale.
    noise : dict, optional
        The sensor's standard deviations (default :data:`NOISE`).
    fmus : path-like, optional
        Where the FMUs are.

    Returns
    -------
    dict
        ``noise``, ``scales``, ``max_error`` (m, scales x seeds; None where the estimates were
        not physical), ``exact`` and ``paper_set`` (m, the exact estimates' and the 3-5 % set's).
    """
    noise = dict(noise or NOISE)
    truth = nominal_parameters(fmus, platform)
    paper_set = parameter_error_set(truth, paper_relative_errors(fmus, platform))
    loop = ClosedLoop(fmus=fmus, platform=platform, parameters={"controller": paper_set})
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "log.csv"
        result = loop.run(8.0)
        result.to_csv(path)
        motion = read_motion(path, platform)
    table = []
    for scale in scales:
        row = []
        for seed in range(seeds):
            noisy = motion.with_noise({k: scale * s for k, s in noise.items()}, seed) if scale else motion
            try:
                found = identify_motion(noisy, truth)
            except ValueError:
                # Noise so large that no physical set keeps the estimated combinations.
                row.append(None)
                continue
            row.append(_max_error(platform, found.controller, fmus))
        table.append(row)
    return {
        "platform": platform,
        "noise": noise,
        "scales": list(scales),
        "max_error": table,
        "exact": _max_error(platform, {}, fmus),
        "paper_set": summarize(result)["max_error_after_1_5_s"],
    }


def main(argv=None):
    """``python -m mobman.studies.identification --out DIR``: the figure and its table.

    Parameters
    ----------
    argv : list of str, optional
        The arguments.
    """
    from mobman.present.figures import fig_identification_noise

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True, help="the folder of the figure and its JSON")
    p.add_argument("--seeds", type=int, default=5)
    args = p.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    study = noise_study(seeds=args.seeds)
    (out / "identification_noise.json").write_text(json.dumps(study, indent=2) + "\n")
    fig_identification_noise(study, out / "identification_noise.png")
    for scale, row in zip(study["scales"], study["max_error"], strict=True):
        ok = np.array([e for e in row if e is not None]) * 1e3
        failed = f" ({len(row) - len(ok)} of {len(row)} not physical)" if len(ok) < len(row) else ""
        shown = (
            f"median {np.median(ok):.4f} mm, worst {ok.max():.4f} mm" if len(ok) else "no physical estimates"
        )
        print(f"noise x{scale:<5g} max |e| after 1.5 s: {shown}{failed}")


if __name__ == "__main__":
    main()
