"""The three fits of an identification, each exact on exact data but for a quadrature's error
of order ``h^2``, none differentiating a measured signal.

1. **The arm's reach**, sample by sample: ``E - F = l_1 u(phi + theta_1) + l_2 u(phi +
   theta_1 + theta_2)``.
2. **The platform's kinematics**, window by window: the change of ``(x_F, y_F, phi)`` over a
   window is the integral of the rates ``sum_j kappa_j K_j(q, v)``, by the trapezoidal rule
   over the logged samples.
3. **The dynamics in momentum form**, window by window, with the geometry of 1 and 2: over a
   window ``[t_a, t_b]``, ``M* v`` changes by the torques' impulse less the integral of
   ``W = V* - M*_dot v``: ``(P(t_b) - P(t_a) + int W dt) pi = h sum tau_k``. The torques' impulse
   is exact (they are held over each step, as the co-simulation applied them); ``int W dt`` is
   the trapezoidal rule's.

The windows are ``w`` steps long and one step apart, so no two share a sample: with noise
independent sample to sample their errors are independent (the clusters of
:func:`mobman.analysis.identification.fit.fit`).

"""

import numpy as np

from mobman.analysis.identification.fit import fit


def windows(n, w):
    """Start and end sample of each window of ``w`` steps among samples ``0..n-1``, one step
    apart.

    Parameters
    ----------
    n : int
        The number of samples.
    w : int
        Steps per window.

    Returns
    -------
    tuple of numpy.ndarray
    """
    starts = np.arange(0, n - w, w + 1)
    return starts, starts + w


def trapezoid_sums(f, h):
    """``C[k] = int_0^{t_k} f dt`` by the trapezoidal rule over the samples (axis 0).

    Parameters
    ----------
    f : numpy.ndarray
        Samples along axis 0.
    h : float
        The step (s).

    Returns
    -------
    numpy.ndarray
    """
    c = np.zeros_like(f)
    c[1:] = np.cumsum((f[1:] + f[:-1]) * (h / 2.0), axis=0)
    return c


def arm(motion, arm_terms):
    """Fit 1: ``l_1`` and ``l_2`` from the end effector's positions.

    Parameters
    ----------
    motion : mobman.analysis.identification.log.Motion
        The log.
    arm_terms : numpy.ndarray
        ``(n, 2, 2)``: ``E - F`` per unit of ``l_1``, ``l_2`` at every sample.

    Returns
    -------
    mobman.analysis.identification.fit.Fit
    """
    n = motion.samples
    y = (motion.e - motion.q[:, :2]).reshape(-1)
    clusters = np.repeat(np.arange(n), 2)
    groups = np.tile([0, 1], n)
    return fit(arm_terms.reshape(-1, 2), y, clusters, groups, ("l_1", "l_2"))


def platform(motion, rate_terms, names, w):
    """Fit 2: the kinematic parameters from the platform's motion.

    Parameters
    ----------
    motion : mobman.analysis.identification.log.Motion
        The log.
    rate_terms : numpy.ndarray
        ``(n, 3, n_kinematic)``: the rates ``(x_F_dot, y_F_dot, phi_dot)`` per parameter.
    names : sequence of str
        The kinematic parameters' names.
    w : int
        Steps per window.

    Returns
    -------
    mobman.analysis.identification.fit.Fit
    """
    a, b = windows(motion.samples, w)
    c = trapezoid_sums(rate_terms, motion.h)
    x = (c[b] - c[a]).reshape(-1, len(names))
    y = (motion.q[b, :3] - motion.q[a, :3]).reshape(-1)
    return fit(x, y, np.repeat(np.arange(len(a)), 3), np.tile([0, 1, 2], len(a)), names)


def dynamics(motion, momentum, rest, names, w, hold):
    """Fit 3: the base parameters from the momentum balance of each window.

    Parameters
    ----------
    motion : mobman.analysis.identification.log.Motion
        The log.
    momentum, rest : numpy.ndarray
        ``(n, 4, n_base)``: the columns of ``M* v`` and of ``W`` at every sample.
    names : sequence of str
        The base parameters' names.
    w : int
        Steps per window.
    hold : {"same", "previous"}
        Where the held torques were logged (:meth:`mobman.analysis.identification.log.Motion.held`).

    Returns
    -------
    mobman.analysis.identification.fit.Fit
    """
    a, b = windows(motion.samples, w)
    integral = trapezoid_sums(rest, motion.h)
    x = (momentum[b] - momentum[a] + integral[b] - integral[a]).reshape(-1, len(names))
    impulse = np.zeros((motion.samples, 4))
    impulse[1:] = np.cumsum(motion.held(hold) * motion.h, axis=0)
    y = (impulse[b] - impulse[a]).reshape(-1)
    return fit(x, y, np.repeat(np.arange(len(a)), 4), np.tile([0, 1, 2, 3], len(a)), names)


def with_geometry_errors(dynamics, refit, kinematics, arm):
    """The dynamics fit with the geometry's errors carried into its covariance: the dynamics'
    regressor is built on the estimated geometry, so its errors move the base parameters by
    ``J cov J^T`` (``J`` by a difference of refits one standard error apart).

    Parameters
    ----------
    dynamics : mobman.analysis.identification.fit.Fit
        Fit 3.
    refit : callable
        ``refit(kappa, reach)``: fit 3's estimate on another geometry.
    kinematics, arm : mobman.analysis.identification.fit.Fit
        Fits 2 and 1.

    Returns
    -------
    mobman.analysis.identification.fit.Fit
    """
    cov = dynamics.covariance.copy()
    for which, source in enumerate((kinematics, arm)):
        jac = np.zeros((len(dynamics.names), len(source.names)))
        for i in range(len(source.names)):
            step = max(np.sqrt(max(source.covariance[i, i], 0.0)), 1e-9 * abs(source.estimate[i]))
            moved = source.estimate.copy()
            moved[i] += step
            pair = (moved, arm.estimate) if which == 0 else (kinematics.estimate, moved)
            jac[:, i] = (refit(*pair) - dynamics.estimate) / step
        cov += jac @ source.covariance @ jac.T
    return dynamics.with_covariance(cov)
