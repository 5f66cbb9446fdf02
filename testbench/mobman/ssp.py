"""The closed loop as an SSP 1.0 package, ``mobman_closed_loop.ssp`` (SPEC §3).

Generated from the FMUs' model descriptions (which are generated from their variable tables):
components ``trajectory``, ``controller`` and ``plant`` with the ``.fmu`` files in
``resources/``, a connector for every input, output and bound parameter, every connection of the
loop by shared names, two named parameter sets and a ``DefaultExperiment``:

* ``paper`` (the default): SPEC §2 with exact parameters; the plant starts at rest at
  ``q_d(0)`` plus SPEC §2's offset (``q_d(0)`` read from the trajectory FMU);
* ``param_error``: the same start, and the controller's estimates off by SPEC §2's 3-5 %.

Each component carries one ``ParameterBinding`` per set, its ``ssv:ParameterSet`` named after the
set: engines with named parameter sets (ecos) pick one; the values of ``paper`` that differ from
the FMUs' start values are only the plant's start. Connectors are Real or Integer (libcosim
aborts on Enumeration connectors).
"""

import shutil
import tempfile
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

from fmpy import read_model_description

from mobman.fmu import FmuInstance, find_fmus
from mobman.master import ROLES, connections
from mobman.scenario import (
    initial_offset,
    parameter_error_set,
    planned_configuration_names,
    plant_start_names,
)

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
SETS = ("paper", "param_error")


def _descriptions(paths):
    return {role: read_model_description(str(paths[role])) for role in ROLES}


def _names(mds):
    return {
        role: {c: [v.name for v in md.modelVariables if v.causality == c] for c in ("input", "output")}
        for role, md in mds.items()
    }


def plant_start(paths):
    """SPEC §2's plant start: ``q_d(0)`` from the trajectory FMU plus the offset."""
    traj = FmuInstance(paths["trajectory"], "trajectory")
    try:
        traj.enter_initialization(0.0, None)
        traj.exit_initialization(0.0)
        q_d0 = traj.get_reals(planned_configuration_names(paths))
    finally:
        traj.free()
    offset = initial_offset(paths)
    return {n: q + dq for n, q, dq in zip(plant_start_names(paths), q_d0, offset, strict=True)}


def parameter_sets(paths, mds):
    """``{set: {role: {name: value}}}`` of the two parameter sets."""
    from mobman.sensitivity import nominal_parameters

    start = plant_start(paths)
    truth = nominal_parameters(paths)
    return {
        "paper": {"plant": start, "controller": truth},
        "param_error": {"plant": start, "controller": parameter_error_set(truth)},
    }


def _type(md, name):
    return next(v.type for v in md.modelVariables if v.name == name)


def _value(kind, value):
    return repr(float(value)) if kind == "Real" else str(int(value))


def ssd_text(mds, sets, stop_time=8.0):
    """The ``SystemStructure.ssd`` document."""
    names = _names(mds)
    bound = {role: sorted({n for s in sets.values() for n in s.get(role, {})}) for role in ROLES}
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<ssd:SystemStructureDescription "
        + " ".join(f'xmlns:{k}="{v}"' for k, v in NS.items())
        + ' version="1.0" name="mobman_closed_loop" generationTool="mobman-testbench">',
        '  <ssd:System name="closed_loop" description="Papadopoulos &amp; Poulakakis: trajectory, model-based controller and nonholonomic plant (SPEC 2)">',
        "    <ssd:Elements>",
    ]
    for role in ROLES:
        md = mds[role]
        ident = md.coSimulation.modelIdentifier
        lines.append(
            f'      <ssd:Component name="{role}" type="application/x-fmu-sharedlibrary" source="resources/{ident}.fmu">'
        )
        lines.append("        <ssd:Connectors>")
        for kind, items in (
            ("parameter", bound[role]),
            ("input", names[role]["input"]),
            ("output", names[role]["output"]),
        ):
            for n in items:
                lines.append(
                    f'          <ssd:Connector name="{n}" kind="{kind}"><ssc:{_type(md, n)}/></ssd:Connector>'
                )
        lines.append("        </ssd:Connectors>")
        lines.append("        <ssd:ParameterBindings>")
        for set_name in SETS:
            values = sets[set_name].get(role, {})
            lines.append("          <ssd:ParameterBinding>")
            lines.append("            <ssd:ParameterValues>")
            lines.append(f'              <ssv:ParameterSet version="1.0" name="{set_name}">')
            lines.append("                <ssv:Parameters>")
            for n, v in values.items():
                kind = _type(md, n)
                lines.append(
                    f'                  <ssv:Parameter name="{n}"><ssv:{kind} value="{_value(kind, v)}"/></ssv:Parameter>'
                )
            lines.append("                </ssv:Parameters>")
            lines.append("              </ssv:ParameterSet>")
            lines.append("            </ssd:ParameterValues>")
            lines.append("          </ssd:ParameterBinding>")
        lines.append("        </ssd:ParameterBindings>")
        lines.append("      </ssd:Component>")
    lines.append("    </ssd:Elements>")
    lines.append("    <ssd:Connections>")
    for src, sn, dst, dn in connections(names):
        lines.append(
            f"      <ssd:Connection startElement={quoteattr(src)} startConnector={quoteattr(sn)} "
            f"endElement={quoteattr(dst)} endConnector={quoteattr(dn)}/>"
        )
    lines.append("    </ssd:Connections>")
    lines.append("  </ssd:System>")
    lines.append(f'  <ssd:DefaultExperiment startTime="0" stopTime="{stop_time:g}"/>')
    lines.append("</ssd:SystemStructureDescription>")
    return "\n".join(lines) + "\n"


def write_ssp(out, fmus=None, unpacked=None):
    """Writes the ``.ssp`` (a zip of ``SystemStructure.ssd`` and ``resources/*.fmu``).

    Parameters
    ----------
    out : path-like
        The ``.ssp`` file to write.
    fmus : directory or dict, optional
        Where the FMUs are (the repository's ``dist/`` by default).
    unpacked : path-like, optional
        Also lay the package out unzipped in this directory (libcosim reads that form).

    Returns
    -------
    pathlib.Path
        ``out``.
    """
    paths = fmus if isinstance(fmus, dict) else find_fmus(fmus)
    mds = _descriptions(paths)
    text = ssd_text(mds, parameter_sets(paths, mds))
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", text)
        for role in ROLES:
            z.write(paths[role], f"resources/{Path(paths[role]).name}")
    if unpacked is not None:
        unpack(out, unpacked)
    return out


def unpack(ssp, directory):
    """Unzips an ``.ssp`` into ``directory`` (replaced)."""
    directory = Path(directory)
    shutil.rmtree(directory, ignore_errors=True)
    with zipfile.ZipFile(ssp) as z:
        z.extractall(directory)
    return directory


def validate(ssp):
    """Problems found by fmpy's SSP 1.0 schema check of ``SystemStructure.ssd`` (empty if none)."""
    from fmpy.ssp.ssd import validate_tree
    from lxml import etree

    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    try:
        validate_tree(root, "SystemStructureDescription.xsd")
    except Exception as exc:
        return [str(exc)]
    return []


def temporary_unpacked(ssp):
    """An unpacked copy of ``ssp`` in a new temporary directory."""
    return unpack(ssp, Path(tempfile.mkdtemp(prefix="mobman_ssp_")) / "closed_loop")
