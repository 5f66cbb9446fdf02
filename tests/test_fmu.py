"""The test-bench's one FMI status choke point (issue 21): every call of ``FmuInstance``, raw
or through fmpy, comes down to :func:`mobman.fmi.instance.result`."""

import pytest

from conftest import DIST, DIST3
from mobman.fmi.instance import FmuError, FmuInstance, result


def test_ok_and_warning_pass_and_the_rest_raise_with_what_was_logged():
    logged = []
    assert result(0, "plant", "fmi2DoStep", 1.0, lambda: logged) == 0
    assert result(1, "plant", "fmi2DoStep", 1.0, lambda: logged) == 1
    for status, label in ((2, "Discard"), (3, "Error"), (4, "Fatal"), (9, "status 9")):
        with pytest.raises(FmuError, match=rf"plant: fmi2DoStep at t = 1 s returned {label}: why") as err:
            result(status, "plant", "fmi2DoStep", 1.0, lambda: ["why"])
        assert err.value.status == status and err.value.messages == ["why"]


@pytest.mark.parametrize("dist", [DIST, DIST3], ids=["fmi2", "fmi3"])
def test_a_refusal_through_fmpy_and_through_a_bound_call_is_an_fmu_error(dist):
    fmu = FmuInstance(dist / "mobman_plant.fmu", "plant")
    try:
        fmu.enter_initialization(0.0, 8.0)
        fmu.set_parameters({"m_0": -1.0})
        with pytest.raises(FmuError, match=r"ExitInitializationMode.*m_0") as err:
            fmu.exit_initialization(0.0)
        assert err.value.status == 3
        # After an error the instance cannot go on (issue 24): a further call is refused, naming
        # the earlier error, until a reset.
        with pytest.raises(FmuError, match=r"an earlier call failed \(.*ExitInitializationMode.*m_0"):
            fmu.set_parameters({"m_0": 50.0})
        fmu.reset()
        fmu.enter_initialization(0.0, 8.0)
        fmu.set_parameters({"m_0": 50.0})
        fmu.exit_initialization(0.0)
        state = fmu.get_state()
        with pytest.raises(FmuError, match=rf"{fmu.symbols['step']} at t = 0 s returned Error") as err:
            fmu.step(0.0, -1.0)  # a bound C call, not fmpy's wrapper
        fmu.set_state(state)
        fmu.free_state(state)
        fmu.step(0.0, 1e-3)
    finally:
        fmu.free()


def test_a_description_is_read_once_until_its_file_changes(tmp_path):
    # A command asks for each description a dozen times; a rebuilt file is read again.
    import os
    import shutil

    from mobman.fmi.description import read_description

    copy = tmp_path / "mobman_plant.fmu"
    shutil.copy(DIST / "mobman_plant.fmu", copy)
    first = read_description(copy)
    assert read_description(copy) is first
    stat = copy.stat()
    os.utime(copy, ns=(stat.st_atime_ns, stat.st_mtime_ns + 1_000_000_000))
    again = read_description(copy)
    assert again is not first and again.guid == first.guid
    shutil.copy(DIST / "mobman_controller.fmu", copy)
    assert read_description(copy).modelName != first.modelName
