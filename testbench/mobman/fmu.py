"""One FMU instance through fmpy, either edition (FMI 2.0 or 3.0), with fast batched calls for
the stepping loop.

fmpy loads the FMU (``FMU2Slave`` or ``FMU3Slave``, by the model description's ``fmiVersion``),
instantiates it with a logger that keeps every message, and runs the set-up calls. For the
loop, :meth:`FmuInstance.bind_reals` and :meth:`FmuInstance.bind_step` bind the C functions once
to fixed value-reference arrays and out-arguments, so each call is one ctypes call with integer
arguments and no per-call conversion.
"""

import ctypes
import itertools
import os
import shutil
import tempfile
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.fmi3 import FMU3Slave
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

_P, _N, _D = ctypes.c_void_p, ctypes.c_size_t, ctypes.c_double
# fmi2GetReal/SetReal(c, vr, n, values); fmi3GetFloat64/SetFloat64(c, vr, n, values, nValues).
_REALS = {
    2: ctypes.CFUNCTYPE(ctypes.c_int, _P, _P, _N, _P),
    3: ctypes.CFUNCTYPE(ctypes.c_int, _P, _P, _N, _P, _N),
}
# fmi2DoStep(c, t, h, noSetPrior); fmi3DoStep(c, t, h, noSetPrior, 3 flags*, lastSuccessfulTime*).
_DO_STEP = {
    2: ctypes.CFUNCTYPE(ctypes.c_int, _P, _D, _D, ctypes.c_int),
    3: ctypes.CFUNCTYPE(ctypes.c_int, _P, _D, _D, ctypes.c_bool, _P, _P, _P, _P),
}
#: The C function of each loop call, per edition.
SYMBOLS = {
    2: {"get": "fmi2GetReal", "set": "fmi2SetReal", "step": "fmi2DoStep"},
    3: {"get": "fmi3GetFloat64", "set": "fmi3SetFloat64", "step": "fmi3DoStep"},
}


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


def fmu_dir(fmus=None, fmi_version=2):
    """The directory of the FMUs: ``fmus`` itself, the folder of ``fmus["plant"]`` when it is a
    dict of paths, ``$MOBMAN_FMUS``, the FMUs an installed wheel carries, or the repository's
    ``dist/``; for ``fmi_version=3``, the ``fmi3/`` folder of the last three (where ``make
    fmus`` writes the FMI 3.0 editions)."""
    if isinstance(fmus, dict):
        return Path(fmus["plant"]).parent
    if fmus is not None:
        return Path(fmus)
    edition = "fmi3" if int(fmi_version) == 3 else ""
    env = os.environ.get("MOBMAN_FMUS")
    if env:
        return Path(env) / edition
    if (PACKAGED / "mobman_plant.fmu").exists():
        return PACKAGED / edition
    return Path(__file__).resolve().parents[2] / "dist" / edition


#: The model identifier of each role of the closed loop, per platform: the paper's differential
#: drive (``"diff"``) and the car-like platform of spec §8 (``"car"``); one trajectory plans both.
MODEL_IDENTIFIERS = {
    "diff": {"plant": "mobman_plant", "controller": "mobman_controller", "trajectory": "mobman_trajectory"},
    "car": {
        "plant": "mobman_car_plant",
        "controller": "mobman_car_controller",
        "trajectory": "mobman_trajectory",
    },
}


def find_fmus(dist=None, fmi_version=2, platform="diff"):
    """Paths of the closed loop's three FMUs of ``platform`` in ``dist`` (default:
    :func:`fmu_dir` of the edition).

    Raises
    ------
    FileNotFoundError
        If one is missing (build them with ``make fmus``).
    ValueError
        If ``fmi_version`` is not 2 or 3, or ``platform`` not ``"diff"`` or ``"car"``.
    """
    if int(fmi_version) not in (2, 3):
        raise ValueError(f"fmi_version must be 2 or 3, not {fmi_version}")
    if platform not in MODEL_IDENTIFIERS:
        raise ValueError(f"platform must be one of {tuple(MODEL_IDENTIFIERS)}, not {platform!r}")
    root = fmu_dir(dist, fmi_version)
    paths = {}
    for role, model_identifier in MODEL_IDENTIFIERS[platform].items():
        path = root / f"{model_identifier}.fmu"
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
        self.model_description = md = read_description(self.path)
        self.fmi_version = 3 if md.fmiVersion.startswith("3") else 2
        self.symbols = SYMBOLS[self.fmi_version]
        self.variables = {v.name: v for v in md.modelVariables}
        self.messages = []
        self._keep = []
        self._stepper = None
        self._key = None
        self._unzipdir = extract(str(self.path), unzipdir=tempfile.mkdtemp(prefix=f"mobman_{name}_"))
        if self.fmi_version == 3:
            self._fmu = FMU3Slave(
                guid=md.instantiationToken,
                unzipDirectory=self._unzipdir,
                modelIdentifier=md.coSimulation.modelIdentifier,
                instanceName=name,
            )
            sink = self.messages

            def log_message(_env, status, category, message):
                sink.append(
                    Message(status, category.decode(errors="replace"), message.decode(errors="replace"))
                )

            self._fmu.instantiate(logMessage=log_message)
        else:
            self._fmu = FMU2Slave(
                guid=md.guid,
                unzipDirectory=self._unzipdir,
                modelIdentifier=md.coSimulation.modelIdentifier,
                instanceName=name,
            )
            self._key = next(_KEYS)
            _ROUTES[self._key] = self.messages
            self._callbacks = fmi2CallbackFunctions()
            self._callbacks.logger = _LOGGER
            self._callbacks.componentEnvironment = self._key
            addLoggerProxy(ctypes.byref(self._callbacks))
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
            vr = [var.valueReference]
            if var.type in ("Integer", "Int32"):
                setter = self._fmu.setInt32 if self.fmi_version == 3 else self._fmu.setInteger
                call = "fmi3SetInt32" if self.fmi_version == 3 else "fmi2SetInteger"
                self._call(f"{call}({name})", time, setter, vr, [int(value)])
            else:
                setter = self._fmu.setFloat64 if self.fmi_version == 3 else self._fmu.setReal
                self._call(f"{self.symbols['set']}({name})", time, setter, vr, [float(value)])

    def enter_initialization(self, start_time, stop_time):
        if self.fmi_version == 3:
            self._call(
                "fmi3EnterInitializationMode",
                start_time,
                self._fmu.enterInitializationMode,
                None,
                start_time,
                stop_time,
            )
            return
        self._call("fmi2SetupExperiment", start_time, self._fmu.setupExperiment, None, start_time, stop_time)
        self._call("fmi2EnterInitializationMode", start_time, self._fmu.enterInitializationMode)

    def exit_initialization(self, time):
        self._call(f"fmi{self.fmi_version}ExitInitializationMode", time, self._fmu.exitInitializationMode)

    def get_reals(self, names, time=0.0):
        """Reals by name (a set-up call; the loop uses the bound functions)."""
        getter = self._fmu.getFloat64 if self.fmi_version == 3 else self._fmu.getReal
        return list(self._call(self.symbols["get"], time, getter, self.vrs(names)))

    def bind_reals(self, direction, names):
        """The getter (``direction="get"``) or setter (``"set"``) of reals bound to ``names``:
        ``(function, component, vr address, n, extra)``; the loop calls
        ``function(component, vr, n, buffer address, *extra)`` (FMI 3.0's ``nValues`` is in
        ``extra``)."""
        vr = (ctypes.c_uint * len(names))(*self.vrs(names))
        self._keep.append(vr)
        symbol = self.symbols[direction]
        fn = _REALS[self.fmi_version](ctypes.cast(getattr(self._lib, symbol), ctypes.c_void_p).value)
        extra = (len(names),) if self.fmi_version == 3 else ()
        return fn, self.component, ctypes.addressof(vr), len(names), extra

    def bind_step(self):
        """``(function, component, extra)`` of the step: ``function(component, t, h, 1, *extra)``
        (FMI 3.0's out-arguments, bound once, are in ``extra``)."""
        symbol = self.symbols["step"]
        fn = _DO_STEP[self.fmi_version](ctypes.cast(getattr(self._lib, symbol), ctypes.c_void_p).value)
        if self.fmi_version == 2:
            return fn, self.component, ()
        flags = (ctypes.c_bool * 3)()
        last = ctypes.c_double()
        self._keep += [flags, last]
        base = ctypes.addressof(flags)
        return fn, self.component, (base, base + 1, base + 2, ctypes.addressof(last))

    def step(self, t, h):
        """One communication step from ``t`` over ``h`` (outside the loop), checked."""
        if self._stepper is None:
            self._stepper = self.bind_step()
        fn, c, extra = self._stepper
        self.check(fn(c, t, h, 1, *extra), self.symbols["step"], t)

    def get_state(self):
        return self._fmu.getFMUState()

    def set_state(self, state):
        self._fmu.setFMUState(state)

    def free_state(self, state):
        self._fmu.freeFMUState(state)

    def reset(self):
        """``fmi2Reset`` / ``fmi3Reset``: back to the state after instantiation, every start value
        again (a study reuses its instances this way instead of loading them anew)."""
        self._call(f"fmi{self.fmi_version}Reset", 0.0, self._fmu.reset)
        self.take_messages()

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
