"""The exact-linearization report of ``mobman poles``: the transition matrix at points of the
motion, the poles at rest and on each axis against the design, as a dict, JSON and text.
"""

import numpy as np

from mobman.analysis.linearize import Linearizer
from mobman.analysis.transition import designed_rest_polynomial, rest_poles, transition, transition_poles
from mobman.core.docstrings import FMUS, PLATFORM, parameters

#: The report the formatting functions take.
EXACT_REPORT = """\
report : dict
    An :func:`exact_report`.
"""


#: The points of the motion where :func:`exact_report` takes the transition matrix (s).
ALONG = (1.0, 2.5, 4.0, 5.5)


@parameters(FMUS, PLATFORM)
def exact_report(fmus=None, platform="diff", controller_parameters=None, times=ALONG, delta=0.1):
    """The exact linearization of the closed loop at rest and along the motion.

    Parameters
    ----------
    controller_parameters : dict, optional
        The controller's estimates and gains by name (the 3-5 % set, other gains).
    times : sequence of float
        Points of the motion (s) where the transition matrix over ``delta`` is taken.
    delta : float
        Length of each transition (s).

    Returns
    -------
    dict
        ``poles`` and ``polynomial`` at rest, ``gap`` (largest relative gap of a coefficient to
        the designed polynomial), ``free`` (coordinates nothing restores at rest), the gains
        ``k_p``, ``k_v``, ``n_states``, and ``along``: ``(t, Phi_z continuous, Phi_z under the
        1 ms hold)`` at each time.
    """
    from mobman.analysis.design import default_gains
    from mobman.scenario.master import ClosedLoop

    params = dict(controller_parameters or {})
    lin = Linearizer(fmus, controller_parameters=params, platform=platform)
    motion = ClosedLoop(fmus=fmus, parameters={"controller": params}, platform=platform).run(
        max(times) + delta
    )
    along = []
    try:
        poles, poly = rest_poles(lin)
        for t0 in times:
            k = round(t0 / (motion.time[1] - motion.time[0]))
            x0 = np.array([motion[f"plant.{n}"][k] for n in lin.states])
            along.append(
                (t0, transition(lin, x0, t0, delta=delta), transition(lin, x0, t0, delta=delta, hold=1e-3))
            )
    finally:
        lin.free()
    k_p, k_v = default_gains(lin.paths)
    k_p, k_v = params.get("k_p", k_p), params.get("k_v", k_v)
    free = 2 if platform == "car" else 1
    want = designed_rest_polynomial(k_p, k_v, free=free)
    gap = float(np.max(np.abs(poly - want) / np.maximum(1.0, np.abs(want))))
    return {
        "platform": platform,
        "poles": poles,
        "polynomial": poly,
        "gap": gap,
        "free": free,
        "k_p": k_p,
        "k_v": k_v,
        "n_states": lin.n,
        "delta": delta,
        "along": along,
    }


def _pairs(values):
    return [[float(np.real(p)), float(np.imag(p))] for p in np.ravel(values)]


@parameters(EXACT_REPORT)
def exact_report_json(report):
    """:func:`exact_report` as JSON-ready data (poles as ``[re, im]`` pairs).

    Returns
    -------
    dict
    """
    from mobman.analysis.design import sampled_design

    d = report["delta"]
    return {
        "rest": {"poles": _pairs(report["poles"]), "polynomial_gap": report["gap"]},
        "along_the_motion": [
            {
                "t": t0,
                "continuous": _pairs(transition_poles(c, d)),
                "hold_1ms": _pairs(transition_poles(h, d)),
            }
            for t0, c, h in report["along"]
        ],
        "c2d_design_1ms": _pairs(sampled_design(report["k_p"], report["k_v"], 1e-3).real),
    }


@parameters(EXACT_REPORT)
def format_exact_report(report):
    """:func:`exact_report` as text.

    Returns
    -------
    str
    """
    from mobman.analysis.design import sampled_design

    poles, d = report["poles"], report["delta"]
    errors = poles[np.abs(poles) > 1e-6]
    zero = ", ".join(f"{p.real:.1e}" for p in poles[np.abs(poles) <= 1e-6])
    if report["platform"] == "car":
        unrestored = f"  2 poles at {zero}: the heading phi and the fork's turn about P, which nothing restores at rest"
    else:
        unrestored = f"  1 pole at {zero}: the heading phi, which nothing restores while F is held"
    k_p, k_v = report["k_p"], report["k_v"]
    lines = [
        "exact linearization (fmi2GetDirectionalDerivative) of the continuous closed loop, at rest",
        f"in the plan's end configuration, in the plant's {report['n_states']} states:",
        "  8 error poles: " + ", ".join(f"{p.real:.6f}{p.imag:+.1e}j" for p in errors),
        unrestored,
        f"  characteristic polynomial vs (s^2 + {k_v:g} s + {k_p:g})^4 s^{report['free']}: "
        f"largest relative gap {report['gap']:.1e}",
        f"along the motion: the 8 error poles log(eig(Phi_z)) / {d:g} s of the transition matrix over",
        f"{d:g} s in z = [e, e_dot] (real parts; a double pole shows as a close pair):",
    ]
    for t0, cont, held in report["along"]:
        for what, phi_z in (("continuous control: ", cont), ("1 ms sample and hold:", held)):
            lines.append(
                f"  t = {t0:g} s, {what} " + " ".join(f"{x.real:7.3f}" for x in transition_poles(phi_z, d))
            )
    sampled = sampled_design(k_p, k_v, 1e-3).real
    lines.append(f"  python-control c2d of the design under the 1 ms hold: {sampled[0]:.3f}/{sampled[1]:.3f}")
    return "\n".join(lines)
