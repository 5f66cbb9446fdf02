"""The closed loop as an SSP 1.0 package, ``mobman_closed_loop.ssp`` (spec §3).

Generated from the FMUs' model descriptions (which are generated from their variable tables):
components ``trajectory``, ``controller`` and ``plant`` with the ``.fmu`` files in
``resources/``, a connector for every input, output and bound parameter, every connection of the
loop by shared names and a ``DefaultExperiment``, in two system descriptions, one per case:

* ``SystemStructure.ssd``, the SSP's default system: the ``paper`` case, spec §2 with exact
  parameters; the plant starts at rest at ``q_d(0)`` plus spec §2's offset (``q_d(0)`` read from
  the trajectory FMU);
* ``param_error.ssd``, a variant (the standard's way to ship variants of one system): the same
  start, and the controller's estimates off by spec §2's 3-5 %.

``mobman_car_closed_loop.ssp`` is the same for the car-like platform (spec §8): the car plant and
controller, the trajectory bound to ``platform = 2``, the fork starting along the first motion
(``gamma = beta_d(0) - phi_d(0)``) and spec §8's 3-5 % set in the variant.

An SSP engine applies *all* of a component's parameter bindings, in order, later values winning
(SSP 1.0), so each SSD binds its own case only: one ``ParameterBinding`` per component, its
``ssv:ParameterSet`` named after the case (for engines that select a set by name, as ecos does).
Both sets are also shipped on their own as ``resources/paper.ssv`` and
``resources/param_error.ssv`` (parameters named ``<component>.<parameter>``), for a user or tool
that binds one explicitly; the SSDs do not reference them. Connectors are Real or Integer
(libcosim aborts on Enumeration connectors).

"""

import shutil
import tempfile
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

from mobman.core.docstrings import FMUS, PLATFORM, SSP, parameters
from mobman.core.outcome import Outcome
from mobman.fmi.description import find_fmus, read_description
from mobman.fmi.instance import FmuInstance
from mobman.scenario.facts import paper_relative_errors, parameter_error_set, plant_start_names
from mobman.scenario.master import ROLES, ClosedLoop, connections

#: One case of the package: the model descriptions and the values it binds.
CASE = """\
mds : dict
    The model descriptions by role.
values : dict
    ``{role: {name: value}}``.
set_name : str
    The case.
"""


NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}


#: The system description of each case: the default system, and its variant.
SSDS = {"paper": "SystemStructure.ssd", "param_error": "param_error.ssd"}

#: The variant of a package that binds identified estimates (``mobman ssp --estimates``).
IDENTIFIED = {"identified": "identified.ssd"}


SETS = tuple(SSDS)


def _descriptions(paths):
    return {role: read_description(paths[role]) for role in ROLES}


def _names(mds):
    return {
        role: {c: [v.name for v in md.modelVariables if v.causality == c] for c in ("input", "output")}
        for role, md in mds.items()
    }


def _plan_binding(platform):
    """What the trajectory is bound to: nothing for the differential drive (its default plan),
    ``platform = 2`` for the car."""
    return {"platform": 2} if platform == "car" else {}


def plant_start(paths, platform="diff"):
    """The plant start of spec §2 (§8 for the car): ``q_d(0)`` from the trajectory FMU, as the
    master forms it, plus the offset.

    Parameters
    ----------
    paths : dict
        The FMUs by role (:func:`mobman.fmi.description.find_fmus`).
    platform : {"diff", "car"}

    Returns
    -------
    dict
        ``{<coordinate>_start: value}``.
    """
    loop = ClosedLoop(fmus=paths, platform=platform)
    traj = FmuInstance(paths["trajectory"], "trajectory")
    try:
        traj.enter_initialization(0.0, None)
        traj.set_parameters(_plan_binding(platform))
        traj.exit_initialization(0.0)
        q_d0 = loop.planned_start(traj)
    finally:
        traj.free()
    names = plant_start_names(paths, platform)
    return {n: q + dq for n, q, dq in zip(names, q_d0, loop.plant_offset, strict=True)}


def parameter_sets(paths, mds, platform="diff", estimates=None):
    """``{set: {role: {name: value}}}`` of the two parameter sets, and of ``identified`` with
    ``estimates``.

    Parameters
    ----------
    paths : dict
        The FMUs by role (:func:`mobman.fmi.description.find_fmus`).
    mds : dict
        The model descriptions by role.
    platform : {"diff", "car"}
    estimates : dict, optional
        The controller's estimates of the ``identified`` set (``mobman identify``'s).

    Returns
    -------
    dict
    """
    from mobman.scenario.facts import nominal_parameters

    start = plant_start(paths, platform)
    truth = nominal_parameters(paths, platform)
    estimate = parameter_error_set(truth, paper_relative_errors(paths, platform))
    plan = _plan_binding(platform)
    sets = {
        "paper": {"trajectory": plan, "plant": start, "controller": truth},
        "param_error": {"trajectory": plan, "plant": start, "controller": estimate},
    }
    if estimates:
        unknown = sorted(set(estimates) - set(truth))
        if unknown:
            raise ValueError(f"the estimates name {unknown[0]}, which the controller has no parameter for")
        sets["identified"] = {"trajectory": plan, "plant": start, "controller": {**truth, **estimates}}
    return sets


#: SSP 1.0's connector and parameter types of the FMI types (FMI 3.0 names them by width).
_SSP_TYPE = {"Real": "Real", "Float64": "Real", "Integer": "Integer", "Int32": "Integer"}


def _type(md, name):
    return _SSP_TYPE[next(v.type for v in md.modelVariables if v.name == name)]


def _value(kind, value):
    return repr(float(value)) if kind == "Real" else str(int(value))


def _parameter_lines(md, values, indent):
    lines = []
    for n, v in values.items():
        kind = _type(md, n)
        lines.append(
            f'{indent}<ssv:Parameter name="{n}"><ssv:{kind} value="{_value(kind, v)}"/></ssv:Parameter>'
        )
    return lines


def system_name(car, set_name):
    """The ``name`` of a case's ``SystemStructureDescription``: the package's name for the
    default system, with the case appended for a variant. Engines that read every SSD of a
    package as a variant (OMSimulator) key the variants by this name, so no two may share it.

    Parameters
    ----------
    car : bool
        The car-like loop's package.
    set_name : str
        The case (``"paper"`` is the default system).

    Returns
    -------
    str
    """
    base = "mobman_car_closed_loop" if car else "mobman_closed_loop"
    return base if SSDS.get(set_name) == "SystemStructure.ssd" else f"{base}_{set_name}"


@parameters(CASE)
def ssd_text(mds, values, set_name, stop_time=8.0):
    """The system description of one case: ``values`` is ``{role: {name: value}}`` of the set
    ``set_name``, bound inline, one binding per component.

    Parameters
    ----------
    stop_time : float
        The default experiment's stop time (s).

    Returns
    -------
    str
    """
    names = _names(mds)
    car = mds["plant"].coSimulation.modelIdentifier == "mobman_car_plant"
    system = system_name(car, set_name)
    title = "paper case (spec §2, exact parameters)" if set_name == "paper" else f"variant {set_name}"
    if car:
        title = "car-like platform (spec §8), " + ("exact parameters" if set_name == "paper" else title)
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<ssd:SystemStructureDescription "
        + " ".join(f'xmlns:{k}="{v}"' for k, v in NS.items())
        + f' version="1.0" name="{system}" generationTool="mobman-testbench">',
        '  <ssd:System name="closed_loop" description="Papadopoulos &amp; Poulakakis: trajectory, '
        f'model-based controller and nonholonomic plant; {title}">',
        "    <ssd:Elements>",
    ]
    for role in ROLES:
        md = mds[role]
        ident = md.coSimulation.modelIdentifier
        bound = values.get(role, {})
        lines.append(
            f'      <ssd:Component name="{role}" type="application/x-fmu-sharedlibrary" source="resources/{ident}.fmu">'
        )
        lines.append("        <ssd:Connectors>")
        for kind, items in (
            ("parameter", list(bound)),
            ("input", names[role]["input"]),
            ("output", names[role]["output"]),
        ):
            for n in items:
                lines.append(
                    f'          <ssd:Connector name="{n}" kind="{kind}"><ssc:{_type(md, n)}/></ssd:Connector>'
                )
        lines.append("        </ssd:Connectors>")
        if bound:
            lines += [
                "        <ssd:ParameterBindings>",
                "          <ssd:ParameterBinding>",
                "            <ssd:ParameterValues>",
                f'              <ssv:ParameterSet version="1.0" name="{set_name}">',
                "                <ssv:Parameters>",
                *_parameter_lines(md, bound, "                  "),
                "                </ssv:Parameters>",
                "              </ssv:ParameterSet>",
                "            </ssd:ParameterValues>",
                "          </ssd:ParameterBinding>",
                "        </ssd:ParameterBindings>",
            ]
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


@parameters(CASE)
def ssv_text(mds, values, set_name):
    """One case as a standalone SSV file, parameters named ``<component>.<parameter>``.


    Returns
    -------
    str
    """
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<ssv:ParameterSet xmlns:ssv="{NS["ssv"]}" version="1.0" name="{set_name}">',
        "  <ssv:Parameters>",
    ]
    for role in ROLES:
        prefixed = {f"{role}.{n}": v for n, v in values.get(role, {}).items()}
        for n, v in prefixed.items():
            kind = _type(mds[role], n.split(".", 1)[1])
            lines.append(
                f'    <ssv:Parameter name="{n}"><ssv:{kind} value="{_value(kind, v)}"/></ssv:Parameter>'
            )
    lines += ["  </ssv:Parameters>", "</ssv:ParameterSet>"]
    return "\n".join(lines) + "\n"


@parameters(FMUS, PLATFORM)
def write_ssp(out, fmus=None, unpacked=None, platform="diff", estimates=None):
    """Writes the ``.ssp``: a zip of the SSDs of :data:`SSDS`, ``resources/*.ssv`` and
    ``resources/*.fmu``.

    Parameters
    ----------
    out : path-like
        The ``.ssp`` file to write.
    unpacked : path-like, optional
        Also lay the package out unzipped in this directory (libcosim reads that form).
    estimates : dict, optional
        The controller's estimates of a third variant, ``identified.ssd``.

    Returns
    -------
    pathlib.Path
        ``out``.
    """
    paths = fmus if isinstance(fmus, dict) else find_fmus(fmus, platform=platform)
    mds = _descriptions(paths)
    sets = parameter_sets(paths, mds, platform, estimates)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        for set_name, ssd in ({**SSDS, **IDENTIFIED} if "identified" in sets else SSDS).items():
            z.writestr(ssd, ssd_text(mds, sets[set_name], set_name))
            z.writestr(f"resources/{set_name}.ssv", ssv_text(mds, sets[set_name], set_name))
        for role in ROLES:
            z.write(paths[role], f"resources/{Path(paths[role]).name}")
    if unpacked is not None:
        unpack(out, unpacked)
    return out


@parameters(SSP)
def unpack(ssp, directory):
    """Unzips an ``.ssp`` into ``directory`` (replaced).

    Parameters
    ----------
    directory : str or path-like
    """
    directory = Path(directory)
    shutil.rmtree(directory, ignore_errors=True)
    with zipfile.ZipFile(ssp) as z:
        z.extractall(directory)
    return directory


@parameters(SSP)
def validate(ssp):
    """Problems fmpy's SSP 1.0 schemas find in every SSD and SSV of the package (empty if none).


    Returns
    -------
    list of str
    """
    from fmpy.ssp.ssd import validate_tree
    from lxml import etree

    problems = []
    with zipfile.ZipFile(ssp) as z:
        for name in z.namelist():
            schema = {".ssd": "SystemStructureDescription.xsd", ".ssv": "SystemStructureParameterValues.xsd"}
            xsd = schema.get(Path(name).suffix)
            if xsd is None:
                continue
            try:
                validate_tree(etree.fromstring(z.read(name)), xsd)
            except Exception as exc:
                problems.append(f"{name}: {exc}")
    return problems


@parameters(SSP)
def temporary_unpacked(ssp):
    """An unpacked copy of ``ssp`` in a new temporary directory.


    Returns
    -------
    pathlib.Path
    """
    return unpack(ssp, Path(tempfile.mkdtemp(prefix="mobman_ssp_")) / "closed_loop")


@parameters(FMUS, PLATFORM)
def command(out=None, fmus=None, platform="diff", estimates=None):
    """What ``mobman ssp`` does: the package of ``platform``'s closed loop (:func:`write_ssp`,
    by default ``dist/mobman_closed_loop.ssp`` or ``dist/mobman_car_closed_loop.ssp``) checked
    against the SSP 1.0 schemas (:func:`validate`); fails on any problem.

    Parameters
    ----------
    out : str or path-like, optional
        The ``.ssp`` to write.
    estimates : dict, optional
        The controller's identified estimates, bound in a third variant ``identified.ssd``.

    Returns
    -------
    mobman.core.outcome.Outcome
    """
    name = "mobman_car_closed_loop.ssp" if platform == "car" else "mobman_closed_loop.ssp"
    path = write_ssp(out or Path("dist") / name, fmus=fmus, platform=platform, estimates=estimates)
    problems = validate(path)
    lines = [f"SSP 1.0 schema: {p}" for p in problems]
    lines.append(f"wrote {path} (SSP 1.0 schema check: {'passed' if not problems else 'FAILED'})")
    return Outcome({}, "\n".join(lines), failed=bool(problems))
