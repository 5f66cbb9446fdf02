"""Linear least squares that say what they determine: the rank and condition number of the
regressor, which parameters are identified, the combinations the others are identified in, and
standard errors from the residuals.

The equations come in clusters (a window of the log: its equations share samples and so their
errors; windows share none) and in groups (the kind of equation: a wheel's, a joint's, a
coordinate's, each with its own error size). The fit is weighted by each group's residual size
(two passes, feasible generalized least squares) and the covariance is the cluster-robust
sandwich (jackknife form), so that neither the groups' sizes nor the correlation inside a window
is assumed away.

"""

from dataclasses import dataclass, replace

import numpy as np

#: Singular values below this fraction of the largest count as zero: the column-scaled
#: regressor's directions no motion of the log excites.
RCOND = 1e-9

#: A parameter is identified when its coordinate in the regressor's null space is below this
#: (the null space's basis vectors have length 1).
NULL_TOLERANCE = 1e-6


@dataclass
class Fit:
    """What :func:`fit` found.

    Parameters
    ----------
    names : tuple of str
        The unknowns' names.
    estimate : numpy.ndarray
        The minimum-norm solution (its identified entries and combinations are the fit's).
    covariance : numpy.ndarray
        Its covariance.
    identified : numpy.ndarray
        Whether each unknown is determined on its own.
    rank : int
        The regressor's rank.
    condition_number : float or None
        Of the column-scaled, weighted regressor (None when a column is zero).
    combinations : list of dict
        The combinations the unidentified unknowns are determined in: ``terms`` (name ->
        coefficient, the first 1), ``text``, ``value``, ``standard_error``.
    residual_rms : dict
        The root-mean-square residual of each group.
    equations : int
        How many equations.
    null : numpy.ndarray
        ``(p, p - rank)``: directions of the unknowns the equations do not see.
    """

    names: tuple
    estimate: np.ndarray
    covariance: np.ndarray
    identified: np.ndarray
    rank: int
    condition_number: float | None
    combinations: list
    residual_rms: dict
    equations: int
    null: np.ndarray

    def overall_rms(self):
        """The root-mean-square residual over every equation's group.

        Returns
        -------
        float
        """
        return float(np.sqrt(np.mean(np.square(list(self.residual_rms.values())))))

    def with_covariance(self, covariance):
        """The same fit with another covariance (the combinations' errors follow).

        Parameters
        ----------
        covariance : numpy.ndarray
            ``(p, p)``.

        Returns
        -------
        Fit
        """
        combos = []
        for c in self.combinations:
            v = np.array([c["terms"].get(n, 0.0) for n in self.names])
            combos.append({**c, "standard_error": float(np.sqrt(max(v @ covariance @ v, 0.0)))})
        return replace(self, covariance=covariance, combinations=combos)

    def value(self, name):
        """The estimate of ``name``, or None when it is not identified.

        Parameters
        ----------
        name : str
            An unknown.

        Returns
        -------
        float or None
        """
        i = self.names.index(name)
        return float(self.estimate[i]) if self.identified[i] else None


def _solve(x, y, rank_of):
    u, s, vt = np.linalg.svd(x, full_matrices=False)
    rank = rank_of(s)
    u, s, v = u[:, :rank], s[:rank], vt[:rank].T
    beta = v @ ((u.T @ y) / s) if rank else np.zeros(x.shape[1])
    return beta, s, v


def fit(x, y, clusters, groups, names):
    """Solves ``x beta = y`` in the least-squares sense and says what it determines.

    Parameters
    ----------
    x : numpy.ndarray
        ``(m, p)`` regressor.
    y : numpy.ndarray
        ``(m,)`` right-hand side.
    clusters : numpy.ndarray
        ``(m,)`` integer cluster of each equation (equations of different clusters have
        independent errors).
    groups : numpy.ndarray
        ``(m,)`` integer group of each equation (equations of one group have errors of one size).
    names : sequence of str
        The unknowns' names.

    Returns
    -------
    Fit
    """
    m, p = x.shape
    scale = np.linalg.norm(x, axis=0)
    zero = scale == 0
    scale[zero] = 1.0
    xs = x / scale

    def rank_of(s):
        return int(np.sum(s > s[0] * RCOND)) if s.size and s[0] > 0 else 0

    weights = np.ones(m)
    group_ids = np.unique(groups)
    for _ in range(2):
        used = weights
        beta, s, v = _solve(xs * used[:, None], y * used, rank_of)
        residual = y - xs @ beta
        rms = {int(g): float(np.sqrt(np.mean(residual[groups == g] ** 2))) for g in group_ids}
        floor = max(*rms.values(), np.finfo(float).tiny) * 1e-6
        weights = 1.0 / np.array([max(rms[int(g)], floor) for g in groups])
    rank = v.shape[1]
    # e_j lies in the row space when its part outside, |e_j - V V^T e_j|, vanishes.
    outside = np.sqrt(np.clip(1.0 - np.sum(v**2, axis=1), 0.0, None))
    identified = (outside < NULL_TOLERANCE) & ~zero
    # The cluster-robust sandwich over the weighted equations, in its jackknife form (each
    # cluster's residuals as they would be were it left out): a cluster of high leverage does not
    # make the errors look smaller than they are.
    xw, ew = xs * used[:, None], residual * used
    bread = (v / s**2) @ v.T if rank else np.zeros((p, p))
    ids = np.unique(clusters)
    meat = np.zeros((p, p))
    if rank:
        order = np.argsort(clusters, kind="stable")
        bounds = np.append(np.searchsorted(clusters[order], ids), m)
        for size in np.unique(np.diff(bounds)):
            # The clusters of one size at once: (clusters, size, p) and batched solves.
            starts = bounds[:-1][np.diff(bounds) == size]
            rows = order[starts[:, None] + np.arange(size)]
            xg, eg = xw[rows], ew[rows]
            leverage = xg @ bread @ xg.transpose(0, 2, 1)
            loo = np.linalg.solve(np.eye(size) - leverage, eg[..., None])[..., 0]
            scores = np.einsum("gkp,gk->gp", xg, loo)
            meat += scores.T @ scores
    n_c = len(ids)
    cov_s = bread @ meat @ bread * ((n_c - 1) / n_c if n_c > 1 else np.inf)
    estimate = beta / scale
    covariance = cov_s / np.outer(scale, scale)
    smallest = s[-1] if rank == p and not zero.any() else 0.0
    condition = float(s[0] / smallest) if smallest > 0 else None
    combos = _combinations(v * scale[:, None], identified, names, estimate, covariance)
    null = np.linalg.svd(v, full_matrices=True)[0][:, rank:] if rank else np.eye(p)
    return Fit(
        tuple(names), estimate, covariance, identified, rank, condition, combos, rms, m, null / scale[:, None]
    )


def _combinations(row_space, identified, names, estimate, covariance):
    """The estimable combinations of the unidentified unknowns, in reduced row echelon form."""
    free = np.flatnonzero(~identified)
    if free.size == 0 or row_space.shape[1] == 0:
        return []
    basis = row_space[free].T  # rank x |free|: every row an estimable combination over `free`
    rows = _rref(basis)
    out = []
    for row in rows:
        c = np.zeros(len(names))
        c[free] = row
        terms = {names[j]: float(c[j]) for j in np.flatnonzero(c)}
        out.append(
            {
                "terms": terms,
                "text": _text(terms),
                "value": float(c @ estimate),
                "standard_error": float(np.sqrt(max(c @ covariance @ c, 0.0))),
            }
        )
    return out


def _rref(a, tol=1e-9):
    """The nonzero rows of the reduced row echelon form of ``a`` (partial pivoting)."""
    a = np.array(a, dtype=float)
    rows, cols = a.shape
    r = 0
    for c in range(cols):
        if r == rows:
            break
        pivot = r + int(np.argmax(np.abs(a[r:, c])))
        if abs(a[pivot, c]) <= tol * max(np.abs(a).max(), 1.0):
            continue
        a[[r, pivot]] = a[[pivot, r]]
        a[r] /= a[r, c]
        for i in range(rows):
            if i != r:
                a[i] -= a[i, c] * a[r]
        r += 1
    a = a[:r]
    a[np.abs(a) < tol] = 0.0
    return a


def _text(terms):
    parts = []
    for name, c in terms.items():
        sign = "-" if c < 0 else "+"
        magnitude = f"{abs(c):.6g}"
        shown = f"({name})" if "+" in name else name
        parts.append(f"{sign} {'' if magnitude == '1' else magnitude + '*'}{shown}")
    text = " ".join(parts)
    return text[2:] if text.startswith("+ ") else text
