"""What the platform tests share (tests/test_windows.py for win64 under Wine, tests/test_arm.py
for aarch64-linux under qemu): the FMI functions every library exports, the run of
``fmu-platform`` on the unpacked FMUs, and the comparison of its closed loops with the x86-64
Linux run."""

import shutil
import subprocess
import zipfile

import numpy as np
import pytest

from conftest import DIST, FMU_IDS
from mobman import ClosedLoop

#: Every function of the FMI 2.0 API, both interface types (FMI 2.0 sections 2.1, 3.2, 4.2):
#: each FMU exports them all (Model Exchange ones refuse unless the model opts in).
FMI2 = {
    f"fmi2{f}"
    for group in (
        # common to both interface types (section 2.1)
        "GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment "
        "EnterInitializationMode ExitInitializationMode Terminate Reset GetReal GetInteger "
        "GetBoolean GetString SetReal SetInteger SetBoolean SetString GetFMUstate SetFMUstate "
        "FreeFMUstate SerializedFMUstateSize SerializeFMUstate DeSerializeFMUstate "
        "GetDirectionalDerivative",
        # Co-Simulation (section 4.2)
        "SetRealInputDerivatives GetRealOutputDerivatives DoStep CancelStep GetStatus "
        "GetRealStatus GetIntegerStatus GetBooleanStatus GetStringStatus",
        # Model Exchange (section 3.2)
        "EnterEventMode NewDiscreteStates EnterContinuousTimeMode CompletedIntegratorStep SetTime "
        "SetContinuousStates GetDerivatives GetEventIndicators GetContinuousStates "
        "GetNominalsOfContinuousStates",
    )
    for f in group.split()
}
#: Every function of the FMI 3.0 API (FMI 3.0 sections 2.3, 3.2, 4.2, 5.2): common, Model
#: Exchange, Co-Simulation, Scheduled Execution. The same library serves both editions.
_TYPES3 = ["Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64"]
FMI3 = {
    f"fmi3{f}"
    for f in [
        "GetVersion",
        "SetDebugLogging",
        "InstantiateModelExchange",
        "InstantiateCoSimulation",
        "InstantiateScheduledExecution",
        "FreeInstance",
        "EnterInitializationMode",
        "ExitInitializationMode",
        "EnterEventMode",
        "Terminate",
        "Reset",
        *[f"{d}{t}" for d in ("Get", "Set") for t in [*_TYPES3, "Boolean", "String", "Binary", "Clock"]],
        "GetNumberOfVariableDependencies",
        "GetVariableDependencies",
        "GetFMUState",
        "SetFMUState",
        "FreeFMUState",
        "SerializedFMUStateSize",
        "SerializeFMUState",
        "DeserializeFMUState",
        "GetDirectionalDerivative",
        "GetAdjointDerivative",
        "EnterConfigurationMode",
        "ExitConfigurationMode",
        "GetIntervalDecimal",
        "GetIntervalFraction",
        "GetShiftDecimal",
        "GetShiftFraction",
        "SetIntervalDecimal",
        "SetIntervalFraction",
        "SetShiftDecimal",
        "SetShiftFraction",
        "EvaluateDiscreteStates",
        "UpdateDiscreteStates",
        "EnterContinuousTimeMode",
        "CompletedIntegratorStep",
        "SetTime",
        "SetContinuousStates",
        "GetContinuousStateDerivatives",
        "GetEventIndicators",
        "GetContinuousStates",
        "GetNominalsOfContinuousStates",
        "GetNumberOfEventIndicators",
        "GetNumberOfContinuousStates",
        "EnterStepMode",
        "GetOutputDerivatives",
        "DoStep",
        "ActivateModelPartition",
    ]
}


def tool(name, installer):
    """The path of program ``name``; the test fails, naming the make target that installs it
    (``installer``), when it is missing."""
    path = shutil.which(name)
    if path is None:
        pytest.fail(f"{name} is missing: `make {installer}` installs it")
    return path


def unpacked(tmp_path_factory, directory):
    """``{id: folder}`` of each .fmu of ``directory`` unpacked in a folder of its own."""
    out = {}
    for fmu_id in FMU_IDS:
        out[fmu_id] = tmp_path_factory.mktemp(fmu_id)
        with zipfile.ZipFile(directory / f"{fmu_id}.fmu") as z:
            z.extractall(out[fmu_id])
    return out


def unpack(root, arm_library=False):
    """Every .fmu of both editions unpacked as ``root/fmus 2/<id>`` and ``root/fmus 3/<id>``
    (paths with a space, as users have). With ``arm_library`` the 2.0 directories get the 3.0
    edition's aarch64-linux library, which serves the 2.0 functions too: FMI 2.0 names no ARM
    platform, so no 2.0 .fmu carries one."""
    fmus2, fmus3 = root / "fmus 2", root / "fmus 3"
    for fmu_id in FMU_IDS:
        with zipfile.ZipFile(DIST / f"{fmu_id}.fmu") as z:
            z.extractall(fmus2 / fmu_id)
        with zipfile.ZipFile(DIST / "fmi3" / f"{fmu_id}.fmu") as z:
            z.extractall(fmus3 / fmu_id)
            if arm_library:
                inside = f"binaries/aarch64-linux/{fmu_id}.so"
                target = fmus2 / fmu_id / inside
                target.parent.mkdir(parents=True)
                target.write_bytes(z.read(inside))
    return fmus2, fmus3


def run_platform(command, env):
    """Runs ``fmu-platform`` (``command`` with its arguments) in ``env``; the finished process."""
    return subprocess.run(command, check=False, env=env, capture_output=True, text=True, timeout=1800)


def check_report(proc):
    """The checks ``fmu-platform`` prints for every FMU (with the smoke test its FMI-LS-REF
    manifest lists, in both editions), the guard probe and both loops."""
    assert proc.returncode == 0, proc.stdout + proc.stderr[-3000:]
    for fmu_id in FMU_IDS:
        assert f"{fmu_id}: conformance ok (FMI 2.0 and 3.0" in proc.stdout, proc.stdout
    for fmu_id in ("mobman_plant", "mobman_car_plant"):
        assert f"{fmu_id}: conformance ok (FMI 2.0 and 3.0, Model Exchange" in proc.stdout, proc.stdout
    for fmu_id in FMU_IDS:  # issue 36: the smoke test each .fmu carries, both editions
        for edition in ("2.0", "3.0"):
            assert f"{fmu_id}: smoke test passed (FMI {edition})" in proc.stdout, proc.stdout
    assert "a panic in the model became fmi2Fatal with a message: ok" in proc.stdout
    assert proc.stdout.count("closed loop: 8001 points") == 2, proc.stdout


def assert_the_linux_closed_loop(proc, out):
    """The importer ``proc`` succeeded, and ``out/closed_loop_fmi2.csv`` and
    ``closed_loop_fmi3.csv`` (another platform's run) hold
    e(t) and tau(t) of the x86-64 Linux FMUs in fmpy, bit for bit: the model computes its
    transcendental functions itself, so every platform gets the same bits."""
    assert proc.returncode == 0, proc.stderr[-3000:]
    linux = ClosedLoop().run(8.0)
    for edition in (2, 3):
        other = np.genfromtxt(out / f"closed_loop_fmi{edition}.csv", delimiter=",", names=True)
        assert len(other) == len(linux.time) == 8001
        for k, name in enumerate(("e_x_E", "e_y_E", "e_x_F", "e_y_F")):
            assert np.array_equal(other[name], linux.errors()[:, k]), (edition, name)
        for k, name in enumerate(("tau_l", "tau_r", "tau_1", "tau_2")):
            assert np.array_equal(other[name], linux.torques()[:, k]), (edition, name)
