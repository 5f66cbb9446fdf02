"""What an identification found, as the command prints it, as its JSON holds it and as an SSP
parameter-values file of the controller's estimates."""

from dataclasses import dataclass, field
from xml.sax.saxutils import quoteattr

from mobman.core.files import expect, kind, read_json
from mobman.scenario.ssp import NS

#: What an estimates file holds, for the messages.
ESTIMATES = "the controller's estimates (the JSON `mobman identify --json` writes)"


@dataclass
class Identification:
    """The plant's parameters estimated from a logged motion.

    Parameters
    ----------
    platform : {"diff", "car"}
        Whose parameters.
    names : tuple of str
        The plant's parameters, in its FMU's order.
    estimates : dict
        ``{name: value}``, None where the motion does not determine it.
    standard_errors : dict
        ``{name: value}``, None where not identified.
    dynamics : mobman.analysis.identification.fit.Fit
        The fit of the base parameters (None when the geometry it needs was not identified).
    kinematics : mobman.analysis.identification.fit.Fit
        The fit of the platform's kinematic parameters.
    arm : mobman.analysis.identification.fit.Fit
        The fit of ``l_1`` and ``l_2``.
    hold : str
        Where the held torques were logged, and how that was decided.
    samples : int
        The samples read.
    step : float
        Their step (s).
    window : float
        The windows' length (s).
    noise : dict
        The noise added (``{"q": ..., "v": ..., "tau": ...}``, empty for none) and its seed.
    alternative_rms : float or None
        With the hold chosen by the fit: the other hold's residual (N m).
    controller : dict
        The controller's estimates: the identified values, and for the others values that keep
        every identified combination, the rest from the prior
        (:func:`mobman.analysis.identification.parameters.complete`).
    """

    platform: str
    names: tuple
    estimates: dict
    standard_errors: dict
    dynamics: object
    kinematics: object
    arm: object
    hold: str
    samples: int
    step: float
    window: float
    noise: dict = field(default_factory=dict)
    alternative_rms: float | None = None
    controller: dict = field(default_factory=dict)

    @property
    def identified(self):
        """The parameters the motion determines."""
        return [n for n in self.names if self.estimates[n] is not None]

    @property
    def not_identified(self):
        """The parameters it does not."""
        return [n for n in self.names if self.estimates[n] is None]

    @property
    def complete(self):
        """Whether every parameter is identified."""
        return not self.not_identified

    def residual_rms(self):
        """The momentum balance's root-mean-square residual over all windows, as a mean
        torque over a window (N m); None without a dynamics fit."""
        return None if self.dynamics is None else self.dynamics.overall_rms() / self.window

    def combinations(self):
        """The combinations the unidentified parameters are determined in, over all fits."""
        fits = (self.arm, self.kinematics, self.dynamics)
        return [c for f in fits if f is not None for c in f.combinations]

    def to_json(self):
        """The JSON document of ``mobman identify --json``.

        Returns
        -------
        dict
            ``platform``; ``estimates`` and ``standard_errors`` (parameter -> value, null where
            the motion does not determine it); ``identified`` (names); ``not_identified``
            (``names``, and ``combinations``: each ``terms`` (base parameter -> coefficient),
            ``text``, ``value``, ``standard_error``); the dynamics' ``rank`` and
            ``condition_number`` (null when singular); ``residual_rms`` (N m, the momentum
            balance's residual as a mean torque over a window); ``samples``, ``step`` and
            ``window`` (s); ``hold`` (how the torques were held, and how that was decided);
            ``noise`` (what was added, and the seed); ``base_parameters`` and
            ``kinematic_parameters`` (each fit's ``names``, ``estimates``, ``rank``,
            ``condition_number``); ``controller`` (the estimates ``--estimates`` sets: the
            identified values, the rest completed from the prior).
        """
        d = self.dynamics
        return {
            "platform": self.platform,
            "estimates": self.estimates,
            "standard_errors": self.standard_errors,
            "identified": self.identified,
            "not_identified": {"names": self.not_identified, "combinations": self.combinations()},
            "rank": d.rank if d else 0,
            "condition_number": d.condition_number if d else None,
            "residual_rms": self.residual_rms(),
            "samples": self.samples,
            "step": self.step,
            "window": self.window,
            "hold": self.hold,
            "noise": self.noise,
            "base_parameters": _fit_json(d),
            "kinematic_parameters": _fit_json(self.kinematics),
            "controller": self.controller,
        }

    def report(self):
        """The text ``mobman identify`` prints: the estimates, what is not identified and why,
        the fit's figures.

        Returns
        -------
        str
        """
        lines = [f"{'parameter':<10} {'estimate':>14} {'std. error':>11}"]
        for n in self.names:
            v, s = self.estimates[n], self.standard_errors[n]
            shown = f"{v:14.8g} {s:11.2g}" if v is not None else f"{'not identified':>14} {'':>11}"
            lines.append(f"{n:<10} {shown}")
        d = self.dynamics
        if d is not None:
            p = len(d.names)
            cond = f"{d.condition_number:.3g}" if d.condition_number else "inf"
            lines.append(
                f"dynamics: rank {d.rank} of {p}, condition number {cond}, residual "
                f"{self.residual_rms():.3g} N m rms, {d.equations} equations from {self.samples} "
                f"samples ({self.window:g} s windows)"
            )
        lines.append(f"torques: {self.hold}")
        for c in self.combinations():
            lines.append(
                f"identified only in combination: {c['text']} = {c['value']:.8g} ± {c['standard_error']:.2g}"
            )
        return "\n".join(lines)

    def ssv_text(self, base=None):
        """The controller's estimates (:attr:`controller`) as an SSP 1.0 parameter set (SSV),
        for a ``ParameterBinding`` of the controller component.

        Parameters
        ----------
        base : dict, optional
            More of the controller's parameters to bind (its gains, ...).

        Returns
        -------
        str
        """
        values = {**(base or {}), **self.controller}
        lines = [
            '<?xml version="1.0" encoding="UTF-8"?>',
            f'<ssv:ParameterSet xmlns:ssv="{NS["ssv"]}" version="1.0" name="identified">',
            "  <ssv:Parameters>",
        ]
        lines += [
            f'    <ssv:Parameter name={quoteattr(n)}><ssv:Real value="{float(v)!r}"/></ssv:Parameter>'
            for n, v in values.items()
        ]
        lines += ["  </ssv:Parameters>", "</ssv:ParameterSet>"]
        return "\n".join(lines) + "\n"


def _fit_json(f):
    if f is None:
        return None
    return {
        "names": list(f.names),
        "estimates": {n: f.value(n) for n in f.names},
        "rank": f.rank,
        "condition_number": f.condition_number,
    }


def read_estimates(path, platform):
    """The controller's estimates in an identification's JSON (its ``controller``).

    Parameters
    ----------
    path : path-like
        The JSON ``mobman identify --json`` wrote.
    platform : {"diff", "car"}
        The loop they are for (the file's must be the same).

    Returns
    -------
    dict
        ``{name: value}``.

    Raises
    ------
    ValueError
        One line: not JSON, not an identification, another platform's, a value not a number.
    """
    doc = read_json(path, ESTIMATES)
    expect(doc, {"platform": str, "controller": dict}, path, ESTIMATES)
    if doc["platform"] != platform:
        raise ValueError(
            f"{path} holds estimates of the {doc['platform']!r} platform, not of the {platform!r} loop "
            f"(add --platform {doc['platform']})"
        )
    for name, value in doc["controller"].items():
        if not (isinstance(value, (int, float)) and not isinstance(value, bool)):
            raise ValueError(
                f"{path}: /controller/{name} is {kind(value)}, not a number: it should hold {ESTIMATES}"
            )
    return {n: float(v) for n, v in doc["controller"].items()}
