"""Figures of the analyses and studies: the pole-zero map of the error poles and the
robustness study's worst motions.
"""

import matplotlib.pyplot as plt
import numpy as np

from mobman.core.docstrings import parameters
from mobman.present.figures.common import IMAGE, _save


@parameters(IMAGE)
def pole_zero(report, path, title="Closed-loop error poles"):
    """Pole-zero map: the design, the sample-and-hold prediction and the measured poles; the
    legend below the axes, clear of the poles.

    Parameters
    ----------
    report : dict
        A :func:`mobman.analysis.poles.pole_report`.
    title : str
    """
    fig, ax = plt.subplots(figsize=(6.5, 5.5))
    lin = np.concatenate([x["poles"] for x in report["linearized"]])
    ident = np.ravel(report["identified"])
    ax.plot(lin.real, lin.imag, "o", mfc="none", label="linearized through FMU states")
    ax.plot(ident.real, ident.imag, "s", mfc="none", label="identified from e(t)")
    ax.plot(report["sampled"].real, report["sampled"].imag, "+", ms=12, label="design under sample and hold")
    d = report["design"]["poles"]
    ax.plot(d.real, d.imag, "x", ms=12, color="k", label="design (python-control)")
    ax.axvline(0.0, color="0.5", lw=0.8)
    # One scale on both axes: unequal ones make a tiny imaginary part look like an oscillation.
    ax.set_aspect("equal", adjustable="datalim")
    ax.set(xlabel="Re (1/s)", ylabel="Im (1/s)", title=title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    return _save(fig, path)


def fig_robustness(result, traces, path):
    """The robustness study on one figure: left, the largest error over time of the worst
    estimates beside the exact run, the paper's 3-5 % set and the Monte Carlo envelope; right,
    the frozen-time error dynamics' largest real part along the motion against the design.

    Parameters
    ----------
    result : dict
        A :func:`mobman.studies.robustness.study.study` result.
    traces : dict
        Its :func:`mobman.studies.robustness.command.trajectories`.
    path : str or path-like
        The PNG to write.

    Returns
    -------
    path
    """
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    t = traces["time"]
    mc = traces["monte_carlo"]
    left.fill_between(
        t, mc["low"], mc["high"], color="0.8", label=f"Monte Carlo envelope ({mc['samples']} points)"
    )
    left.semilogy(t, traces["exact"], "k", lw=0.8, label="exact estimates")
    left.semilogy(t, traces["paper_set"], "C0", label="paper's 3-5 % set")
    for k, (name, trace) in enumerate(traces["worst"].items()):
        left.semilogy(t, trace, f"C{k + 1}", lw=1.0, label=f"worst of {name}")
    margin = result.get("margin")
    if margin:
        left.hlines(
            margin["max_error"], 1.5, t[-1], color="C3", ls=":", lw=0.8, label="specification after 1.5 s"
        )
    left.axvline(1.5, color="0.5", ls=":", lw=0.8)
    left.set_xlabel("t (s)")
    left.set_ylabel("max |e_i| (m)")
    left.set_title(f"Worst case over ±{100 * result['box']:g} % ({result['platform']})")
    left.legend(fontsize=7)
    ft = result["frozen_time"]
    times = [e["t"] for e in ft]
    right.plot(times, [e["max_real"] for e in ft], "o-C3", label="worst estimate of the largest error")
    right.plot(times, [e["exact_max_real"] for e in ft], "s-k", ms=3, lw=0.8, label="exact estimates")
    right.axhline(ft[0]["design_max_real"], color="C0", ls="--", label="design")
    right.set_xlabel("t (s)")
    right.set_ylabel("largest real part (1/s)")
    right.set_title("Frozen-time error dynamics along the motion")
    right.legend(fontsize=7)
    return _save(fig, path)


def fig_identification_noise(study, path):
    """The closed-loop error with identified estimates against the measurement noise, beside
    the exact estimates' and the paper's 3-5 % set's.

    Parameters
    ----------
    study : dict
        A :func:`mobman.studies.identification.noise_study` result.
    path : str or path-like
        The PNG to write.

    Returns
    -------
    path
    """
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    scale = np.array(study["scales"], dtype=float)
    # (scales, seeds), mm; NaN (not drawn) where the estimates were not physical.
    errors = np.array([[np.nan if e is None else e for e in row] for row in study["max_error"]]) * 1e3
    shown = np.where(scale > 0, scale, scale[scale > 0].min() / 3)
    ax.plot(
        np.repeat(shown, errors.shape[1]), errors.ravel(), ".", color="C0", alpha=0.5, label="one noise seed"
    )
    ax.plot(shown, np.nanmedian(errors, axis=1), "-o", color="C0", label="median")
    ax.axhline(study["exact"] * 1e3, color="k", ls="--", lw=1, label="exact estimates")
    ax.axhline(study["paper_set"] * 1e3, color="C3", ls=":", lw=1.2, label="the paper's 3-5 % set")
    base = study["noise"]
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set(
        xlabel=f"noise, multiple of q {base['q']:g} m|rad, v {base['v']:g} rad/s, tau {base['tau']:g} N m"
        + " (left: none)",
        ylabel="max |e| after 1.5 s (mm)",
        title="Identified estimates: closed-loop error against sensor noise",
    )
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path)
