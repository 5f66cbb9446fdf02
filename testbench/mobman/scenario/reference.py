"""Reference results of each FMU's default experiment, computed independently of the Rust code.

Like the Modelica Reference FMUs' ``<id>_ref.csv``: what ``fmpy simulate`` must give for each
FMU alone with its defaults, from closed forms written here from spec §1-§2 and the paper:

- ``mobman_trajectory``: the reference of spec §2 (the rest-to-rest time law, the crack on the
  chord, the F parabola with its tangent condition) and its first two time derivatives, by
  the chain rule, and the start of F implied by the start posture;
- ``mobman_plant``: with no torque the plant stays at rest where it starts: its outputs are the
  forward kinematics (Eqs. 2-6) of the start configuration, all rates and the energy zero;
- ``mobman_controller``: with its default inputs (all zero but ``theta_2``) the error and the
  torques are zero and ``det_J_a = l_G l_1 l_2 r^2 sin(theta_2) / b`` (Eq. 12, spec §1);
- ``mobman_car_plant``, ``mobman_car_controller`` (spec §8): the same two facts for the car-like
  platform (at rest where it starts; zero errors and torques, ``det_J = d_look r l_1 l_2
  sin(theta_2)``).

The numbers must not depend on the machine that computes them (a test recomputes them and
compares bit for bit): NumPy's array ``sin``, ``cos`` and ``**`` and LAPACK's solvers take code
paths chosen by the CPU (AVX-512 or not) that differ in the last bit. So every elementary function
here is evaluated correctly rounded (:func:`sin`, :func:`cos`, :func:`tan`: mpmath at 113 bits,
rounded once to the nearest double), powers are products, the F parabola is solved in closed
form, and the rest is IEEE arithmetic, which is exact on every CPU.

``python -m mobman.reference --out DIR`` writes ``DIR/<id>/<id>_ref.csv``; the packager ships
each as ``documentation/<id>_ref.csv``, and a test compares fmpy's run of every ``.fmu`` with it.

"""

import argparse
import csv
import math
from pathlib import Path

import mpmath
import numpy as np
from fmpy import read_model_description

from mobman.core.docstrings import parameters

#: Output times of the reference results (s): every 10 ms of the 8 s default experiment.
OUTPUT_INTERVAL = 0.01


#: The model description each reference is computed from.
MD = """\
md : fmpy.model_description.ModelDescription
    The FMU's model description (its start values and default experiment).
"""


#: Working precision of the elementary functions (bits): far beyond a double's 53, so rounding
#: the result once gives the correctly rounded value.
PRECISION = 113


def _correctly_rounded(name):
    def function(x):
        f = getattr(mpmath, name)
        with mpmath.workprec(PRECISION):
            values = [float(f(mpmath.mpf(float(v)))) for v in np.ravel(x)]
        return values[0] if np.ndim(x) == 0 else np.array(values).reshape(np.shape(x))

    function.__name__ = name
    function.__doc__ = f"""``{name}`` of a float or an array, correctly rounded to a double.

    Parameters
    ----------
    x : float or array_like
        In radians.
    """
    return function


sin, cos, tan = (_correctly_rounded(n) for n in ("sin", "cos", "tan"))


def _starts(md):
    return {
        v.name: (float(v.start) if v.type in ("Real", "Float64") else int(v.start))
        for v in md.modelVariables
        if v.start
    }


@parameters(MD)
def times(md):
    """The output times of the default experiment, every ``OUTPUT_INTERVAL``.

    Returns
    -------
    numpy.ndarray
    """
    exp = md.defaultExperiment
    n = round((float(exp.stopTime) - float(exp.startTime)) / OUTPUT_INTERVAL)
    return float(exp.startTime) + OUTPUT_INTERVAL * np.arange(n + 1)


def arm_tip(theta_1, theta_2, l_1, l_2):
    """The arm's tip relative to its base F (Eq. 4's arm terms).

    Parameters
    ----------
    theta_1, theta_2 : float
        The shoulder angle (from the heading) and the elbow angle (rad).
    l_1, l_2 : float
        The link lengths (m).

    Returns
    -------
    tuple of float
    """
    return (
        l_1 * cos(theta_1) + l_2 * cos(theta_1 + theta_2),
        l_1 * sin(theta_1) + l_2 * sin(theta_1 + theta_2),
    )


def parabola(x_0, y_0, x_1, y_1, slope_0):
    """``(c0, c1, c2)`` of ``y = c0 + c1 x + c2 x^2`` through ``(x_0, y_0)`` and ``(x_1, y_1)``
    with slope ``slope_0`` at ``x_0``, in closed form (``y = y_0 + m u + c2 u^2``, ``u = x - x_0``).

    Parameters
    ----------
    x_0, y_0, x_1, y_1 : float
        The two points.
    slope_0 : float
        The slope at ``x_0``.

    Returns
    -------
    tuple of float
    """
    dx = x_1 - x_0
    c2 = (y_1 - y_0 - slope_0 * dx) / (dx * dx)
    return y_0 - slope_0 * x_0 + c2 * x_0 * x_0, slope_0 - 2 * c2 * x_0, c2


@parameters(MD)
def trajectory(md):
    """Columns of the trajectory FMU's default run, by output name."""
    p = _starts(md)
    t = times(md)
    big_t = p["motion_time"]
    tau = np.clip(t / big_t, 0.0, 1.0)
    moving = t < big_t - 1e-9
    tau2 = tau * tau
    s = 3 * tau2 - 2 * tau2 * tau
    s_d = np.where(moving, (6 * tau - 6 * tau2) / big_t, 0.0)
    s_dd = np.where(moving, (6 - 12 * tau) / (big_t * big_t), 0.0)
    phi0, th1, th2 = p["phi_start"], p["theta_1_start"], p["theta_2_start"]
    ax, ay = arm_tip(th1, th2, p["l_1"], p["l_2"])
    c, sn = cos(phi0), sin(phi0)
    x_f0 = p["x_E_start"] - (c * ax - sn * ay)
    y_f0 = p["y_E_start"] - (sn * ax + c * ay)
    # y_F = c0 + c1 x + c2 x^2 through both ends, tangent at F0 along the start heading.
    x_ff, y_ff = p["x_F_end"], p["y_F_end"]
    c0, c1, c2 = parabola(x_f0, y_f0, x_ff, y_ff, tan(phi0))
    dx_f = x_ff - x_f0
    x_f = x_f0 + dx_f * s
    x_f_d, x_f_dd = dx_f * s_d, dx_f * s_dd
    slope = c1 + 2 * c2 * x_f
    dx_e, dy_e = p["x_E_end"] - p["x_E_start"], p["y_E_end"] - p["y_E_start"]
    w, amp = 2 * math.pi * p["crack_waves"], p["crack_amplitude"]
    # x_E moves with s, and u = s on the chord: y_E = y_E0 + dy s + A sin(w s).
    sin_ws, cos_ws = sin(w * s), cos(w * s)
    dy_ds = dy_e + amp * w * cos_ws
    d2y_ds2 = -amp * (w * w) * sin_ws
    return {
        "x_E_d": p["x_E_start"] + dx_e * s,
        "y_E_d": p["y_E_start"] + dy_e * s + amp * sin_ws,
        "x_F_d": x_f,
        "y_F_d": c0 + c1 * x_f + c2 * (x_f * x_f),
        "x_E_dot_d": dx_e * s_d,
        "y_E_dot_d": dy_ds * s_d,
        "x_F_dot_d": x_f_d,
        "y_F_dot_d": slope * x_f_d,
        "x_E_ddot_d": dx_e * s_dd,
        "y_E_ddot_d": dy_ds * s_dd + d2y_ds2 * (s_d * s_d),
        "x_F_ddot_d": x_f_dd,
        "y_F_ddot_d": slope * x_f_dd + 2 * c2 * (x_f_d * x_f_d),
        # spec §8: the car-like direction of travel; the default platform is the differential drive.
        "beta_d": np.zeros_like(t),
        "beta_dot_d": np.zeros_like(t),
        "beta_ddot_d": np.zeros_like(t),
        "x_F_start": np.full_like(t, x_f0),
        "y_F_start": np.full_like(t, y_f0),
    }


def _at_rest(md, steering, rates):
    """A plant's default run: at rest at its start (no torque), ``steering`` its extra angles
    by name and ``rates`` its velocity outputs (all zero)."""
    p = _starts(md)
    t = times(md)
    x_f, y_f, phi = p["x_F_start"], p["y_F_start"], p["phi_start"]
    th1, th2 = p["theta_1_start"], p["theta_2_start"]
    ax, ay = arm_tip(th1, th2, p["l_1"], p["l_2"])
    c, s = cos(phi), sin(phi)
    constant = {
        "x_E": x_f + c * ax - s * ay,
        "y_E": y_f + s * ax + c * ay,
        "x_F": x_f,
        "y_F": y_f,
        "phi": phi,
    }
    constant |= {name: p[start] for name, start in steering.items()}
    constant |= {"theta_1": th1, "theta_2": th2}
    zero = ["x_E_dot", "y_E_dot", "x_F_dot", "y_F_dot", "phi_dot", *rates, "theta_1_dot", "theta_2_dot"]
    out = {n: np.full_like(t, v) for n, v in constant.items()}
    out.update({n: np.zeros_like(t) for n in [*zero, "kinetic_energy", "constraint_residual"]})
    return out


@parameters(MD)
def plant(md):
    """Columns of the plant FMU's default run (no torque: at rest at its start)."""
    return _at_rest(md, {}, ["theta_l_dot", "theta_r_dot"])


@parameters(MD)
def controller(md):
    """Columns of the controller FMU's default run (constant default inputs)."""
    p = _starts(md)
    t = times(md)
    det = p["l_G"] * p["l_1"] * p["l_2"] * (p["r"] * p["r"]) * sin(p["theta_2"]) / p["b"]
    zero = ["tau_l", "tau_r", "tau_1", "tau_2", "e_x_E", "e_y_E", "e_x_F", "e_y_F"]
    out = {n: np.zeros_like(t) for n in zero}
    out["det_J_a"] = np.full_like(t, det)
    return out


@parameters(MD)
def car_plant(md):
    """Columns of the car plant FMU's default run (no torque: at rest at its start, spec §8)."""
    return _at_rest(md, {"gamma": "gamma_start"}, ["omega", "gamma_dot"])


@parameters(MD)
def car_controller(md):
    """Columns of the car controller FMU's default run: with its default inputs (all zero but
    ``theta_2``) P and its reference coincide, the errors and torques are zero, and
    ``det_J = d_look r l_1 l_2 sin(theta_2)`` (spec §8)."""
    p = _starts(md)
    t = times(md)
    det = p["d_look"] * p["r"] * p["l_1"] * p["l_2"] * sin(p["theta_2"])
    zero = ["tau_w", "tau_g", "tau_1", "tau_2", "e_x_E", "e_y_E", "e_x_P", "e_y_P"]
    out = {n: np.zeros_like(t) for n in [*zero, "e_x_F", "e_y_F"]}
    out["det_J"] = np.full_like(t, det)
    return out


REFERENCES = {
    "mobman_trajectory": trajectory,
    "mobman_plant": plant,
    "mobman_controller": controller,
    "mobman_car_plant": car_plant,
    "mobman_car_controller": car_controller,
}


def reference(fmu_or_xml):
    """``(time, {output: column})`` of the reference result of a ``.fmu`` (or its XML).

    Parameters
    ----------
    fmu_or_xml : str or path-like

    Returns
    -------
    tuple
    """
    md = read_model_description(str(fmu_or_xml))
    columns = REFERENCES[md.coSimulation.modelIdentifier](md)
    return times(md), columns


def write_csv(path, t, columns):
    """Writes a reference CSV: ``time`` and each column, every value in full precision (``repr``).

    Parameters
    ----------
    path : pathlib.Path
    t : numpy.ndarray
    columns : dict
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", *columns])
        for k, tk in enumerate(t):
            w.writerow([repr(float(tk)), *(repr(float(columns[n][k])) for n in columns)])


def main(argv=None):
    """``python -m mobman.reference [--xml DIR] [--out DIR]``: every FMU's reference CSV from its checked-in model description.

    Parameters
    ----------
    argv : list of str, optional
    """
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--xml", default="modelDescription", help="the checked-in model descriptions")
    ap.add_argument("--out", default="fmu", help="writes OUT/<crate>/<id>_ref.csv")
    args = ap.parse_args(argv)
    for fmu_id in REFERENCES:
        t, columns = reference(Path(args.xml) / f"{fmu_id}.xml")
        path = Path(args.out) / fmu_id.removeprefix("mobman_") / f"{fmu_id}_ref.csv"
        write_csv(path, t, columns)
        print(path)


if __name__ == "__main__":
    main()
