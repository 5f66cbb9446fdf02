"""Whether an FMU's binary can load on this machine, checked before anything loads it.

An FMU built for another OS has no binary in this machine's folder; a file that is not a
shared library, or one built for another processor, makes the loader refuse it; but a shared
library cut short is mapped by the loader and only faults when a page past the end is touched
(SIGBUS: the process dies without a word). So the header of the library is read here and every
extent it declares (the program's segments, the section table) must lie inside the file.
ELF (Linux) and PE (Windows) are checked in full, Mach-O (macOS) by its magic number.
"""

import platform
import struct
import zipfile

from fmpy import platform as fmi2_platform
from fmpy import platform_tuple as fmi3_platform
from fmpy import sharedLibraryExtension

from mobman.fmi.description import read_description

#: The binaries' folder of this machine, per edition.
PLATFORM = {2: fmi2_platform, 3: fmi3_platform}

# ELF e_machine and PE Machine values of the processors FMUs are built for.
_ELF_MACHINES = {3: "x86", 40: "arm", 62: "x86_64", 183: "aarch64"}
_PE_MACHINES = {0x14C: "x86", 0x1C4: "arm", 0x8664: "x86_64", 0xAA64: "aarch64"}
_MACH_O = {b"\xcf\xfa\xed\xfe", b"\xce\xfa\xed\xfe", b"\xca\xfe\xba\xbe", b"\xfe\xed\xfa\xcf"}


def this_machine():
    """This machine's processor as the binaries' headers name it (``"x86_64"``, ``"aarch64"``)."""
    name = platform.machine().lower()
    return {"amd64": "x86_64", "x64": "x86_64", "arm64": "aarch64", "i686": "x86", "i386": "x86"}.get(
        name, name
    )


def member(fmi_version, model_identifier):
    """The path inside an ``.fmu`` of the binary this machine loads.

    Parameters
    ----------
    fmi_version : {2, 3}
    model_identifier : str

    Returns
    -------
    str
    """
    return f"binaries/{PLATFORM[fmi_version]}/{model_identifier}{sharedLibraryExtension}"


def platforms(names):
    """The platforms an ``.fmu`` has binaries for, from its members' ``names``.

    Parameters
    ----------
    names : iterable of str
        The archive's member names.

    Returns
    -------
    list of str
    """
    return sorted(
        {
            n.split("/")[1]
            for n in names
            if n.startswith("binaries/") and n.count("/") >= 2 and n.split("/")[2]
        }
    )


def check_binary(path, fmi_version, model_identifier):
    """That the ``.fmu`` at ``path`` has a binary for this machine and that it can be loaded.

    Parameters
    ----------
    path : path-like
        The ``.fmu``.
    fmi_version : {2, 3}
    model_identifier : str

    Raises
    ------
    ValueError
        One line naming the file, the binary and what is wrong with it.
    """
    wanted = member(fmi_version, model_identifier)
    try:
        with zipfile.ZipFile(path) as archive:
            names = archive.namelist()
            data = archive.read(wanted) if wanted in names else None
    except zipfile.BadZipFile as exc:
        raise ValueError(f"{path} is not a valid .fmu ({exc}); rebuild it with `make fmus`") from None
    if data is None:
        here = PLATFORM[fmi_version]
        has = platforms(names)
        what = f"binaries for {', '.join(has)} only" if has else "no binaries at all"
        raise ValueError(
            f"{path} has no binary for this machine ({wanted} is missing; it has {what}): "
            f"use an FMU built for {here} (`make fmus` builds linux64 and win64)"
        )
    why = library_fault(data, wanted)
    if why:
        raise ValueError(f"{path}: {wanted} {why}: rebuild the FMU with `make fmus`")


def check_loadable(paths):
    """Every ``.fmu`` of ``paths`` read and its binary checked (:func:`check_binary`), before a
    command loads any: the first fault is a one-line ``ValueError``.

    Parameters
    ----------
    paths : dict
        ``{role: path}``, as :func:`mobman.fmi.description.find_fmus` gives them.
    """
    for path in paths.values():
        md = read_description(path)
        version = 3 if md.fmiVersion.startswith("3") else 2
        # Co-Simulation and Model Exchange usually share one binary: each is checked once.
        kinds = (md.coSimulation, md.modelExchange)
        for model_identifier in {k.modelIdentifier for k in kinds if k is not None}:
            check_binary(path, version, model_identifier)


def library_fault(data, name, machine=None):
    """What keeps the shared library ``data`` from loading safely on ``machine``, or None.

    Parameters
    ----------
    data : bytes
        The library's bytes.
    name : str
        Its file name (its extension says the format: ``.so``, ``.dll``, ``.dylib``).
    machine : str, optional
        The processor it must be built for (default: :func:`this_machine`).

    Returns
    -------
    str or None
        E.g. ``"is cut short (1048576 bytes; its segments need 2097152)"``.
    """
    machine = machine or this_machine()
    if name.endswith(".dll"):
        return _pe_fault(data, machine)
    if name.endswith(".dylib"):
        return None if data[:4] in _MACH_O else "is not a Mach-O library (no Mach-O header)"
    return _elf_fault(data, machine)


def _cut_short(size, need):
    return f"is cut short ({size} bytes; its header declares {need})" if need > size else None


def _built_for(found, machine):
    return f"is built for {found}, this machine is {machine}" if found != machine else None


def _elf_fault(data, machine):
    if len(data) < 52 or data[:4] != b"\x7fELF" or data[4] not in (1, 2) or data[5] not in (1, 2):
        return "is not a shared library (no ELF header)"
    wide, order = data[4] == 2, "<" if data[5] == 1 else ">"
    if len(data) < (64 if wide else 52):
        return _cut_short(len(data), 64 if wide else 52)
    e_type, e_machine = struct.unpack_from(order + "HH", data, 16)
    if e_type != 3:
        return f"is not a shared library (ELF type {e_type}, not ET_DYN)"
    found = _built_for(_ELF_MACHINES.get(e_machine, f"ELF machine {e_machine}"), machine)
    if found:
        return found
    if wide:
        phoff, shoff = struct.unpack_from(order + "QQ", data, 32)
        phentsize, phnum, shentsize, shnum = struct.unpack_from(order + "HHHH", data, 54)
        segment = order + "I4xQ16xQ"  # p_type, p_offset, p_filesz
    else:
        phoff, shoff = struct.unpack_from(order + "II", data, 28)
        phentsize, phnum, shentsize, shnum = struct.unpack_from(order + "HHHH", data, 42)
        segment = order + "II8xI"
    need = max(phoff + phentsize * phnum, shoff + shentsize * shnum)
    if need > len(data):
        return _cut_short(len(data), need)
    for i in range(phnum):
        p_type, p_offset, p_filesz = struct.unpack_from(segment, data, phoff + i * phentsize)
        if p_type == 1:  # PT_LOAD: what the loader maps from the file
            need = max(need, p_offset + p_filesz)
    return _cut_short(len(data), need)


def _pe_fault(data, machine):
    if len(data) < 64 or data[:2] != b"MZ":
        return "is not a Windows DLL (no MZ header)"
    (pe,) = struct.unpack_from("<I", data, 0x3C)
    if len(data) < pe + 24:
        return _cut_short(len(data), pe + 24)
    if data[pe : pe + 4] != b"PE\0\0":
        return "is not a Windows DLL (no PE header)"
    pe_machine, sections = struct.unpack_from("<HH", data, pe + 4)
    (optional,) = struct.unpack_from("<H", data, pe + 20)
    found = _built_for(_PE_MACHINES.get(pe_machine, f"PE machine {pe_machine:#x}"), machine)
    if found:
        return found
    table = pe + 24 + optional
    need = table + 40 * sections
    if need > len(data):
        return _cut_short(len(data), need)
    for i in range(sections):
        raw_size, raw_pointer = struct.unpack_from("<II", data, table + 40 * i + 16)
        need = max(need, raw_pointer + raw_size)
    return _cut_short(len(data), need)
