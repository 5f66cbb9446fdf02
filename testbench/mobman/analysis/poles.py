"""Closed-loop error poles: the design from python-control against the co-simulated FMUs.

The designed error system of each axis is ``e_ddot + k_v e_dot + k_p e = 0`` (Eq. 25). The
measured poles come from the FMUs in two ways:

* **Linearization.** At a point ``t_i`` of the run the three FMUs' states are saved
  (``fmi2GetFMUstate``). The error state ``z = [e, e_dot]`` (8 numbers) is perturbed in each
  direction by offsetting the controller's reference: ``x_d + delta + delta' (t - t_i)`` and
  ``x_dot_d + delta'``, which changes ``e`` by ``delta`` and ``e_dot`` by ``delta'`` and nothing
  else. After ``m`` communication steps the deviation from the unperturbed run gives one column of
  the closed-loop map ``Phi``; the states are restored before each perturbation. The poles are
  ``log(eig(Phi)) / (m h)``.
* **Identification.** A second-order autoregression fitted to the recorded ``e(t)`` of each axis
  (decimated) gives its discrete poles, mapped to continuous time the same way.

On the car-like platform (spec §8) the axes are ``[E, P]``, P the look-ahead point
``F + d_look u(beta)``: offsetting the reference of F offsets P's by the same amount, and
``e_dot`` of P is formed from the measured and planned F rates and ``beta_dot``.

"""

import cmath
import math

import numpy as np

from mobman.analysis.design import (
    AXES,
    MEASURED,
    MEASURED_RATE,
    PLATFORM_AXES,
    REFERENCE,
    REFERENCE_RATE,
    default_gains,
    design,
    sampled_design,
)
from mobman.core.docstrings import PARAM_ERROR, SETUP, parameters
from mobman.core.outcome import Outcome
from mobman.scenario.facts import look_ahead

#: The report the formatting functions take.
REPORT = """\
report : dict
    A :func:`pole_report`.
"""


def _error_state(row, names, d_look=None):
    """``[e (4), e_dot (4)]`` of a result row (reference as the controller saw it); with
    ``d_look``, the car's ``[E, P]`` (P's rate ``F_dot + d_look beta_dot n(beta)``)."""
    x_d = np.array([row[names[f"trajectory.{n}"]] for n in REFERENCE])
    xd_d = np.array([row[names[f"trajectory.{n}"]] for n in REFERENCE_RATE])
    x = np.array([row[names[f"plant.{n}"]] for n in MEASURED])
    xd = np.array([row[names[f"plant.{n}"]] for n in MEASURED_RATE])
    if d_look is not None:
        col = {n: row[names[n]] for n in names if n.startswith(("plant.", "trajectory."))}
        beta, beta_d = col["plant.phi"] + col["plant.gamma"], col["trajectory.beta_d"]
        rate = col["plant.phi_dot"] + col["plant.gamma_dot"]
        x[2:] += d_look * np.array([np.cos(beta), np.sin(beta)])
        x_d[2:] += d_look * np.array([np.cos(beta_d), np.sin(beta_d)])
        xd[2:] += d_look * rate * np.array([-np.sin(beta), np.cos(beta)])
        xd_d[2:] += d_look * col["trajectory.beta_dot_d"] * np.array([-np.sin(beta_d), np.cos(beta_d)])
    return np.concatenate([x_d - x, xd_d - xd])


def _continuous(mu, dt):
    return np.sort_complex(np.array([cmath.log(complex(m)) / dt for m in mu]))


def linearize(loop, times=(1.0, 2.5, 4.0, 5.5, 7.0), steps=100, delta=1e-5):
    """The closed-loop map around points of the run and its poles (see the module doc).

    Parameters
    ----------
    loop : ClosedLoop
        The configured loop (its step ``h`` is the communication step).
    times : sequence of float
        Points ``t_i`` (s), increasing, at least ``steps * h`` apart.
    steps : int
        ``m``: communication steps over which the map is taken.
    delta : float
        Perturbation of each error component (m and m/s).

    Returns
    -------
    list of dict
        Per point: ``t``; ``phi`` (the 8x8 map of ``[e, e_dot]`` over ``m`` steps); ``poles``
        (its 8 eigenvalues as continuous poles); ``axes`` (4 x 2 poles of the per-axis 2x2
        blocks, which carry the design's decoupled structure).
    """
    h = loop.step
    span = steps * h
    d_look = look_ahead(loop.paths, loop.parameters["controller"]) if loop.platform == "car" else None
    fmus = loop.instantiate()
    out = []
    try:
        loop.initialize(fmus, stop_time=max(times) + span + h)
        t_now = 0.0
        for t_i in times:
            loop.run(stop_time=t_i, fmus=fmus, start_time=t_now)
            states = {role: f.get_state() for role, f in fmus.items()}
            nominal = loop.run(stop_time=t_i + span, fmus=fmus, start_time=t_i)
            names = {n: i for i, n in enumerate(nominal.names)}
            z_end = _error_state(nominal.data[-1], names, d_look)
            phi = np.zeros((8, 8))
            for j in range(8):
                for role, f in fmus.items():
                    f.set_state(states[role])
                ref = names[f"trajectory.{REFERENCE[j % 4]}"]
                rate = names[f"trajectory.{REFERENCE_RATE[j % 4]}"]
                if j < 4:

                    def offset(row, t, ref=ref):
                        row[ref] += delta

                else:

                    def offset(row, t, ref=ref, rate=rate, t_i=t_i):
                        row[ref] += delta * (t - t_i)
                        row[rate] += delta

                res = loop.run(stop_time=t_i + span, fmus=fmus, start_time=t_i, perturb=offset)
                phi[:, j] = (_error_state(res.data[-1], names, d_look) - z_end) / delta
            # Leave the instances on the unperturbed run, at t_i + span.
            for role, f in fmus.items():
                f.set_state(states[role])
                f.free_state(states[role])
            loop.run(stop_time=t_i + span, fmus=fmus, start_time=t_i)
            t_now = t_i + span
            blocks = [phi[np.ix_([a, a + 4], [a, a + 4])] for a in range(4)]
            out.append(
                {
                    "t": t_i,
                    "phi": phi,
                    "poles": _continuous(np.linalg.eigvals(phi), span),
                    "axes": np.array([_continuous(np.linalg.eigvals(b), span) for b in blocks]),
                }
            )
    finally:
        for f in fmus.values():
            f.free()
    return out


def identify(t, e, window=(0.0, 1.5), decimate=10):
    """Poles of each axis from its recorded error, by a second-order autoregression.

    ``e[k+2] = a1 e[k+1] + a0 e[k]`` is fitted by least squares on the samples in ``window``
    (every ``decimate``-th); the roots of ``z^2 - a1 z - a0`` map to ``log(z) / dt``.

    Parameters
    ----------
    t : numpy.ndarray
        The times (s), uniformly spaced.
    e : numpy.ndarray
        The errors, shape ``(len(t), n_axes)``.
    window : (float, float)
        The fitted interval (s).
    decimate : int
        Every how many samples one is fitted.

    Returns
    -------
    numpy.ndarray
        Shape ``(n_axes, 2)``, complex poles per axis.
    """
    t = np.asarray(t)
    sel = np.nonzero((t >= window[0]) & (t <= window[1]))[0][::decimate]
    dt = float(t[sel[1]] - t[sel[0]])
    out = []
    for col in np.asarray(e).T:
        y = col[sel]
        a = np.column_stack([y[1:-1], y[:-2]])
        a1, a0 = np.linalg.lstsq(a, y[2:], rcond=None)[0]
        out.append(_continuous(np.roots([1.0, -a1, -a0]), dt))
    return np.array(out)


def pair_gap(pair, target):
    """How far a pole pair is from a double pole at ``target``, in the well-conditioned terms of
    its characteristic polynomial: the larger relative gap of the mean ``(p1 + p2) / 2`` and of
    the natural frequency ``sqrt(p1 p2)``. (The split of a double pole is ill-conditioned: a
    relative perturbation ``eps`` of the loop moves the poles apart by ``~sqrt(eps)``.)

    Parameters
    ----------
    pair : sequence of complex
        Two poles.
    target : float
        The double pole (1/s).

    Returns
    -------
    float
    """
    p1, p2 = pair
    mean = (p1 + p2) / 2
    wn = cmath.sqrt(p1 * p2)
    return float(max(abs(mean - target), abs(abs(wn) - abs(target))) / abs(target))


def pole_gap(poles, reference):
    """Largest relative gap between sorted poles and sorted reference poles.

    Parameters
    ----------
    poles, reference : sequence of complex

    Returns
    -------
    float
    """
    a, b = np.sort_complex(np.ravel(poles)), np.sort_complex(np.ravel(reference))
    return float(np.max(np.abs(a - b) / np.abs(b)))


def pole_report(loop, result=None, times=(1.0, 2.5, 4.0, 5.5, 7.0)):
    """Design, sample-and-hold prediction, linearization and identification side by side.

    Parameters
    ----------
    loop : mobman.scenario.master.ClosedLoop
        The loop whose poles are measured.
    result : mobman.scenario.result.Result, optional
        Its run (made if not given).
    times : sequence of float
        Where along the motion the loop is linearized (s).

    Returns
    -------
    dict
        ``design`` (summary), ``sampled`` (predicted pair), ``linearized`` (list per time),
        ``identified`` (per axis), ``result`` (the run the identification used), ``target``.
    """
    d_p, d_v = default_gains(loop.paths)
    k_p = loop.parameters["controller"].get("k_p", d_p)
    k_v = loop.parameters["controller"].get("k_v", d_v)
    _, summary = design(k_p, k_v)
    result = loop.run(8.0) if result is None else result
    return {
        "design": summary,
        "sampled": sampled_design(k_p, k_v, loop.step),
        "linearized": linearize(loop, times),
        "identified": identify(result.time, result.errors()),
        "result": result,
        "target": complex(summary["poles"][0]),
        "axes": PLATFORM_AXES[loop.platform],
    }


def _fmt(p):
    return f"{p.real:+.3f}" + (f"{p.imag:+.3f}j" if abs(p.imag) > 5e-4 else "")


@parameters(REPORT)
def format_report(report):
    """The table ``mobman poles`` prints.

    Returns
    -------
    str
    """
    d, target, sampled = report["design"], report["target"], report["sampled"]
    lines = [
        f"design (python-control): poles {', '.join(_fmt(p) for p in d['poles'])}; damping "
        f"{d['damping'][0]:.3f}, wn {d['wn'][0]:.3f} rad/s, 2 % settling {d['settling_time']:.3f} s",
        f"sample and hold at h = {report['result'].time[1]:g} s (python-control, ZOH): "
        f"{', '.join(_fmt(p) for p in sampled)}",
        "",
        f"{'measured':<26}{'axis':<6}{'poles':<24}{'vs design pair':>15}{'vs sampled':>12}",
    ]
    rows = [(f"linearized t = {lin['t']:.1f} s", lin["axes"]) for lin in report["linearized"]]
    rows.append(("identified from e(t)", report["identified"]))
    for label, axes in rows:
        for i, (axis, pair) in enumerate(zip(report.get("axes", AXES), axes, strict=True)):
            lines.append(
                f"{label if i == 0 else '':<26}{axis:<6}{', '.join(_fmt(p) for p in pair):<24}"
                f"{pair_gap(pair, target):>14.2%}{pole_gap(pair, sampled):>12.2%}"
            )
    worst = max(max(lin["poles"].real) for lin in report["linearized"])
    lines.append(f"largest real part of the 8 linearized poles: {worst:+.3f} (left half-plane: {worst < 0})")
    return "\n".join(lines)


@parameters(REPORT)
def stable(report):
    """Whether every measured pole lies in the open left half-plane.

    Returns
    -------
    bool
    """
    poles = [lin["poles"] for lin in report["linearized"]] + list(report["identified"])
    return all(float(np.max(np.real(p))) < 0 for p in poles) and not math.isnan(
        float(np.real(poles[0]).max())
    )


@parameters(REPORT)
def report_json(report):
    """:func:`pole_report`'s measured poles as JSON-ready data (``[re, im]`` pairs).

    Returns
    -------
    dict
    """

    def pairs(values):
        return [[float(np.real(p)), float(np.imag(p))] for p in np.ravel(values)]

    return {
        "linearized": [{"t": lin["t"], "poles": pairs(lin["poles"])} for lin in report["linearized"]],
        "identified": pairs(report["identified"]),
        "stable": bool(stable(report)),
    }


@parameters(SETUP, PARAM_ERROR)
def command(setup, method, param_error, out):
    """What ``mobman poles`` does: the exact linearization (``method`` ``"jacobian"``), the
    poles measured on the simulated loop against python-control's design (``"measured"``), or
    both; fails when a measured pole is not in the open left half-plane.

    Parameters
    ----------
    method : {"both", "measured", "jacobian"}
        Which analysis.
    out : path-like
        The folder of the pole-zero figure.

    Returns
    -------
    mobman.core.outcome.Outcome
        Its figures (what ``--json`` writes): ``param_error``, ``platform``, and ``measured``
        (the poles measured from the loop and their comparison with the design) and/or
        ``jacobian`` (the exact linearization's report), as ``method`` asks.
    """
    from pathlib import Path

    from mobman.analysis.exact import exact_report, exact_report_json, format_exact_report
    from mobman.present import figures

    done = Outcome({"param_error": bool(param_error), "platform": setup.platform}, "")
    texts = []
    if method in ("jacobian", "both"):
        estimates = setup.parameters(param_error).get("controller", {})
        linear = exact_report(setup.fmus, setup.platform, estimates)
        texts.append(format_exact_report(linear))
        done.figures["jacobian"] = exact_report_json(linear)
    if method in ("measured", "both"):
        report = pole_report(setup.loop(param_error))
        name = "poles_param_error" if param_error else "poles"
        case = "with 3-5 % parameter errors" if param_error else "exact parameters"
        if setup.platform == "car":
            name, case = f"car_{name}", f"car-like, {case}"
        done.files.append(
            figures.pole_zero(report, Path(out) / f"{name}.png", f"Closed-loop error poles, {case}")
        )
        done.failed = not stable(report)
        texts += [format_report(report), f"all measured poles in the left half-plane: {not done.failed}"]
        done.figures["measured"] = report_json(report)
    done.text = "\n".join(texts)
    return done
