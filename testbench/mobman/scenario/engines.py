"""The SSP package in co-simulation engines nobody here wrote: libcosim (Open Simulation
Platform, through libcosimpy) and ecos (Vico, through ecospy). Each run records, at every
communication point, the errors, the torques and the plant's outputs, named as in
:class:`mobman.master.Result` (``controller.e_x_E``, ``plant.x_F``, ...).

Both engines step every FMU from the values exchanged at the previous communication point
(Jacobi): the torques the plant holds over ``[t_k, t_k+1)`` come from the measurement at
``t_k-1``, one step of delay the fmpy bench does not have.

"""

import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np

from mobman.core.docstrings import SSP, parameters
from mobman.scenario.ssp import NS, SSDS, temporary_unpacked

#: What the comparisons record.
SIGNALS = (
    [("controller", f"e_{a}") for a in ("x_E", "y_E", "x_F", "y_F")]
    + [("controller", f"tau_{a}") for a in ("l", "r", "1", "2")]
    + [
        ("plant", n)
        for n in ("x_E", "y_E", "x_F", "y_F", "phi", "theta_1", "theta_2", "theta_l_dot", "theta_r_dot")
    ]
)


#: The same for the car-like loop (spec §8): the designed errors of E and P, F's, the torques,
#: the plant's positions, angles and rates.
CAR_SIGNALS = (
    [("controller", f"e_{a}") for a in ("x_E", "y_E", "x_P", "y_P", "x_F", "y_F")]
    + [("controller", f"tau_{a}") for a in ("w", "g", "1", "2")]
    + [
        ("plant", n)
        for n in ("x_E", "y_E", "x_F", "y_F", "phi", "gamma", "theta_1", "theta_2", "omega", "gamma_dot")
    ]
)


@parameters(SSP)
def signals(ssp):
    """What to record of an ``.ssp``: the car loop's signals if it carries the car plant.


    Returns
    -------
    list of str
        ``<component>.<variable>`` names.
    """
    with zipfile.ZipFile(ssp) as z:
        car = "resources/mobman_car_plant.fmu" in z.namelist()
    return CAR_SIGNALS if car else SIGNALS


@parameters(SSP)
def read_ssd(ssp, ssd="SystemStructure.ssd"):
    """Components, connections and parameter values of one system description of an ``.ssp``,
    read as the SSP standard says an engine applies them: every ``ParameterBinding`` of a
    component, in document order, each parameter overriding what an earlier one set.

    Parameters
    ----------
    ssd : str
        The system description inside the package.

    Returns
    -------
    dict
        ``components`` ``{name: resource path}``, ``connections`` (4-tuples), ``values``
        ``{component: {parameter: (type, value)}}`` as applied, ``sets`` the names of the
        parameter sets bound, in order.
    """
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read(ssd))
    ns = dict(NS)
    out = {"components": {}, "connections": [], "values": {}, "sets": []}
    for comp in root.iterfind("ssd:System/ssd:Elements/ssd:Component", ns):
        name = comp.get("name")
        out["components"][name] = comp.get("source")
        applied = out["values"].setdefault(name, {})
        for binding in comp.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", ns):
            for ps in binding.iterfind("ssd:ParameterValues/ssv:ParameterSet", ns):
                if ps.get("name") not in out["sets"]:
                    out["sets"].append(ps.get("name"))
                for p in ps.iterfind("ssv:Parameters/ssv:Parameter", ns):
                    typed = next(iter(p))
                    applied[p.get("name")] = (typed.tag.split("}")[1], float(typed.get("value")))
    for c in root.iterfind("ssd:System/ssd:Connections/ssd:Connection", ns):
        out["connections"].append(
            (c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
        )
    return out


def _record(n_points, recorded=SIGNALS):
    return {"time": np.zeros(n_points), **{f"{r}.{v}": np.zeros(n_points) for r, v in recorded}}


@parameters(SSP)
def run_ecos(ssp, case="paper", step=1e-3, stop_time=8.0):
    """ecos. It reads only an SSP's default system, ``SystemStructure.ssd``, and applies a
    parameter set named at initialization: the ``paper`` case is that. For a variant, the same
    system is built through ecos's structure API (``EcosSimulationStructure``: models,
    connections, and the variant's values as a named parameter set), read from the variant's SSD.

    Parameters
    ----------
    case : str
        The case (``"paper"``, or a variant's set name).
    step : float
        The communication step (s).
    stop_time : float

    Returns
    -------
    dict
        ``{<component>.<variable>: numpy.ndarray}`` and ``time``.
    """
    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure

    EcosLib.set_log_level("warn")
    n = round(stop_time / step)
    recorded = signals(ssp)
    rec = _record(n + 1, recorded)
    ids = [(f"{r}.{v}", f"{r}::{v}") for r, v in recorded]
    if SSDS[case] == "SystemStructure.ssd":
        sim = EcosSimulation(ssp_path=str(ssp), step_size=step)
    else:
        unpacked = temporary_unpacked(ssp)
        desc = read_ssd(ssp, SSDS[case])
        structure = EcosSimulationStructure()
        for name, src in desc["components"].items():
            structure.add_model(name, str(Path(unpacked) / src))
        for a, an, b, bn in desc["connections"]:
            structure.make_real_connection(f"{a}::{an}", f"{b}::{bn}")
        values = {
            f"{comp}::{name}": (int(v) if kind == "Integer" else v)
            for comp, params in desc["values"].items()
            for name, (kind, v) in params.items()
        }
        structure.add_parameter_set(case, values)
        sim = EcosSimulation(structure=structure, step_size=step)
    try:
        sim.init(parameter_set=case)
        for k in range(n + 1):
            if k:
                sim.step()
            rec["time"][k] = sim.get_time()
            for key, ident in ids:
                rec[key][k] = sim.get_real(ident)
        sim.terminate()
    finally:
        sim.free()
    return rec


@parameters(SSP)
def run_libcosim(ssp, case="paper", step=1e-3, stop_time=8.0):
    """libcosim: its own SSP reader on the unpacked package, given the case's system description
    (libcosim loads a ``.ssd`` file as well as a folder holding ``SystemStructure.ssd``).

    Parameters
    ----------
    case : str
    step : float
    stop_time : float

    Returns
    -------
    dict
        As for :func:`run_ecos`.
    """
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    ns_step = round(step * 1e9)
    unpacked = temporary_unpacked(ssp)
    ex = CosimExecution.from_ssp_file(str(Path(unpacked) / SSDS[case]), step_size=ns_step)
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    refs = {r: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for r, i in index.items()}
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    n = round(stop_time / step)
    recorded = signals(ssp)
    rec = _record(n + 1, recorded)
    by_role = {}
    for r, v in recorded:
        by_role.setdefault(r, []).append(v)
    # libcosim initializes on its first step, so the record starts at t_1 (row 0 stays NaN).
    for key in rec:
        rec[key][0] = np.nan
    rec["time"][0] = 0.0
    for k in range(1, n + 1):
        if not ex.step():
            raise RuntimeError(f"libcosim: step {k} failed")
        rec["time"][k] = k * step
        for role, names in by_role.items():
            values = observer.last_real_values(index[role], [refs[role][v] for v in names])
            for v, x in zip(names, values, strict=True):
                rec[f"{role}.{v}"][k] = x
    return rec


def gaps(engine, bench):
    """Largest absolute difference of each signal group between an engine and the fmpy bench.

    Parameters
    ----------
    engine : dict
        An engine's signals (:func:`run_ecos`, :func:`run_libcosim`).
    bench : mobman.scenario.result.Result
        The fmpy run of the same case.

    Returns
    -------
    dict
        ``{group: largest difference}``.
    """
    groups = {
        "e (m)": [f"controller.e_{a}" for a in ("x_E", "y_E", "x_F", "y_F")],
        "tau (N m)": [f"controller.tau_{a}" for a in ("l", "r", "1", "2")],
        "plant positions (m)": [f"plant.{n}" for n in ("x_E", "y_E", "x_F", "y_F")],
        "plant angles (rad)": [f"plant.{n}" for n in ("phi", "theta_1", "theta_2")],
    }
    return {
        g: max(float(np.nanmax(np.abs(engine[n] - bench[n]))) for n in names) for g, names in groups.items()
    }
