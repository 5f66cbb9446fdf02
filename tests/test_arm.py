"""Issue 24: the aarch64-linux binaries of the FMI 3.0 editions: that every 3.0 .fmu carries one
(and no 2.0 .fmu, since FMI 2.0 names no ARM platform), what it needs and exports, that it is
lean, and that an ARM program runs it under qemu: the testkit's conformance checks of both
editions' functions, a panic caught at the C boundary, and the closed loop bit for bit the
x86-64 Linux run.

The ARM side is ``fmu-platform`` (``fmu/testkit/src/bin/fmu-platform.rs``) built for
``aarch64-unknown-linux-gnu`` with the guard probe's library by ``make arm-tools``, run by
Debian's ``qemu-aarch64`` with Debian's ARM sysroot.
"""

import os
import shutil
import subprocess
import zipfile

import pytest

import platforms
from conftest import DIST, DIST3, FMU_IDS, ROOT

# Whole runs under an emulator: `make test-quick` leaves these out.
pytestmark = pytest.mark.slow

ARM = ROOT / "target" / "aarch64-unknown-linux-gnu" / "release"
SYSROOT = "/usr/aarch64-linux-gnu"
#: What an ARM Linux system with glibc has: the C library, its maths library, the unwinder.
LINUX_LIBS = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "ld-linux-aarch64.so.1"}
#: ELF's e_machine of AArch64.
EM_AARCH64 = 183


def _tool(name):
    return platforms.tool(name, "arm-toolchain")


@pytest.fixture(scope="module")
def libraries(tmp_path_factory):
    """``{id: path}`` of the aarch64-linux library unpacked from each FMI 3.0 .fmu."""
    folders = platforms.unpacked(tmp_path_factory, DIST3)
    return {i: d / "binaries" / "aarch64-linux" / f"{i}.so" for i, d in folders.items()}


@pytest.mark.parametrize("fmu_id", FMU_IDS)
def test_every_fmi3_edition_carries_an_arm_library_and_no_fmi2_one(libraries, fmu_id):
    lib = libraries[fmu_id]
    header = lib.read_bytes()[:20]
    assert header[:4] == b"\x7fELF" and header[4] == 2, "a 64-bit ELF file"
    assert int.from_bytes(header[18:20], "little") == EM_AARCH64
    with zipfile.ZipFile(DIST / f"{fmu_id}.fmu") as z:
        assert not [n for n in z.namelist() if "aarch64" in n]
    assert (DIST3 / f"{fmu_id}.fmu").stat().st_size <= 3_000_000


@pytest.mark.parametrize("fmu_id", FMU_IDS)
def test_the_arm_library_needs_only_glibc_exports_exactly_fmi_and_is_stripped(libraries, fmu_id):
    objdump = _tool("aarch64-linux-gnu-objdump")
    lib = str(libraries[fmu_id])
    private = subprocess.run([objdump, "-p", lib], capture_output=True, text=True, check=True).stdout
    needed = {line.split()[1] for line in private.splitlines() if line.strip().startswith("NEEDED")}
    assert needed <= LINUX_LIBS, needed - LINUX_LIBS
    dynsym = subprocess.run([objdump, "-T", lib], capture_output=True, text=True, check=True).stdout.split()
    assert {s for s in dynsym if s.startswith(("fmi2", "fmi3"))} == platforms.FMI2 | platforms.FMI3
    sections = subprocess.run([objdump, "-h", lib], capture_output=True, text=True, check=True).stdout
    assert ".debug_" not in sections


@pytest.fixture(scope="module")
def qemu_run(tmp_path_factory):
    """Runs ``fmu-platform`` for ARM under qemu on the unpacked .fmu files; the process and the
    directory of its closed-loop CSVs."""
    qemu = _tool("qemu-aarch64")
    exe, probe = ARM / "fmu-platform", ARM / "libmobman_guard_probe.so"
    for f in (exe, probe):
        if not f.exists():
            pytest.fail(f"{f} is missing: run `make arm-tools`")
    if not os.path.isdir(SYSROOT):
        pytest.fail(f"{SYSROOT} is missing: `make arm-toolchain` installs Debian's ARM C library")
    root = tmp_path_factory.mktemp("arm") / "mobman arm"
    fmus, fmus3 = platforms.unpack(root, arm_library=True)
    shutil.copy(probe, fmus / "mobman_guard_probe.so")
    out = root / "out"
    out.mkdir()
    # Emulation is 20-50 times slower than the host: the watchdog's per-call limit scales with it
    # (a call must return; how fast is not the question here).
    env = dict(os.environ, RUST_BACKTRACE="0", MOBMAN_WATCHDOG_SCALE="10")
    return platforms.run_platform([qemu, "-L", SYSROOT, str(exe), str(fmus), str(fmus3), str(out)], env), out


def test_the_arm_binaries_pass_the_conformance_checks_under_qemu(qemu_run):
    platforms.check_report(qemu_run[0])


def test_the_arm_closed_loop_is_the_linux_one_bit_for_bit(qemu_run):
    platforms.assert_the_linux_closed_loop(*qemu_run)
