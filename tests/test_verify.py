"""Issue 36: the evidence each .fmu carries (FMI-LS-REF) and `mobman verify`.

The manifest's structure is checked by code of our own against the layered standard's rules (the
schema's fixed attributes, its roles, relative sources inside the archive); the parameter sets
against the model descriptions and the model crate's error set; every experiment of every
shipped FMU is run again and held to its shipped result (a result that no longer matches a
fresh run of the FMU fails here); and copies changed where it matters (a start value, a
reference value, a constant of the binary, the manifest itself) fail or are refused, naming
what.
"""

import json
import re
import struct
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import pytest

from conftest import DIST, EDITIONS, FMU_IDS, ROOT, mobman
from mobman.evidence.experiment import TYPE, parse_experiment, read_csv, read_ssv
from mobman.evidence.manifest import FOLDER, LS_DESCRIPTION, LS_NAMESPACE, MANIFEST, ROLE, read_manifest
from mobman.evidence.verify import verify

ALL_FMUS = [EDITIONS[e] / f"{i}.fmu" for e in EDITIONS for i in FMU_IDS]
CONTROLLERS = {"mobman_controller": "parameter_error", "mobman_car_controller": "car"}


def mobman_verify(*args):
    return mobman("verify", *args)


def rewrite(source, target, change):
    """A copy of ``source`` with ``change(name, data) -> data or None`` (None drops the file)."""
    with zipfile.ZipFile(source) as src, zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as out:
        for info in src.infolist():
            data = change(info.filename, src.read(info))
            if data is not None:
                out.writestr(info.filename, data)
    return target


def replacing(member, old, new, count=1):
    def change(name, data):
        if name != member:
            return data
        assert data.count(old) >= 1, (member, old)
        return data.replace(old, new, count)

    return change


@pytest.mark.parametrize("path", ALL_FMUS, ids=lambda p: f"{p.stem}-{p.parent.name}")
def test_the_manifest_follows_the_layered_standard(path):
    """The root's three attributes (name and description as the schema fixes them), every
    entry a role of the standard and a relative source of a file in the archive, the files in
    ``extra/org.fmi-standard.fmi-ls-ref`` or ``documentation/``; our reader finds nothing
    to warn about."""
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        root = ElementTree.fromstring(z.read(MANIFEST))
        manifest = read_manifest(z)
    assert root.tag == "fmiReferences"
    attributes = {k.removeprefix(f"{{{LS_NAMESPACE}}}"): v for k, v in root.attrib.items()}
    assert attributes == {
        "fmi-ls-name": "org.fmi-standard.fmi-ls-ref",
        "fmi-ls-version": "1.0.0-beta.1",
        "fmi-ls-description": LS_DESCRIPTION,
    }
    assert manifest.warnings == []
    related = list(root)
    assert len(related) == len(manifest.related)
    for element in related:
        assert element.tag == "Related" and set(element.attrib) <= {"type", "source", "role", "description"}
        assert ROLE.match(element.get("role")) and element.get("description")
    for r in manifest.related:
        assert r.member in names, r.source
        assert r.member.startswith(f"{FOLDER}/") or r.member.startswith("documentation/"), r.member
    roles = sorted({r.role for r in manifest.related})
    assert roles == sorted(
        {"parameter", "experiment/smoke-test", "experiment/validation", "result", "specification", "document"}
        | ({"testcase"} if path.stem != "mobman_trajectory" else set())
    )
    assert "documentation/fmi-ls-ref.txt" in names
    # Every file of the folder is listed: nothing ships that the manifest does not describe.
    listed = {r.member for r in manifest.related if r.member.startswith(FOLDER)} | {MANIFEST}
    assert {n for n in names if n.startswith(FOLDER)} == listed


@pytest.mark.parametrize("path", ALL_FMUS, ids=lambda p: f"{p.stem}-{p.parent.name}")
def test_the_parameter_sets_are_the_tables_and_the_papers_estimates(path):
    """nominal.ssv is every parameter at its start value in modelDescription.xml; a controller's
    estimates.ssv is each nominal value times 1 + the model crate's relative error
    (mobman_scenario.json)."""
    from fmpy import read_model_description

    md = read_model_description(str(path))
    starts = {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter"}
    with zipfile.ZipFile(path) as z:
        nominal = read_ssv(z.read(f"{FOLDER}/nominal.ssv"), "nominal.ssv")
        estimates = (
            read_ssv(z.read(f"{FOLDER}/estimates.ssv"), "")
            if f"{FOLDER}/estimates.ssv" in z.namelist()
            else None
        )
    assert {k: float(v) for k, v in nominal.items()} == starts
    if path.stem not in CONTROLLERS:
        assert estimates is None
        return
    scenario = json.loads((path.parent / "mobman_scenario.json").read_text())
    errors = (
        scenario["car"]["parameter_error"]
        if path.stem == "mobman_car_controller"
        else scenario["parameter_error"]
    )
    assert set(errors) <= set(nominal)
    assert estimates == {n: v * (1.0 + errors.get(n, 0.0)) for n, v in nominal.items()}
    assert sum(estimates[n] != nominal[n] for n in nominal) == len(errors)


@pytest.mark.parametrize("path", ALL_FMUS, ids=lambda p: f"{p.stem}-{p.parent.name}")
def test_the_experiments_are_what_the_fmu_offers(path):
    """A smoke test and a validation in Co-Simulation; in Model Exchange too for the plants;
    their inputs are the FMU's inputs, their results its outputs at every output interval."""
    from fmpy import read_model_description

    md = read_model_description(str(path))
    inputs = {v.name for v in md.modelVariables if v.causality == "input"}
    outputs = {v.name for v in md.modelVariables if v.causality == "output"}
    with zipfile.ZipFile(path) as z:
        manifest = read_manifest(z)
        experiments = {
            r.role + "," + (e := parse_experiment(json.loads(z.read(r.member)), r.member)).interface: e
            for r in manifest.with_role("experiment")
        }
        assert {r.type for r in manifest.with_role("experiment")} == {TYPE}
        interfaces = ["CoSimulation"] + (["ModelExchange"] if md.modelExchange else [])
        assert sorted(experiments) == sorted(
            f"experiment/{p},{i}" for p in ("smoke-test", "validation") for i in interfaces
        )
        for e in experiments.values():
            result = read_csv(z.read(e.result), e.result)
            assert set(result.dtype.names[1:]) == outputs
            assert len(result) == round((e.stop - e.start) / e.output_interval) + 1
            if inputs:
                table = read_csv(z.read(e.inputs), e.inputs)
                assert set(table.dtype.names[1:]) == inputs and table["time"][-1] >= e.stop
            else:
                assert e.inputs is None


@pytest.mark.slow
def test_verify_passes_every_shipped_fmu_of_both_editions(tmp_path):
    """`mobman verify dist/*.fmu dist/fmi3/*.fmu`: every experiment run again through fmpy
    matches the result the FMU ships (the test that fails when a shipped result no longer
    matches a fresh run), one line each, exit 0, and the JUnit file says the same."""
    junit = tmp_path / "verify.xml"
    done = mobman_verify(*ALL_FMUS, "--junit", junit)
    assert done.returncode == 0, done.stdout + done.stderr
    lines = [line for line in done.stdout.splitlines() if line.startswith(("passed", "failed"))]
    # Per FMU: the parameter sets, the experiments and the default experiment's result.
    expected = 0
    for path in ALL_FMUS:
        with zipfile.ZipFile(path) as z:
            expected += (
                len([r for r in read_manifest(z).related if r.main_role in ("parameter", "experiment")]) + 1
            )
    assert len(lines) == expected and all(line.startswith("passed") for line in lines)
    assert not [line for line in done.stdout.splitlines() if line.startswith("warning")]
    root = ElementTree.parse(junit).getroot()
    assert root.get("tests") == str(expected) and root.get("failures") == "0"


def test_a_changed_start_value_fails_the_default_experiment(tmp_path):
    """The plant's x_F_start moved by 1 mm in its model description: its own default experiment
    (start values, no parameter set) no longer gives the shipped result, named with the signal;
    the experiments that apply nominal.ssv still pass."""
    source = DIST / "mobman_plant.fmu"
    with zipfile.ZipFile(source) as z:
        xml = z.read("modelDescription.xml").decode()
    start = re.search(r'name="x_F_start".*?start="([^"]+)"', xml, re.S).group(1)
    moved = repr(float(start) + 1e-3)
    copy = rewrite(
        source,
        tmp_path / "mobman_plant.fmu",
        lambda n, d: (
            d.decode().replace(f'start="{start}"', f'start="{moved}"', 1).encode()
            if n == "modelDescription.xml"
            else d
        ),
    )
    done = verify([copy])
    assert done.code == 1
    failed = [o for o in done.outcomes if not o.passed]
    assert [o.name for o in failed] == ["../../documentation/mobman_plant_ref.csv"]
    assert "x_F" in failed[0].detail or "x_E" in failed[0].detail


@pytest.mark.parametrize("edition", [2, 3])
def test_a_changed_reference_value_fails_naming_the_experiment_and_signal(tmp_path, edition):
    """One value of the plant's shipped validation result changed in its 7th digit."""
    source = EDITIONS[edition] / "mobman_plant.fmu"
    member = f"{FOLDER}/validation_ref.csv"
    with zipfile.ZipFile(source) as z:
        rows = z.read(member).decode().splitlines()
    header, row = rows[0].split(","), rows[201].split(",")
    column = header.index("theta_1")
    row[column] = repr(float(row[column]) * (1 + 1e-5))
    rows[200] = ",".join(row)
    copy = rewrite(
        source, tmp_path / source.name, lambda n, d: "\n".join(rows).encode() + b"\n" if n == member else d
    )
    done = mobman_verify(copy)
    assert done.returncode == 1, done.stdout
    failed = [line for line in done.stdout.splitlines() if line.startswith("failed")]
    assert len(failed) == 1 and "validation.json" in failed[0] and "theta_1 at t = 4 s" in failed[0], failed


def test_a_binary_with_one_wrong_constant_fails_in_co_simulation(tmp_path):
    """The plant's library with one weight of its integrator's tableau (b_1 = b_7 = 11/120)
    off by 1e-4 relative: every Co-Simulation experiment fails; Model Exchange (the model's derivatives,
    integrated by the importer) still passes: the experiments tell which part changed."""
    source = DIST / "mobman_plant.fmu"
    good, bad = struct.pack("<d", 11.0 / 120.0), struct.pack("<d", 11.0 / 120.0 * (1 + 1e-4))
    copy = rewrite(source, tmp_path / source.name, replacing("binaries/linux64/mobman_plant.so", good, bad))
    done = verify([copy])
    assert done.code == 1
    failed = {o.name for o in done.outcomes if not o.passed}
    assert failed == {"smoke-test.json", "validation.json"}, [o.line() for o in done.outcomes]
    assert all("CoSimulation" in o.kind for o in done.outcomes if not o.passed)


def _reference_shaped(tmp_path, change_value=False):
    """Our trajectory FMU with a manifest shaped like the Modelica Reference FMUs': one
    `result`, the default experiment's output, and no fmi-ls-description."""
    source = DIST / "mobman_trajectory.fmu"
    manifest = (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<fmiReferences xmlns:fmi-ls="http://fmi-standard.org/fmi-ls-manifest" '
        'fmi-ls:fmi-ls-name="org.fmi-standard.fmi-ls-ref" fmi-ls:fmi-ls-version="1.0.0-beta.1">\n'
        '  <Related type="text/csv" source="mobman_trajectory_out.csv" role="result"/>\n'
        "</fmiReferences>\n"
    )
    with zipfile.ZipFile(source) as z:
        out_csv = z.read("documentation/mobman_trajectory_ref.csv").decode()
    if change_value:
        rows = out_csv.splitlines()
        row = rows[301].split(",")
        row[1] = repr(float(row[1]) + 1e-3)
        rows[301] = ",".join(row)
        out_csv = "\n".join(rows) + "\n"

    def change(name, data):
        if name.startswith(FOLDER):
            return manifest.encode() if name == MANIFEST else None
        return data

    copy = rewrite(source, tmp_path / source.name, change)
    with zipfile.ZipFile(copy, "a") as z:
        z.writestr(f"{FOLDER}/mobman_trajectory_out.csv", out_csv)
    return copy


def test_a_reference_fmu_shaped_manifest_runs_the_default_experiment(tmp_path):
    """A single `result`: the default experiment, at the result's own output interval; the
    missing description is a warning line, and what can be verified still is."""
    done = mobman_verify(_reference_shaped(tmp_path))
    assert done.returncode == 0, done.stdout + done.stderr
    lines = done.stdout.splitlines()
    assert any(line.startswith("warning") and "fmi-ls-description" in line for line in lines)
    assert [line.split()[0] for line in lines if line.startswith(("passed", "failed"))] == ["passed"]
    assert "the default experiment, CoSimulation" in done.stdout


def test_a_reference_fmu_shaped_manifest_with_a_changed_value_fails(tmp_path):
    copy = _reference_shaped(tmp_path, change_value=True)
    done = mobman_verify(copy)
    assert done.returncode == 1, done.stdout
    assert "failed" in done.stdout and "x_E_d at t = 3 s" in done.stdout


def test_an_fmu_without_the_extra_folder_gets_exit_3(tmp_path):
    copy = rewrite(
        DIST / "mobman_controller.fmu", tmp_path / "x.fmu", lambda n, d: None if n.startswith("extra/") else d
    )
    done = mobman_verify(copy)
    assert done.returncode == 3
    assert done.stderr.strip() == f"mobman verify: x.fmu: no FMI-LS-REF manifest ({MANIFEST})"


MANIFEST_FAULTS = {
    "not XML": (b"<fmiReferences", b"<fmiReferences <<", 2, "is not readable XML"),
    "outside the archive": (
        b'source="nominal.ssv"',
        b'source="../../../nominal.ssv"',
        0,
        "points outside the archive",
    ),
    "absolute URI": (
        b'source="nominal.ssv"',
        b'source="https://example.com/nominal.ssv"',
        0,
        "is not a relative URI",
    ),
    "unknown role": (b'role="specification"', b'role="blueprint"', 0, "unknown role 'blueprint'"),
    "listed, missing": (
        b'source="nominal.ssv"',
        b'source="gone.ssv"',
        0,
        "gone.ssv is listed but not in the archive",
    ),
    "fixed name changed": (
        b'fmi-ls-name="org.fmi-standard.fmi-ls-ref"',
        b'fmi-ls-name="org.example"',
        0,
        "the schema fixes",
    ),
}


@pytest.mark.parametrize("fault", MANIFEST_FAULTS)
def test_a_broken_manifest_is_answered_in_one_line(tmp_path, fault):
    """Corrupt XML: exit 2 and one line; a source outside the archive, an absolute URI, an
    unknown role, a listed file that is missing, a changed fixed value: one warning line each,
    and the rest verified (the trajectory: no inputs, quick)."""
    old, new, code, says = MANIFEST_FAULTS[fault]
    copy = rewrite(DIST / "mobman_trajectory.fmu", tmp_path / "t.fmu", replacing(MANIFEST, old, new))
    done = mobman_verify(copy)
    assert done.returncode == code, done.stdout + done.stderr
    said = [line for line in (done.stdout + done.stderr).splitlines() if says in line]
    assert len(said) == 1, done.stdout + done.stderr
    if code == 0:
        assert said[0].startswith("warning  t.fmu: ")
        assert "passed" in done.stdout and "failed" not in done.stdout


def test_bad_input_gets_exit_2(tmp_path):
    not_zip = tmp_path / "not.fmu"
    not_zip.write_text("hello")
    for path, says in (
        (tmp_path / "none.fmu", "none.fmu: no such file"),
        (not_zip, "not a readable zip archive"),
    ):
        done = mobman_verify(path)
        assert done.returncode == 2 and says in done.stderr, done.stderr
    done = mobman_verify(DIST / "mobman_trajectory.fmu", "--tolerance", "-1")
    assert done.returncode == 2 and "must be > 0" in done.stderr


def test_the_tolerance_option_is_the_one_applied(tmp_path):
    """--tolerance replaces every experiment's own: far below the runs' last bits, the plant's
    validation fails where its own tolerance passes it."""
    done = verify([DIST / "mobman_plant.fmu"], tolerance=1e-300)
    verdicts = {o.name: o.passed for o in done.outcomes if o.kind != "parameter"}
    assert not verdicts["validation.json"] and done.code == 1


def test_the_guide_names_every_experiment():
    """documentation/fmi-ls-ref.txt names each experiment file, its result and the tolerance."""
    for path in (DIST / "mobman_plant.fmu", EDITIONS[3] / "mobman_car_controller.fmu"):
        with zipfile.ZipFile(path) as z:
            guide = z.read("documentation/fmi-ls-ref.txt").decode()
            experiments = [r for r in read_manifest(z).with_role("experiment")]
        for r in experiments:
            assert r.source in guide and r.source.replace(".json", "_ref.csv") in guide
        assert "1e-6" in guide and "mobman verify" in guide


def test_the_shipped_references_are_the_crates_files():
    """What each .fmu carries in its folder is byte for byte its crate's references/ (the
    packager copies them; `make references` writes them)."""
    for path in ALL_FMUS:
        folder = ROOT / "fmu" / path.stem.removeprefix("mobman_") / "references"
        with zipfile.ZipFile(path) as z:
            for name in z.namelist():
                if name.startswith(FOLDER) and name.endswith(".csv"):
                    assert z.read(name) == (folder / Path(name).name).read_bytes(), name


def test_the_documented_format_reads_a_written_experiment():
    """The experiment format's reader refuses what the format does not allow, one line each."""
    base = {
        "format": "mobman-experiment",
        "version": "1.0",
        "interfaceType": "CoSimulation",
        "stopTime": 1.0,
        "stepSize": 0.001,
        "result": "r.csv",
    }
    assert parse_experiment(base, f"{FOLDER}/e.json").result == f"{FOLDER}/r.csv"
    for change, says in (
        ({"version": "9"}, "version"),
        ({"interfaceType": "Scheduled"}, "interfaceType"),
        ({"stopTime": -1}, "is not after"),
        ({"stepSize": 0}, "must be > 0"),
        ({"inputs": "../../../x.csv"}, "outside the archive"),
        ({"solver": {"name": "RK45"}}, "solver"),
    ):
        with pytest.raises(ValueError, match=says):
            parse_experiment({**base, **change}, f"{FOLDER}/e.json")
    with pytest.raises(ValueError, match="time decreases"):
        read_csv(b"time,x\n1,2\n0,3\n", "x.csv")
