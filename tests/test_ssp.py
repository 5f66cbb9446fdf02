"""The closed loop as an SSP 1.0 package, run by two engines nobody here wrote (libcosim, ecos)
and compared with the fmpy bench."""

import zipfile

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import DIST
from mobman import ClosedLoop, parameter_error_set
from mobman.scenario.engines import read_ssd, run_ecos, run_libcosim
from mobman.scenario.facts import initial_offset, nominal_parameters, plant_start_names
from mobman.scenario.ssp import SETS, SSDS, validate

# Whole runs, studies or other engines: `make test-quick` leaves these out.
pytestmark = pytest.mark.slow

SSP = DIST / "mobman_closed_loop.ssp"
E = [f"controller.e_{a}" for a in ("x_E", "y_E", "x_F", "y_F")]
TAU = [f"controller.tau_{a}" for a in ("l", "r", "1", "2")]
PLANT = [
    f"plant.{n}"
    for n in ("x_E", "y_E", "x_F", "y_F", "phi", "theta_1", "theta_2", "theta_l_dot", "theta_r_dot")
]


def gap(a, b, names, shift=0):
    """Largest |a - b| over ``names``; ``shift`` compares a[k + shift] with b[k]."""
    n = len(b["time"]) - shift
    return max(float(np.nanmax(np.abs(a[x][shift : shift + n] - b[x][:n]))) for x in names)


@pytest.fixture(scope="module")
def ssp():
    if not SSP.exists():
        pytest.fail(f"{SSP} is missing: run `make ssp`")
    return SSP


def test_package_is_valid_ssp_1_0(ssp, tmp_path):
    assert validate(ssp) == []
    names = set(zipfile.ZipFile(ssp).namelist())
    assert {
        "SystemStructure.ssd",
        "param_error.ssd",
        "resources/paper.ssv",
        "resources/param_error.ssv",
        *(f"resources/mobman_{r}.fmu" for r in ("plant", "controller", "trajectory")),
    } <= names
    # The check can fail: a connection to nowhere is not SSP.
    broken = tmp_path / "broken.ssp"
    with zipfile.ZipFile(ssp) as src, zipfile.ZipFile(broken, "w") as dst:
        text = (
            src.read("SystemStructure.ssd")
            .decode()
            .replace("<ssd:Connections>", "<ssd:Connections><ssd:Nonsense/>")
        )
        dst.writestr("SystemStructure.ssd", text)
    assert validate(broken)


def _ssd_names(ssp):
    from lxml import etree

    with zipfile.ZipFile(ssp) as z:
        return {n: etree.fromstring(z.read(n)).get("name") for n in z.namelist() if n.endswith(".ssd")}


@pytest.mark.parametrize("path", sorted([*DIST.glob("*.ssp"), *DIST.glob("fmi3/*.ssp")]), ids=str)
def test_every_system_structure_of_a_package_has_its_own_name(path):
    # Issue 20: OMSimulator reads every .ssd of an archive as a variant of one model and keys the
    # variants by the SystemStructureDescription's name; two alike and it refuses the package.
    names = _ssd_names(path)
    assert set(names) == set(SSDS.values())
    assert len(set(names.values())) == len(names), names
    base = "mobman_car_closed_loop" if "car" in path.name else "mobman_closed_loop"
    assert names["SystemStructure.ssd"] == base
    assert names["param_error.ssd"] == f"{base}_param_error"


def test_the_packages_to_check_are_all_there():
    # The check above runs over what `make ssp` wrote: all four packages, so none slips past it.
    found = {p.relative_to(DIST).as_posix() for p in [*DIST.glob("*.ssp"), *DIST.glob("fmi3/*.ssp")]}
    assert found == {
        f"{d}{n}.ssp" for d in ("", "fmi3/") for n in ("mobman_closed_loop", "mobman_car_closed_loop")
    }


@pytest.mark.parametrize("case", SETS)
def test_structure_wires_outputs_to_inputs_by_name(ssp, case):
    desc = read_ssd(ssp, SSDS[case])
    assert set(desc["components"]) == {"trajectory", "controller", "plant"}
    mds = {r: read_model_description(str(DIST / f"mobman_{r}.fmu")) for r in desc["components"]}
    causality = {r: {v.name: v.causality for v in md.modelVariables} for r, md in mds.items()}
    assert len(desc["connections"]) == 12 + 15 + 4
    for a, an, b, bn in desc["connections"]:
        assert an == bn and causality[a][an] == "output" and causality[b][bn] == "input"
    # Every input of the controller and the plant is connected exactly once.
    sinks = [(b, bn) for _, _, b, bn in desc["connections"]]
    for r in ("controller", "plant"):
        inputs = [n for n, c in causality[r].items() if c == "input"]
        assert sorted(n for b, n in sinks if b == r) == sorted(inputs)
    text = zipfile.ZipFile(ssp).read(SSDS[case]).decode()
    assert 'version="1.0"' in text and "<ssd:DefaultExperiment" in text and "Enumeration" not in text


def spec_values():
    """What each case must bind, computed here: spec §2's plant start (q_d(0) from the
    trajectory FMU plus the offset), the truth for the controller, or its 3-5 % estimates."""
    from mobman.fmi.instance import FmuInstance

    traj = FmuInstance(DIST / "mobman_trajectory.fmu", "trajectory")
    try:
        traj.enter_initialization(0.0, None)
        traj.exit_initialization(0.0)
        q_d0 = traj.get_reals(["x_F_d", "y_F_d", "phi_d", "theta_1_d", "theta_2_d"])
    finally:
        traj.free()
    start = {n: q + dq for n, q, dq in zip(plant_start_names(), q_d0, initial_offset(), strict=True)}
    truth = nominal_parameters()
    return {
        "paper": {"plant": start, "controller": truth},
        "param_error": {"plant": start, "controller": parameter_error_set(truth)},
    }


@pytest.mark.parametrize("case", SETS)
def test_each_system_binds_exactly_its_case(ssp, case, tmp_path):
    # Issue 9: an engine applies every binding of a component in order (SSP 1.0), so what a
    # standards-following reader ends up with must be exactly the case's values: the default
    # SystemStructure.ssd the paper case, the variant param_error.ssd the 3-5 % set.
    desc = read_ssd(ssp, SSDS[case])
    assert desc["sets"] == [case]
    want = spec_values()[case]
    got = {comp: {n: v for n, (_, v) in values.items()} for comp, values in desc["values"].items()}
    assert got == {"trajectory": {}, **want}
    # fmpy's own SSD reader reads it too (it reads an archive's SystemStructure.ssd, so the
    # variant is given to it as the default system of an archive of its own).
    from fmpy.ssp.ssd import read_ssd as fmpy_read_ssd

    view = tmp_path / f"{case}.ssp"
    with zipfile.ZipFile(ssp) as src, zipfile.ZipFile(view, "w") as dst:
        dst.writestr("SystemStructure.ssd", src.read(SSDS[case]))
    system = fmpy_read_ssd(str(view)).system
    for comp in system.elements:
        applied = {}
        for binding in comp.parameterBindings:
            for ps in binding.parameterValues:
                assert ps.name == case
                applied.update({p.name: float(p.value) for p in ps.parameters})
        assert applied == want.get(comp.name, {}), comp.name
    # The standalone SSV carries the same values, named <component>.<parameter>.
    from lxml import etree

    root = etree.fromstring(zipfile.ZipFile(ssp).read(f"resources/{case}.ssv"))
    ssv = {p.get("name"): float(p[0].get("value")) for p in root.iter("{*}Parameter")}
    assert root.get("name") == case
    assert ssv == {f"{comp}.{n}": v for comp, values in want.items() for n, v in values.items()}


@pytest.fixture(scope="module")
def runs(ssp):
    nominal = nominal_parameters()
    estimates = {"controller": parameter_error_set(nominal)}
    out = {}
    for h in (1e-3, 5e-4):
        out[("bench", "paper", h)] = ClosedLoop(step=h).run(8.0)
        out[("jacobi", "paper", h)] = ClosedLoop(step=h, jacobi=True).run(8.0)
        out[("ecos", "paper", h)] = run_ecos(ssp, "paper", h)
    out[("jacobi", "param_error", 1e-3)] = ClosedLoop(parameters=estimates, jacobi=True).run(8.0)
    out[("ecos", "param_error", 1e-3)] = run_ecos(ssp, "param_error", 1e-3)
    out[("libcosim", "paper", 1e-3)] = run_libcosim(ssp, "paper", 1e-3)
    out[("libcosim", "param_error", 1e-3)] = run_libcosim(ssp, "param_error", 1e-3)
    return out


@pytest.mark.parametrize("case", ["paper", "param_error"])
def test_ecos_is_the_bench_with_one_step_of_delay(runs, case):
    ecos, jacobi = runs[("ecos", case, 1e-3)], runs[("jacobi", case, 1e-3)]
    # The same loop with the plant holding the previous point's torques: agreement to rounding.
    assert gap(ecos, jacobi, E + PLANT) <= 1e-10
    assert gap(ecos, jacobi, TAU) <= 1e-9
    assert np.abs([ecos[x][-1] for x in E]).max() <= (1e-8 if case == "paper" else 1e-5)


def test_the_delay_explains_the_gap_to_the_bench_and_it_shrinks_with_the_step(runs):
    g = {
        h: (
            gap(runs[("ecos", "paper", h)], runs[("bench", "paper", h)], E),
            gap(runs[("ecos", "paper", h)], runs[("bench", "paper", h)], TAU),
        )
        for h in (1e-3, 5e-4)
    }
    # One step of delay at 1 ms: e within 1e-4 m and tau within 0.05 N m of the bench (measured
    # 5.5e-5 m and 0.020 N m), first order in h.
    assert g[1e-3][0] <= 1e-4 and g[1e-3][1] <= 0.05
    for k in (0, 1):
        assert 1.6 <= g[1e-3][k] / g[5e-4][k] <= 2.4, g


@pytest.mark.parametrize("case", ["paper", "param_error"])
def test_libcosim_and_ecos_agree(runs, case):
    lc, ec = runs[("libcosim", case, 1e-3)], runs[("ecos", case, 1e-3)]
    # The plant's outputs at t_k agree; libcosim's observer shows the direct-feedthrough
    # controller's outputs one point late (as of the inputs it stepped with).
    assert gap(lc, ec, PLANT) <= 1e-10
    assert gap(lc, ec, E + TAU, shift=1) <= 1e-9


# ---- spec §8: the car-like loop's package -------------------------------------------------------

CAR_SSP = DIST / "mobman_car_closed_loop.ssp"
CAR_E = [f"controller.e_{a}" for a in ("x_E", "y_E", "x_P", "y_P")]
CAR_PLANT = [
    f"plant.{n}" for n in ("x_E", "y_E", "x_F", "y_F", "phi", "gamma", "theta_1", "theta_2", "omega")
]


@pytest.fixture(scope="module")
def car_ssp():
    if not CAR_SSP.exists():
        pytest.fail(f"{CAR_SSP} is missing: run `make ssp`")
    return CAR_SSP


@pytest.mark.parametrize("case", SETS)
def test_car_package_binds_the_car_plan_start_and_estimates(car_ssp, case):
    from mobman.fmi.description import find_fmus
    from mobman.scenario.facts import paper_relative_errors

    assert validate(car_ssp) == []
    names = set(zipfile.ZipFile(car_ssp).namelist())
    assert {f"resources/mobman_{r}.fmu" for r in ("car_plant", "car_controller", "trajectory")} <= names
    desc = read_ssd(car_ssp, SSDS[case])
    got = {comp: {n: v for n, (_, v) in values.items()} for comp, values in desc["values"].items()}
    # The trajectory plans the car; the plant starts as the bench starts it (the fork along the
    # first motion); the controller gets the truth or spec §8's 3-5 % set.
    loop = ClosedLoop(platform="car")
    assert got["trajectory"] == {"platform": 2}
    assert got["plant"]["gamma_start"] == -np.pi
    paths = find_fmus(platform="car")
    truth = nominal_parameters(paths, "car")
    want = truth if case == "paper" else parameter_error_set(truth, paper_relative_errors(paths, "car"))
    assert got["controller"] == want
    assert set(got["plant"]) == {f"{n}_start" for n in loop.configuration}
    sinks = [(b, bn) for _, _, b, bn in desc["connections"]]
    assert len(sinks) == 17 + 15 + 4 and ("controller", "beta_d") in sinks


@pytest.fixture(scope="module")
def car_runs(car_ssp):
    from mobman.fmi.description import find_fmus
    from mobman.scenario.facts import paper_relative_errors

    paths = find_fmus(platform="car")
    truth = nominal_parameters(paths, "car")
    paths_estimates = parameter_error_set(truth, paper_relative_errors(paths, "car"))
    return {
        ("jacobi", "paper"): ClosedLoop(platform="car", jacobi=True).run(8.0),
        ("jacobi", "param_error"): ClosedLoop(
            platform="car", jacobi=True, parameters={"controller": paths_estimates}
        ).run(8.0),
        ("ecos", "paper"): run_ecos(car_ssp, "paper", 1e-3),
        ("ecos", "param_error"): run_ecos(car_ssp, "param_error", 1e-3),
        ("libcosim", "paper"): run_libcosim(car_ssp, "paper", 1e-3),
    }


@pytest.mark.parametrize("case", ["paper", "param_error"])
def test_ecos_runs_the_car_package_as_the_bench_with_one_step_of_delay(car_runs, case):
    ecos, jacobi = car_runs[("ecos", case)], car_runs[("jacobi", case)]
    assert gap(ecos, jacobi, CAR_E + CAR_PLANT) <= 1e-10
    assert np.abs([ecos[x][-1] for x in CAR_E]).max() <= (1e-8 if case == "paper" else 1e-5)


def test_libcosim_runs_the_car_package_as_ecos(car_runs):
    lc, ec = car_runs[("libcosim", "paper")], car_runs[("ecos", "paper")]
    assert gap(lc, ec, CAR_PLANT) <= 1e-10
    assert gap(lc, ec, CAR_E, shift=1) <= 1e-9
