"""A logged motion: what the identification reads from a CSV, checked before any fit, and the
measurement noise a study adds to it.

The columns are those ``mobman run`` writes (:data:`COLUMNS`); a file of other names maps them
with ``columns={"plant.x_F": "x", ...}`` (``--columns plant.x_F=x,...``). Every problem a file
can have is refused with one line that names the file, the column and the line.

"""

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

#: The columns each platform's identification reads: time, the configuration ``q``, the
#: independent velocities ``v``, the applied torques ``tau`` and the end effector ``E``.
COLUMNS = {
    "diff": {
        "q": ("plant.x_F", "plant.y_F", "plant.phi", "plant.theta_1", "plant.theta_2"),
        "v": ("plant.theta_l_dot", "plant.theta_r_dot", "plant.theta_1_dot", "plant.theta_2_dot"),
        "tau": ("controller.tau_l", "controller.tau_r", "controller.tau_1", "controller.tau_2"),
        "e": ("plant.x_E", "plant.y_E"),
    },
    "car": {
        "q": ("plant.x_F", "plant.y_F", "plant.phi", "plant.gamma", "plant.theta_1", "plant.theta_2"),
        "v": ("plant.omega", "plant.gamma_dot", "plant.theta_1_dot", "plant.theta_2_dot"),
        "tau": ("controller.tau_w", "controller.tau_g", "controller.tau_1", "controller.tau_2"),
        "e": ("plant.x_E", "plant.y_E"),
    },
}

#: The angles among ``q`` (unwrapped: a log may keep them in (-pi, pi]).
ANGLES = {"diff": (2, 3, 4), "car": (2, 3, 4, 5)}

#: A step is the file's step when it differs from the mean step by less than this, relative
#: (the times ``mobman run`` writes are ``k h`` printed to the last digit).
STEP_TOLERANCE = 1e-6


@dataclass(frozen=True)
class Motion:
    """A logged motion, checked: samples ``0..n`` at ``t_k = t_0 + k h``.

    Parameters
    ----------
    path : pathlib.Path
        The file it came from.
    platform : {"diff", "car"}
        Whose columns it holds.
    h : float
        The step (s).
    t : numpy.ndarray
        ``(n + 1,)`` times (s).
    q : numpy.ndarray
        ``(n + 1, n_q)`` configurations (angles unwrapped).
    v : numpy.ndarray
        ``(n + 1, 4)`` independent velocities.
    tau : numpy.ndarray
        ``(n + 1, 4)`` the torques as logged at each point.
    e : numpy.ndarray
        ``(n + 1, 2)`` the end effector's position.
    """

    path: Path
    platform: str
    h: float
    t: np.ndarray
    q: np.ndarray
    v: np.ndarray
    tau: np.ndarray
    e: np.ndarray

    @property
    def samples(self):
        """The number of samples."""
        return len(self.t)

    def held(self, hold):
        """The torques the plant held over each step ``[t_k, t_k+1)``: those logged at ``t_k``
        (``hold="same"``: ``mobman run``, the fmpy master) or at ``t_k-1`` (``"previous"``,
        ``t_0``'s for the first step: the Jacobi engines, ecos and libcosim).

        Parameters
        ----------
        hold : {"same", "previous"}
            Where the held torques were logged.

        Returns
        -------
        numpy.ndarray
            ``(n, 4)``.
        """
        if hold == "same":
            return self.tau[:-1]
        if hold == "previous":
            return np.vstack([self.tau[:1], self.tau[:-2]])
        raise ValueError(f"hold must be same or previous, not {hold!r}")

    def with_noise(self, sigma, seed):
        """The motion as a sensor would log it: Gaussian noise of standard deviation
        ``sigma["q"]`` on the positions and angles (``q`` and ``E``), ``sigma["v"]`` on the
        rates and ``sigma["tau"]`` on the torques, independent sample to sample.

        Parameters
        ----------
        sigma : dict
            ``{"q": m or rad, "v": rad/s, "tau": N m}``; a missing key adds none.
        seed : int
            The noise's seed.

        Returns
        -------
        Motion
        """
        rng = np.random.default_rng(seed)

        def noisy(a, s):
            return a + rng.normal(0.0, s, a.shape) if s else a

        s = {k: float(sigma.get(k, 0.0)) for k in ("q", "v", "tau")}
        return replace(
            self,
            q=noisy(self.q, s["q"]),
            e=noisy(self.e, s["q"]),
            v=noisy(self.v, s["v"]),
            tau=noisy(self.tau, s["tau"]),
        )


def parse_columns(text):
    """``--columns plant.x_F=x,plant.y_F=y``: ``{"plant.x_F": "x", ...}``.

    Parameters
    ----------
    text : str
        Comma-separated ``OURS=THEIRS`` pairs.

    Returns
    -------
    dict
    """
    mapping = {}
    for pair in filter(None, (p.strip() for p in text.split(","))):
        ours, sep, theirs = pair.partition("=")
        if not (sep and ours.strip() and theirs.strip()):
            raise ValueError(f"{pair!r} is not NAME=COLUMN (e.g. plant.x_F=x)")
        mapping[ours.strip()] = theirs.strip()
    return mapping


def _header(path):
    try:
        with open(path, encoding="utf-8") as f:
            first = f.readline()
    except UnicodeDecodeError:
        raise ValueError(f"{path} is not a text CSV file") from None
    if not first.strip():
        raise ValueError(f"{path} is empty: it should hold a logged motion (a header line, then samples)")
    return [c.strip().strip('"') for c in first.rstrip("\r\n").split(",")]


def read_motion(path, platform="diff", columns=None):
    """Reads and checks a logged motion.

    Parameters
    ----------
    path : path-like
        The CSV: a header line of column names, then one line per sample.
    platform : {"diff", "car"}
        Whose columns to read (:data:`COLUMNS`).
    columns : dict, optional
        ``{our name: the file's name}`` for the columns named otherwise.

    Returns
    -------
    Motion

    Raises
    ------
    ValueError
        One line: a missing column, a value that is not a number, NaN or infinite, time not
        increasing or not on one step, too few samples.
    """
    path = Path(path)
    if platform not in COLUMNS:
        raise ValueError(f"platform must be one of {tuple(COLUMNS)}, not {platform!r}")
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such file (the CSV of a logged motion)")
    header = _header(path)
    mapping = dict(columns or {})
    wanted = {k: list(v) for k, v in COLUMNS[platform].items()}
    known = {n for names in wanted.values() for n in names} | {"time"}
    unknown = sorted(set(mapping) - known)
    if unknown:
        raise ValueError(f"--columns maps {unknown[0]}, which the identification does not read")
    order = ["time"] + [n for names in wanted.values() for n in names]
    index = {}
    for name in order:
        theirs = mapping.get(name, name)
        if theirs not in header:
            hint = "" if name in mapping else f"; map yours with --columns {name}=NAME"
            raise ValueError(f"{path} has no column {theirs!r} (for {name}){hint}")
        index[name] = header.index(theirs)
    try:
        data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=[index[n] for n in order], ndmin=2)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None
    _check_values(path, data, order)
    t = data[:, 0]
    h = _check_time(path, t)
    split = np.cumsum([1] + [len(wanted[k]) for k in ("q", "v", "tau")])
    q, v, tau, e = np.split(data, split, axis=1)[1:]
    q = q.copy()
    q[:, ANGLES[platform]] = np.unwrap(q[:, ANGLES[platform]], axis=0)
    return Motion(path, platform, h, t, q, v, tau, e)


def _check_values(path, data, order):
    bad = ~np.isfinite(data)
    if bad.any():
        row, col = np.argwhere(bad)[0]
        raise ValueError(
            f"{path} line {row + 2}: {order[col]} is {data[row, col]} (every value must be a finite number)"
        )


def _check_time(path, t):
    if len(t) < 3:
        raise ValueError(f"{path} has {len(t)} samples: a motion needs many more (see --window)")
    dt = np.diff(t)
    if (dt <= 0).any():
        k = int(np.argmax(dt <= 0))
        raise ValueError(f"{path} line {k + 3}: time {t[k + 1]!r} does not increase (after {t[k]!r})")
    h = (t[-1] - t[0]) / (len(t) - 1)
    off = np.abs(dt - h) > STEP_TOLERANCE * h
    if off.any():
        k = int(np.argmax(off))
        raise ValueError(
            f"{path} line {k + 3}: a step of {dt[k]:.6g} s where the file's step is {h:.6g} s: the "
            "identification needs the samples of a co-simulation's fixed communication step"
        )
    return h
