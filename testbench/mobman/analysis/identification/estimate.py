"""The identification's three fits put together: a log read and checked, the geometry, the
dynamics with the hold that fits, the standard errors with the geometry's carried over, and the
controller's full set of estimates."""

import numpy as np

from mobman.analysis.identification import parameters, stages
from mobman.analysis.identification.log import parse_columns, read_motion
from mobman.analysis.identification.regressor import Regressors
from mobman.analysis.identification.result import Identification

#: The holds ``hold="auto"`` chooses between: the one whose momentum balance fits, by far.
HOLDS = {
    "same": "held from the point they were logged at (Gauss-Seidel: mobman run, the fmpy master)",
    "previous": "held from the point before (Jacobi: ecos, libcosim)",
}

#: The default window (s).
WINDOW = 0.05


def identify(
    path, platform="diff", columns=None, hold="auto", window=WINDOW, noise=None, seed=1, prior=None, fmus=None
):
    """Estimates the plant's parameters from the logged motion in a CSV file.

    Parameters
    ----------
    path : path-like
        The CSV (what ``mobman run`` writes, or any with ``columns``).
    platform : {"diff", "car"}
        The differential drive (13 parameters) or the car-like platform (14).
    columns : dict or str, optional
        ``{our name: the file's}`` (or ``"plant.x_F=x,..."``) for columns named otherwise.
    hold : {"auto", "same", "previous"}
        Where the torques the plant held over each step were logged: at its start (``same``),
        one point before (``previous``), or whichever fits (``auto``).
    window : float
        The length of each window of the integrated fits (s).
    noise : dict, optional
        Gaussian measurement noise to add first, ``{"q": ..., "v": ..., "tau": ...}``.
    seed : int
        The noise's seed.
    prior : dict, optional
        What the controller's estimates of the parameters the motion does not determine start
        from (default: the plant FMU's nominal values).
    fmus : path-like, optional
        Where the plant FMU of the default prior is (as :func:`mobman.fmi.description.find_fmus`).

    Returns
    -------
    mobman.analysis.identification.result.Identification
    """
    if prior is None:
        from mobman.scenario.facts import nominal_parameters

        prior = nominal_parameters(fmus, platform)
    if isinstance(columns, str):
        columns = parse_columns(columns)
    motion = read_motion(path, platform, columns)
    if noise:
        motion = motion.with_noise(noise, seed)
    found = identify_motion(motion, prior, hold, window)
    found.noise = {**noise, "seed": seed} if noise else {}
    return found


def identify_motion(motion, prior, hold="auto", window=WINDOW):
    """:func:`identify` of a motion already read.

    Parameters
    ----------
    motion : mobman.analysis.identification.log.Motion
        The log.
    prior : dict
        As for :func:`identify` (every parameter of the plant).
    hold : {"auto", "same", "previous"}
        As for :func:`identify`.
    window : float
        As for :func:`identify`.

    Returns
    -------
    mobman.analysis.identification.result.Identification
    """
    if hold not in ("auto", *HOLDS):
        raise ValueError(f"hold must be auto, same or previous, not {hold!r}")
    if not (window > 0 and np.isfinite(window)):
        raise ValueError(f"the window must be > 0 s, not {window}")
    regressors = Regressors(motion.platform)
    w = max(2, round(window / motion.h))
    n_base = len(regressors.base_names)
    needed = (w + 1) * (n_base + 2) + 1
    if motion.samples < needed:
        raise ValueError(
            f"{motion.path}: {motion.samples} samples are too few: the fit needs at least {needed} "
            f"({n_base + 2} windows of {w} steps of {motion.h:g} s)"
        )
    if not np.any(motion.v):
        raise ValueError(f"{motion.path}: the motion excites nothing: every rate is zero throughout")
    rate_terms, arm_terms = regressors.kinematics(motion.q, motion.v)
    arm = stages.arm(motion, arm_terms)
    kinematics = stages.platform(motion, rate_terms, regressors.kinematic_names, w)
    found = parameters.geometry(motion.platform, kinematics)
    found |= {"l_1": _own(arm, "l_1"), "l_2": _own(arm, "l_2")}
    dynamics, chosen, other = None, None, None
    if all(v is not None for v, _ in found.values()):
        dynamics, chosen, other = _dynamics(motion, regressors, kinematics, arm, w, hold)
        found |= parameters.inertial(motion.platform, dynamics)
    if dynamics is None or dynamics.rank == 0:
        moved = "the platform and the arm" if dynamics is not None else "the platform"
        raise ValueError(
            f"{motion.path}: the motion excites nothing the fit can use: {moved} must move "
            "(turn and advance, every joint) for the parameters to show"
        )
    names = regressors.names
    missing = [n for n in names if n not in prior]
    if missing:
        raise ValueError(f"the prior has no value for {missing[0]}")
    estimates = {n: found.get(n, (None, None))[0] for n in names}
    prior_base, _ = regressors.base([prior[n] for n in names])
    completed = parameters.complete(motion.platform, dynamics, prior_base, names)
    controller = {n: estimates[n] if estimates[n] is not None else completed.get(n, prior[n]) for n in names}
    return Identification(
        platform=motion.platform,
        names=names,
        estimates=estimates,
        standard_errors={n: found.get(n, (None, None))[1] for n in names},
        dynamics=dynamics,
        kinematics=kinematics,
        arm=arm,
        hold=chosen,
        samples=motion.samples,
        step=motion.h,
        window=w * motion.h,
        alternative_rms=other,
        controller=controller,
    )


def _own(f, name):
    i, value = f.names.index(name), f.value(name)
    return (value, float(np.sqrt(f.covariance[i, i])) if value is not None else None)


def _geometry(platform, kappa, reach):
    """The geometry the dynamics' regressor needs, of the kinematic parameters and the reach."""
    names, f = parameters.GEOMETRY[platform]
    values = f(np.asarray(kappa), [True] * len(kappa))[0]
    return {**dict(zip(names, values, strict=True)), "l_1": reach[0], "l_2": reach[1]}


def _dynamics(motion, regressors, kinematics, arm, w, hold):
    """The dynamics fit with the hold asked for, or the better of the two (and what decided),
    its covariance with the geometry's errors carried over."""

    def fits(geometry, holds):
        params = np.array([geometry.get(n, 1.0) for n in regressors.names])
        momentum, rest = regressors.momentum(params, motion.q, motion.v)
        return {h: stages.dynamics(motion, momentum, rest, regressors.base_names, w, h) for h in holds}

    geometry = _geometry(motion.platform, kinematics.estimate, arm.estimate)
    if hold != "auto":
        found = fits(geometry, [hold])[hold]
        how, other = f"{hold}: {HOLDS[hold]} (as asked)", None
    else:
        both = fits(geometry, list(HOLDS))
        rms = {h: f.overall_rms() / (w * motion.h) for h, f in both.items()}
        hold, second = sorted(HOLDS, key=lambda h: rms[h])
        found, other = both[hold], float(rms[second])
        how = (
            f"{hold}: {HOLDS[hold]}; chosen by the fit, residual {rms[hold]:.3g} N m against "
            f"{rms[second]:.3g} the other way"
        )

    def refit(kappa, reach):
        return fits(_geometry(motion.platform, kappa, reach), [hold])[hold].estimate

    return stages.with_geometry_errors(found, refit, kinematics, arm), how, other
