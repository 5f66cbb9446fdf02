"""The paper's closed loop in libcosim, from the SSP package `make ssp` writes, unpacked: the
default system (the paper's case) and the variant with the 3-5 % estimates, 8 s at 1 ms each,
then the controller's error in x_E at the end (metres)."""

import tempfile
import zipfile
from pathlib import Path

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

log_output_level(CosimLogLevel.WARNING)
folder = Path(tempfile.mkdtemp(prefix="closed_loop_"))
zipfile.ZipFile("dist/mobman_closed_loop.ssp").extractall(folder)

for system in (folder, folder / "param_error.ssd"):  # the default system, then the variant
    ex = CosimExecution.from_ssp_file(str(system), step_size=1_000_000)  # 1 ms in ns
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    ex.simulate_until(8_000_000_000)  # 8 s in ns
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(index["controller"])}
    (e_x_E,) = observer.last_real_values(index["controller"], [refs["e_x_E"]])
    print(system.name, "e_x_E(8 s) =", e_x_E)
    assert abs(e_x_E) < 1e-5, e_x_E
