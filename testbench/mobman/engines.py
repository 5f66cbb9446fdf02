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

from mobman.ssp import NS, temporary_unpacked

#: What the comparisons record.
SIGNALS = (
    [("controller", f"e_{a}") for a in ("x_E", "y_E", "x_F", "y_F")]
    + [("controller", f"tau_{a}") for a in ("l", "r", "1", "2")]
    + [
        ("plant", n)
        for n in ("x_E", "y_E", "x_F", "y_F", "phi", "theta_1", "theta_2", "theta_l_dot", "theta_r_dot")
    ]
)


def read_ssd(ssp):
    """Components, connections and parameter sets of an ``.ssp``, as written by :mod:`mobman.ssp`.

    Returns
    -------
    dict
        ``components`` ``{name: resource path}``, ``connections`` (4-tuples), ``sets``
        ``{set: {component: {name: (type, value)}}}``.
    """
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    ns = {k: v for k, v in NS.items()}
    out = {"components": {}, "connections": [], "sets": {}}
    for comp in root.iterfind("ssd:System/ssd:Elements/ssd:Component", ns):
        name = comp.get("name")
        out["components"][name] = comp.get("source")
        for ps in comp.iterfind(
            "ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet", ns
        ):
            values = out["sets"].setdefault(ps.get("name"), {}).setdefault(name, {})
            for p in ps.iterfind("ssv:Parameters/ssv:Parameter", ns):
                typed = next(iter(p))
                values[p.get("name")] = (typed.tag.split("}")[1], float(typed.get("value")))
    for c in root.iterfind("ssd:System/ssd:Connections/ssd:Connection", ns):
        out["connections"].append(
            (c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
        )
    return out


def _record(n_points):
    return {"time": np.zeros(n_points), **{f"{r}.{v}": np.zeros(n_points) for r, v in SIGNALS}}


def run_ecos(ssp, parameter_set="paper", step=1e-3, stop_time=8.0):
    """ecos reads the ``.ssp`` itself and applies the named parameter set."""
    from ecospy import EcosLib, EcosSimulation

    EcosLib.set_log_level("warn")
    n = round(stop_time / step)
    rec = _record(n + 1)
    ids = [(f"{r}.{v}", f"{r}::{v}") for r, v in SIGNALS]
    sim = EcosSimulation(ssp_path=str(ssp), step_size=step)
    try:
        sim.init(parameter_set=parameter_set)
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


def run_libcosim(ssp, parameter_set="paper", step=1e-3, stop_time=8.0):
    """libcosim: its own SSP reader on the unpacked package (which applies the first parameter
    set, ``paper``); for another set, the same system built through libcosim's API from the SSD."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    ns_step = round(step * 1e9)
    unpacked = temporary_unpacked(ssp)
    desc = read_ssd(ssp)
    first = next(iter(desc["sets"]))
    if parameter_set == first:
        ex = CosimExecution.from_ssp_file(str(unpacked), step_size=ns_step)
        index = {s.name.decode(): s.index for s in ex.slave_infos()}
        refs = {r: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for r, i in index.items()}
    else:
        ex = CosimExecution.from_step_size(step_size=ns_step)
        index = {
            name: ex.add_local_slave(CosimLocalSlave(fmu_path=str(Path(unpacked) / src), instance_name=name))
            for name, src in desc["components"].items()
        }
        refs = {r: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for r, i in index.items()}
        for a, an, b, bn in desc["connections"]:
            ex.connect_real_variables(index[a], refs[a][an], index[b], refs[b][bn])
        for comp, values in desc["sets"][parameter_set].items():
            for name, (kind, value) in values.items():
                if kind == "Integer":
                    ex.integer_initial_value(index[comp], refs[comp][name], int(value))
                else:
                    ex.real_initial_value(index[comp], refs[comp][name], value)
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    n = round(stop_time / step)
    rec = _record(n + 1)
    by_role = {}
    for r, v in SIGNALS:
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
    """Largest absolute difference of each signal group between an engine and the fmpy bench."""
    groups = {
        "e (m)": [f"controller.e_{a}" for a in ("x_E", "y_E", "x_F", "y_F")],
        "tau (N m)": [f"controller.tau_{a}" for a in ("l", "r", "1", "2")],
        "plant positions (m)": [f"plant.{n}" for n in ("x_E", "y_E", "x_F", "y_F")],
        "plant angles (rad)": [f"plant.{n}" for n in ("phi", "theta_1", "theta_2")],
    }
    return {
        g: max(float(np.nanmax(np.abs(engine[n] - bench[n]))) for n in names) for g, names in groups.items()
    }
