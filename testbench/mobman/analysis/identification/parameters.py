"""From the identified combinations back to the plant's parameters, with their standard errors
(first order, through the map's Jacobian).

Each body of the dynamics is a mass ``m`` whose centre lies ``d`` from a point of known motion,
with the inertia ``J`` about its centre: the dynamics determine ``m``, ``m d`` and
``J + m d^2`` (:mod:`mobman_model::identification` in the model crate), hence ``m = m``,
``d = (m d) / m`` and ``J = (J + m d^2) - (m d)^2 / m``. The kinematics determine ``r/2``,
``l_G r / b`` and ``r / b`` (differential drive) or ``r`` and ``r / l`` (car), and the arm's
reach ``l_1`` and ``l_2`` directly.

"""

import numpy as np

#: Each platform's bodies as (mass, offset, inertia) names: the differential drive's platform
#: turns about its centre G (no offset); the car's centre lies ``l_G`` behind F; its fork is
#: an inertia alone.
BODIES = {
    "diff": (("m_0", None, "J_0"), ("m_1", "l_c1", "J_1"), ("m_2", "l_c2", "J_2")),
    "car": (("m_0", "l_G", "J_0"), ("m_1", "l_c1", "J_1"), ("m_2", "l_c2", "J_2"), (None, None, "J_s")),
}


def base_names(platform):
    """The base parameters' names, in the model crate's order (a test holds them to it).

    Parameters
    ----------
    platform : {"diff", "car"}
        Whose.

    Returns
    -------
    tuple of str
    """
    names = []
    for m, d, j in BODIES[platform]:
        if d:
            names += [m, f"{m}*{d}", f"{j}+{m}*{d}^2"]
        else:
            names += [n for n in (m, j) if n]
    return tuple(names)


def _body_map(values, identified):
    """``(m, d, J)`` of ``(m, m d, J + m d^2)``, their Jacobian and which are identified."""
    a, b, c = values
    out = np.array([a, b / a, c - b * b / a])
    jac = np.array([[1.0, 0.0, 0.0], [-b / a**2, 1.0 / a, 0.0], [b * b / a**2, -2.0 * b / a, 1.0]])
    ok = np.array([identified[0], identified[0] and identified[1], all(identified)])
    return out, jac, ok


def inertial(platform, fit):
    """The plant's inertial parameters of a fit of the base parameters.

    Parameters
    ----------
    platform : {"diff", "car"}
        Whose.
    fit : mobman.analysis.identification.fit.Fit
        The fit of :func:`base_names`.

    Returns
    -------
    dict
        ``{name: (value or None, standard error or None)}``.
    """
    return _mapped(_inertial_maps(platform), fit)


def _inertial_maps(platform):
    """For each body: its physical names, the base indices and the map of their values."""
    maps, i = [], 0
    for m, d, j in BODIES[platform]:
        if d:
            maps.append(((m, d, j), (i, i + 1, i + 2), _body_map))
            i += 3
        else:
            names = tuple(n for n in (m, j) if n)
            maps.append((names, tuple(range(i, i + len(names))), _identity))
            i += len(names)
    return maps


def _identity(values, identified):
    return np.asarray(values, float), np.eye(len(values)), np.asarray(identified, bool)


def _diff_geometry(values, identified):
    h, g, k = values
    out = np.array([2.0 * h, 2.0 * h / k, g / k])
    jac = np.array([[2.0, 0.0, 0.0], [2.0 / k, 0.0, -2.0 * h / k**2], [0.0, 1.0 / k, -g / k**2]])
    ok = np.array([identified[0], identified[0] and identified[2], identified[1] and identified[2]])
    return out, jac, ok


def _car_geometry(values, identified):
    r, rl = values
    out = np.array([r, r / rl])
    jac = np.array([[1.0, 0.0], [1.0 / rl, -r / rl**2]])
    return out, jac, np.array([identified[0], identified[0] and identified[1]])


#: The platform's geometry of its kinematic parameters.
GEOMETRY = {"diff": (("r", "b", "l_G"), _diff_geometry), "car": (("r", "l"), _car_geometry)}


def geometry(platform, fit):
    """The platform's geometry of a fit of the kinematic parameters.

    Parameters
    ----------
    platform : {"diff", "car"}
        Whose.
    fit : mobman.analysis.identification.fit.Fit
        The fit of the kinematic parameters.

    Returns
    -------
    dict
        ``{name: (value or None, standard error or None)}``.
    """
    names, f = GEOMETRY[platform]
    return _mapped([(names, tuple(range(len(fit.names))), f)], fit)


def _mapped(maps, fit):
    out = {}
    for names, indices, f in maps:
        idx = list(indices)
        ok_in = fit.identified[idx]
        with np.errstate(divide="ignore", invalid="ignore"):
            values, jac, ok = f(fit.estimate[idx], ok_in)
        cov = jac @ fit.covariance[np.ix_(idx, idx)] @ jac.T
        for name, value, var, determined in zip(names, values, np.diag(cov), ok, strict=True):
            good = bool(determined) and np.isfinite(value)
            se = float(np.sqrt(var)) if good and np.isfinite(var) and var >= 0 else None
            out[name] = (float(value) if good else None, se if good else None)
    return out


def complete(platform, fit, prior_base, names):
    """A full set of inertial parameters that satisfies every combination the fit determines,
    the rest taken from a prior: the base parameters closest to the prior's (relatively) along
    the directions the motion does not see. The dynamics of such a set are those the log
    determines, whatever the prior: what a model-based controller needs.

    Parameters
    ----------
    platform : {"diff", "car"}
        Whose.
    fit : mobman.analysis.identification.fit.Fit
        The fit of the base parameters.
    prior_base : numpy.ndarray
        The prior's base parameters.
    names : sequence of str
        The names to return (the inertial ones are filled).

    Returns
    -------
    dict
        ``{name: value}`` of the inertial parameters.

    Raises
    ------
    ValueError
        If the completed set is not physical (a mass, offset or inertia not > 0).
    """
    weight = np.abs(prior_base)
    n = fit.null / weight[:, None]
    z = np.linalg.lstsq(n, (prior_base - fit.estimate) / weight, rcond=None)[0] if n.size else []
    base = fit.estimate + fit.null @ z if n.size else fit.estimate
    out = {}
    for body, idx, f in _inertial_maps(platform):
        values = f(base[list(idx)], [True] * len(idx))[0]
        out |= dict(zip(body, values, strict=True))
    bad = [k for k, v in out.items() if not v > 0]
    if bad:
        raise ValueError(
            f"the parameters completed from the prior are not physical ({bad[0]} = {out[bad[0]]:.6g}): "
            "give a prior closer to the plant"
        )
    return {k: float(v) for k, v in out.items() if k in names}
