"""Timing of the co-simulation (``mobman bench``): figures to print, never assertions.

The stepping loop is timed whole (Python master, compiled executor), and its two shares each on
its own: the master alone (the loop's own schedule of C calls, with every function replaced by
one that does nothing) and the FMUs alone (the same calls from a Rust master, ``fmu-loop``).

"""

import ctypes
import os
import subprocess
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np

from mobman.fmi.artifacts import format_sizes, sizes
from mobman.fmi.executor import library_path
from mobman.fmi.instance import _DO_STEP, _REALS
from mobman.studies.runner import Runner


def master_overhead(loop, steps):
    """Seconds the master's loop costs with the FMUs taken out: ``loop``'s own schedule (its
    calls, their counts, offsets and extra arguments) for ``steps`` steps, each call to a C
    function that does nothing (libc's ``abs``), the statuses checked as the loop does.

    Parameters
    ----------
    loop : mobman.scenario.master.ClosedLoop
    steps : int

    Returns
    -------
    float
    """
    fmus = loop.instantiate()
    try:
        columns, _, calls, _, stepping = loop.schedule(fmus)
        fmi = next(iter(fmus.values())).fmi_version
        libc = ctypes.CDLL(None)
        addr = ctypes.cast(libc.abs, ctypes.c_void_p).value
        get_set, step = _REALS[fmi](addr), _DO_STEP[fmi](addr)
        io = [(n, offset, extra) for _, _, _, n, offset, extra in calls]
        steps_extra = [extra for _, _, extra in stepping]
        rows = np.zeros((steps + 1, len(columns)))
        base, stride, h = rows.ctypes.data, rows.strides[0], loop.step
        start = time.perf_counter()
        for k in range(steps + 1):
            row = base + k * stride
            status = 0
            for n, offset, extra in io:
                status |= get_set(0, 0, n, row + offset, *extra)
            if status > 1:
                raise RuntimeError("a stand-in call failed")
            if k == steps:
                break
            t = k * h
            for extra in steps_extra:
                status |= step(0, t, h, 1, *extra)
            if status > 1:
                raise RuntimeError("a stand-in call failed")
        return time.perf_counter() - start
    finally:
        for f in fmus.values():
            f.free()


def fmu_share(repeat, fmus):
    """Milliseconds the same 8 s loop takes through the C ABI of the FMI 2.0 FMUs in ``fmus``
    (the shipped binaries, unzipped as an importer does) with a Rust master (``fmu-loop`` of
    the repository's ``target/release``, or ``$MOBMAN_FMU_LOOP``): the FMUs' share measured on
    its own, ``(fresh instances, the same instances after a reset)``; None where the tool is
    not built.

    Parameters
    ----------
    repeat : int
        How many runs (the fastest counts).
    fmus : path-like
        The directory of the differential drive's ``.fmu`` files.

    Returns
    -------
    tuple of float or None
    """
    tool = (
        os.environ.get("MOBMAN_FMU_LOOP") or Path(__file__).resolve().parents[3] / "target/release/fmu-loop"
    )
    if not Path(tool).exists():
        return None
    with tempfile.TemporaryDirectory() as unpacked:
        for name in ("mobman_plant", "mobman_controller", "mobman_trajectory"):
            with zipfile.ZipFile(Path(fmus) / f"{name}.fmu") as z:
                z.extractall(Path(unpacked) / name)
        env = {**os.environ, "MOBMAN_FMU_DIR": unpacked}
        out = subprocess.run(
            [str(tool), "--repeat", str(repeat)], capture_output=True, text=True, check=True, env=env
        )
    fresh, reset = out.stdout.splitlines()[:2]
    return tuple(float(line.split(":")[1].split("ms")[0]) for line in (fresh, reset))


def bench(setup, repeat=5, fmi=2):
    """The figures of ``mobman bench`` for ``setup`` (a :class:`mobman.scenario.runs.Setup`): a dict of
    seconds (``None`` where a share cannot be measured here) and the shipped sizes.

    Parameters
    ----------
    setup : mobman.scenario.runs.Setup
    repeat : int
        Runs per figure (the fastest counts).
    fmi : {2, 3}
        The edition.

    Returns
    -------
    dict
    """
    loop = setup.loop(executor="python")
    totals, loops, masters = [], [], []
    for _ in range(repeat):
        start = time.perf_counter()
        result = loop.run(8.0)
        totals.append(time.perf_counter() - start)
        loops.append(result.timing["loop"])
        masters.append(master_overhead(loop, result.timing["steps"]))
    # `fmu-loop` runs the differential drive's FMI 2.0 FMUs at 1 ms: only that loop's share.
    measured = setup.platform == "diff" and loop.step == 1e-3 and fmi == 2
    inside = fmu_share(repeat, setup.fmus) if measured else None
    figures = {
        "platform": setup.platform,
        "step": loop.step,
        "steps": result.timing["steps"],
        "repeat": repeat,
        "end_to_end": min(totals),
        "python_loop": min(loops),
        "master_alone": min(masters),
        "fmus_alone": inside[0] / 1e3 if inside is not None else None,
        "fmus_alone_after_reset": inside[1] / 1e3 if inside is not None else None,
        "compiled_loop": None,
        "sizes": format_sizes(sizes(setup.fmus, fmi)),
    }
    if library_path() is not None:
        compiled = setup.loop(executor="compiled")
        figures["compiled_loop"] = min(compiled.run(8.0).timing["loop"] for _ in range(repeat))
    runner = Runner(fmus=setup.fmus, step=setup.step, platform=setup.platform)
    try:
        for _ in range(repeat + 1):
            runner.run({}, 8.0)
    finally:
        runner.close()
    later = sorted(runner.overhead[1:])
    figures["reused_run_overhead"] = later[len(later) // 2]
    return figures


def format_bench(f, fmi=2):
    """:func:`bench`'s figures as the lines ``mobman bench`` prints.

    Parameters
    ----------
    f : dict
        :func:`bench`'s figures.
    fmi : {2, 3}

    Returns
    -------
    str
        The lines, joined.
    """
    which = "car-like closed loop" if f["platform"] == "car" else "paper scenario"
    best, steps = f["python_loop"], f["steps"]
    lines = [
        f"{which}, 8 s at {f['step']:g} s ({steps} steps), best of {f['repeat']}:",
        f"  end to end (unzip, instantiate, initialize, run, free): {f['end_to_end'] * 1e3:8.1f} ms",
        f"  stepping loop, Python master:                           {best * 1e3:8.1f} ms ({best / steps * 1e6:.2f} us per step)",
        f"    the master alone (Python, ctypes; FMUs replaced):     {f['master_alone'] * 1e3:8.1f} ms",
    ]
    if f["fmus_alone"] is not None:
        lines.append(
            f"    the FMUs alone (the same calls from a Rust master):   {f['fmus_alone'] * 1e3:8.1f} ms"
        )
        lines.append(
            f"    the FMUs alone after a reset (a study's next run):    {f['fmus_alone_after_reset'] * 1e3:8.1f} ms"
        )
    elif f["platform"] == "car":
        lines.append("    the FMUs alone: measured on the differential drive (--platform diff)")
    elif fmi != 2:
        lines.append("    the FMUs alone: measured on the FMI 2.0 edition (--fmi 2)")
    else:
        lines.append(
            "    the FMUs alone: not measured (build target/release/fmu-loop: cargo build --release)"
        )
    if f["compiled_loop"] is not None:
        fast = f["compiled_loop"]
        lines.append(
            f"  stepping loop, compiled executor (same calls, same bits): {fast * 1e3:6.1f} ms ({best / fast:.1f}x faster)"
        )
    else:
        lines.append("  stepping loop, compiled executor: not measured (build it: make build)")
    lines.append(
        f"  a study's run after the first (reset, parameters, initialize; median): {f['reused_run_overhead'] * 1e3:6.2f} ms "
        f"outside the loop, against {(f['end_to_end'] - best) * 1e3:6.1f} ms for a fresh run's"
    )
    lines.append(f"  shipped sizes (FMI {fmi}.0 editions): {f['sizes']}")
    return "\n".join(lines)
