"""One FMU instance through fmpy, with fast batched calls for the stepping loop.

fmpy loads the FMU, instantiates it with a logger that keeps every message, and runs the
set-up calls. For the loop, :meth:`FmuInstance.real_getter` and friends bind the C functions
once to fixed value-reference arrays and buffer addresses, so each call is one ctypes call with
integer arguments and no per-call conversion.
"""

import ctypes
import itertools
import os
import shutil
import tempfile
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy

_STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]

# fmpy's native proxy formats the "%s" messages, but it keeps one Python logger for the whole
# process; so there is one logger, and each instance's componentEnvironment routes its messages.
_ROUTES = {}
_KEYS = itertools.count(1)


class Message:
    """One message an FMU logged: its status (0 OK ... 4 Fatal), category and text."""

    __slots__ = ("category", "status", "text")

    def __init__(self, status, category, text):
        self.status, self.category, self.text = status, category, text

    @property
    def level(self):
        """``"OK"``, ``"Warning"``, ``"Discard"``, ``"Error"``, ``"Fatal"`` or ``"Pending"``."""
        return _STATUS[self.status] if 0 <= self.status < len(_STATUS) else str(self.status)

    def __str__(self):
        return f"[{self.level}|{self.category}] {self.text}"

    def __repr__(self):
        return f"Message({self})"


def _route(env, _instance, status, category, message):
    sink = _ROUTES.get(env or 0)
    if sink is not None:
        sink.append(Message(status, category.decode(errors="replace"), message.decode(errors="replace")))


_LOGGER = fmi2CallbackLoggerTYPE(_route)

_REALS = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p)
_DO_STEP = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int)


def read_description(path):
    """The model description of the ``.fmu`` (or XML) at ``path``; a file that is not one is a
    ``ValueError`` naming it (not zipfile's or lxml's exception)."""
    import zipfile

    try:
        return read_model_description(str(path))
    except (zipfile.BadZipFile, KeyError) as exc:
        raise ValueError(f"{path} is not a valid .fmu ({exc}); rebuild it with `make fmus`") from exc


#: Where a wheel carries the FMUs (`make wheel`), as package data.
PACKAGED = Path(__file__).resolve().with_name("fmus")


def fmu_dir(fmus=None):
    """The directory of the FMUs: ``fmus`` itself, the folder of ``fmus["plant"]`` when it is a
    dict of paths, ``$MOBMAN_FMUS``, the FMUs an installed wheel carries, or the repository's
    ``dist/``."""
    if isinstance(fmus, dict):
        return Path(fmus["plant"]).parent
    if fmus is not None:
        return Path(fmus)
    env = os.environ.get("MOBMAN_FMUS")
    if env:
        return Path(env)
    if (PACKAGED / "mobman_plant.fmu").exists():
        return PACKAGED
    return Path(__file__).resolve().parents[2] / "dist"


def find_fmus(dist=None):
    """Paths of the three FMUs in ``dist`` (default: :func:`fmu_dir`).

    Raises
    ------
    FileNotFoundError
        If one is missing (build them with ``make fmus``).
    """
    root = fmu_dir(dist)
    paths = {}
    for role in ("plant", "controller", "trajectory"):
        path = root / f"mobman_{role}.fmu"
        if not path.exists():
            raise FileNotFoundError(f"{path} is missing: build the FMUs with `make fmus`")
        paths[role] = path
    return paths


class FmuError(RuntimeError):
    """An FMU call failed: which FMU, which call, at what time, and what the FMU logged."""

    def __init__(self, fmu, call, time, status, messages):
        self.fmu, self.call, self.time, self.status, self.messages = fmu, call, time, status, messages
        logged = "; ".join(str(m) for m in messages) if messages else "(nothing logged)"
        super().__init__(f"{fmu}: {call} at t = {time:g} s returned {_STATUS[status]}: {logged}")


class FmuInstance:
    """One instance of one FMU.

    Parameters
    ----------
    path : path-like
        The ``.fmu`` file.
    name : str
        Instance name (also the prefix of its signals in results).
    """

    def __init__(self, path, name):
        self._live = False
        self.name = name
        self.path = Path(path)
        self.model_description = read_description(self.path)
        self.variables = {v.name: v for v in self.model_description.modelVariables}
        self.messages = []
        self._unzipdir = extract(str(self.path), unzipdir=tempfile.mkdtemp(prefix=f"mobman_{name}_"))
        self._fmu = FMU2Slave(
            guid=self.model_description.guid,
            unzipDirectory=self._unzipdir,
            modelIdentifier=self.model_description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self._key = next(_KEYS)
        _ROUTES[self._key] = self.messages
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = _LOGGER
        self._callbacks.componentEnvironment = self._key
        addLoggerProxy(ctypes.byref(self._callbacks))
        self._keep = []
        self._fmu.instantiate(callbacks=self._callbacks)
        self._live = True
        self.component = self._fmu.component
        self._lib = self._fmu.dll

    def take_messages(self):
        """Messages logged since the last call."""
        out = list(self.messages)
        self.messages.clear()
        return out

    def check(self, status, call, time):
        """Raises :class:`FmuError` unless ``status`` is OK (warnings pass, and are kept)."""
        if status > 1:
            raise FmuError(self.name, call, time, status, self.take_messages())

    def _call(self, call, time, fn, *args):
        try:
            return fn(*args)
        except Exception as exc:  # fmpy raises on a non-OK status
            status = getattr(exc, "status", 3)
            raise FmuError(self.name, call, time, status, self.take_messages()) from exc

    def vrs(self, names):
        """Value references of ``names`` (``KeyError`` naming the variable if unknown)."""
        try:
            return [self.variables[n].valueReference for n in names]
        except KeyError as exc:
            raise KeyError(f"{self.name} has no variable {exc.args[0]}") from None

    def names(self, causality):
        return [v.name for v in self.model_description.modelVariables if v.causality == causality]

    def set_parameters(self, values, time=0.0):
        """Sets variables by name (reals and integers): parameters before
        :meth:`exit_initialization`, inputs at any communication point."""
        for name, value in values.items():
            var = self.variables.get(name)
            if var is None:
                raise KeyError(f"{self.name} has no variable {name}")
            if var.type == "Integer":
                self._call(
                    f"fmi2SetInteger({name})", time, self._fmu.setInteger, [var.valueReference], [int(value)]
                )
            else:
                self._call(
                    f"fmi2SetReal({name})", time, self._fmu.setReal, [var.valueReference], [float(value)]
                )

    def enter_initialization(self, start_time, stop_time):
        self._call("fmi2SetupExperiment", start_time, self._fmu.setupExperiment, None, start_time, stop_time)
        self._call("fmi2EnterInitializationMode", start_time, self._fmu.enterInitializationMode)

    def exit_initialization(self, time):
        self._call("fmi2ExitInitializationMode", time, self._fmu.exitInitializationMode)

    def get_reals(self, names, time=0.0):
        """Reals by name (a set-up call; the loop uses the bound functions)."""
        return list(self._call("fmi2GetReal", time, self._fmu.getReal, self.vrs(names)))

    def _bound(self, symbol, proto):
        return proto(ctypes.cast(getattr(self._lib, symbol), ctypes.c_void_p).value)

    def bind_reals(self, symbol, names):
        """``(function, component, vr address, n)`` of ``fmi2GetReal`` or ``fmi2SetReal`` bound to
        ``names``: the loop calls ``function(component, vr, n, buffer address)``."""
        vr = (ctypes.c_uint * len(names))(*self.vrs(names))
        self._keep.append(vr)
        fn = _REALS(ctypes.cast(getattr(self._lib, symbol), ctypes.c_void_p).value)
        return fn, self.component, ctypes.addressof(vr), len(names)

    def bind_step(self):
        """``(function, component)`` of ``fmi2DoStep``: ``function(component, t, h, 1)``."""
        fn = _DO_STEP(ctypes.cast(self._lib.fmi2DoStep, ctypes.c_void_p).value)
        return fn, self.component

    def get_state(self):
        return self._fmu.getFMUState()

    def set_state(self, state):
        self._fmu.setFMUState(state)

    def free_state(self, state):
        self._fmu.freeFMUState(state)

    def free(self):
        """Frees the instance (idempotent) and removes its unzipped files."""
        if self._live:
            self._live = False
            try:
                self._fmu.freeInstance()
            finally:
                _ROUTES.pop(self._key, None)
                shutil.rmtree(self._unzipdir, ignore_errors=True)

    def __del__(self):
        self.free()
