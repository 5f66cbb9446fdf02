"""Issue 10: the win64 binaries in every .fmu: what they import and export, that they are lean,
and that a Windows program runs them under Wine (the conformance checks, a panic caught at the
C boundary, FMU states, and the closed loop, bit for bit the linux64 run).

The Windows side is ``fmu-platform.exe`` (``fmu/testkit/src/bin/fmu-platform.rs``), built with
the guard probe's DLL and the stand-in ``bcryptprimitives.dll`` by ``make wine-tools``.
"""

import os
import re
import shutil
import subprocess
import zipfile

import pytest

import platforms
from conftest import DIST, FMU_IDS, ROOT

# Whole runs, studies or other engines: `make test-quick` leaves these out.
pytestmark = pytest.mark.slow

WIN = ROOT / "target" / "x86_64-pc-windows-gnu" / "release"
STAND_IN = ROOT / "target" / "wine" / "bcryptprimitives.dll"
#: The DLLs every Windows 10 and later ships (the API set is a name of kernel32's).
WINDOWS_DLLS = {
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "userenv.dll",
    "ws2_32.dll",
    "advapi32.dll",
    "bcryptprimitives.dll",
    "api-ms-win-core-synch-l1-2-0.dll",
}


def _tool(name):
    return platforms.tool(name, "windows-toolchain")


@pytest.fixture(scope="module")
def binaries(tmp_path_factory):
    """``{id: (so path, dll path)}`` unpacked from the built .fmu files."""
    folders = platforms.unpacked(tmp_path_factory, DIST)
    return {
        i: (d / "binaries/linux64" / f"{i}.so", d / "binaries/win64" / f"{i}.dll") for i, d in folders.items()
    }


def _pe(dll):
    text = subprocess.run(
        [_tool("x86_64-w64-mingw32-objdump"), "-p", str(dll)], capture_output=True, text=True, check=True
    ).stdout
    imports = {m.lower() for m in re.findall(r"DLL Name: (\S+)", text)}
    table = text.split("[Ordinal/Name Pointer] Table", 1)[-1].split("\n\n", 1)[0]
    exports = set(re.findall(r"\[\s*\d+\]\s+(\w+)", table))
    return imports, exports, text


@pytest.mark.parametrize("fmu_id", FMU_IDS)
def test_the_dll_needs_only_what_windows_ships_and_exports_exactly_fmi(binaries, fmu_id):
    so, dll = binaries[fmu_id]
    imports, exports, _ = _pe(dll)
    assert imports <= WINDOWS_DLLS, imports - WINDOWS_DLLS
    assert not any(i.startswith(("libgcc", "libwinpthread", "libstdc++")) for i in imports)
    assert len(platforms.FMI3) == 75
    assert exports == platforms.FMI2 | platforms.FMI3, exports ^ (platforms.FMI2 | platforms.FMI3)
    dynsym = subprocess.run(
        ["objdump", "-T", str(so)], capture_output=True, text=True, check=True
    ).stdout.split()
    assert {s for s in dynsym if s.startswith(("fmi2", "fmi3"))} == platforms.FMI2 | platforms.FMI3
    # The FMI 3.0 edition ships the same two libraries, in its folder names.
    with zipfile.ZipFile(DIST / "fmi3" / f"{fmu_id}.fmu") as z:
        for inside, lib in (
            (f"binaries/x86_64-windows/{fmu_id}.dll", dll),
            (f"binaries/x86_64-linux/{fmu_id}.so", so),
        ):
            assert z.read(inside) == lib.read_bytes(), inside


@pytest.mark.parametrize("fmu_id", FMU_IDS)
def test_shipped_binaries_are_lean(binaries, fmu_id):
    so, dll = binaries[fmu_id]
    assert (DIST / f"{fmu_id}.fmu").stat().st_size <= 2_000_000
    for lib in (so, dll):
        sections = subprocess.run(
            [_tool("x86_64-w64-mingw32-objdump") if lib == dll else "objdump", "-h", str(lib)],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        assert ".debug_" not in sections, f"{lib.name} carries debug info"


def _windows_path(path):
    """The path as a Windows program under Wine sees it (Wine maps the Unix root to Z:)."""
    return "Z:" + str(path).replace("/", "\\")


@pytest.fixture(scope="module")
def wine_run(tmp_path_factory):
    """Runs ``fmu-platform.exe`` under Wine on the unpacked .fmu files; the process and the
    directory of its closed-loop CSVs."""
    # Debian's wine64 puts its loader in /usr/lib/wine (the `wine` wrapper is only recommended).
    wine = shutil.which("wine64") or next(
        (p for p in ("/usr/lib/wine/wine64",) if os.access(p, os.X_OK)), None
    )
    if wine is None:
        pytest.fail("wine64 is missing: `make wine-tools` installs it")
    exe, probe = WIN / "fmu-platform.exe", WIN / "mobman_guard_probe.dll"
    for f in (exe, probe, STAND_IN):
        if not f.exists():
            pytest.fail(f"{f} is missing: run `make wine-tools`")
    root = tmp_path_factory.mktemp("wine") / "mobman wine"
    fmus, fmus3 = platforms.unpack(root)
    bin_dir, out = root / "bin", root / "out"
    shutil.copy(probe, fmus)
    bin_dir.mkdir()
    out.mkdir()
    # The stand-in goes beside the importer, where the loader looks first; never in a .fmu.
    for f in (exe, STAND_IN):
        shutil.copy(f, bin_dir)
    env = dict(os.environ, WINEDEBUG="-all", WINEPREFIX=str(root.parent / "prefix"), RUST_BACKTRACE="0")
    command = [wine, str(bin_dir / "fmu-platform.exe"), *map(_windows_path, (fmus, fmus3, out))]
    return platforms.run_platform(command, env=env), out


def test_the_windows_binaries_pass_the_conformance_checks_under_wine(wine_run):
    platforms.check_report(wine_run[0])


def test_the_windows_closed_loop_is_the_linux_one_bit_for_bit(wine_run):
    platforms.assert_the_linux_closed_loop(*wine_run)
