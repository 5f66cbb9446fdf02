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
import shutil
import tempfile
import zipfile
from pathlib import Path

from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.fmi3 import FMU3Slave
from fmpy.logging import addLoggerProxy

from mobman.fmi.binary import check_binary, member
from mobman.fmi.description import read_description
from mobman.fmi.status import FmuError, Message, result

# fmpy's native proxy formats the "%s" messages, but it keeps one Python logger for the whole
# process; so there is one logger, and each instance's componentEnvironment routes its messages.
_ROUTES = {}


_KEYS = itertools.count(1)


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


class _Fmi2:
    """What the FMI 2.0 edition's calls look like through fmpy."""

    version = 2
    slave = FMU2Slave
    token = "guid"
    instantiate_call = "fmi2Instantiate"
    symbols = SYMBOLS[2]
    set_integer = ("setInteger", "fmi2SetInteger")
    set_real = ("setReal", "fmi2SetReal")
    get_real = "getReal"
    state_calls = ("fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate")

    @staticmethod
    def instantiate(fmu, sink):
        # fmpy's native logger proxy formats the "%s" messages; its one Python logger is routed
        # by each instance's componentEnvironment.
        key = next(_KEYS)
        _ROUTES[key] = sink
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = _LOGGER
        callbacks.componentEnvironment = key
        addLoggerProxy(ctypes.byref(callbacks))
        try:
            fmu.instantiate(callbacks=callbacks)
        finally:
            if fmu.component is None:
                _ROUTES.pop(key, None)
        return key, callbacks

    @staticmethod
    def initialization(fmu, start_time, stop_time):
        """The calls that enter Initialization Mode: ``[(name, function, args)]``."""
        return [
            ("fmi2SetupExperiment", fmu.setupExperiment, (None, start_time, stop_time)),
            ("fmi2EnterInitializationMode", fmu.enterInitializationMode, ()),
        ]

    @staticmethod
    def reals_extra(n):
        return ()

    @staticmethod
    def step_extra(keep):
        return ()


class _Fmi3:
    """What the FMI 3.0 edition's calls look like through fmpy."""

    version = 3
    slave = FMU3Slave
    token = "instantiationToken"
    instantiate_call = "fmi3InstantiateCoSimulation"
    symbols = SYMBOLS[3]
    set_integer = ("setInt32", "fmi3SetInt32")
    set_real = ("setFloat64", "fmi3SetFloat64")
    get_real = "getFloat64"
    state_calls = ("fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState")

    @staticmethod
    def instantiate(fmu, sink):
        def log_message(_env, status, category, message):
            sink.append(Message(status, category.decode(errors="replace"), message.decode(errors="replace")))

        fmu.instantiate(logMessage=log_message)
        return None, log_message

    @staticmethod
    def initialization(fmu, start_time, stop_time):
        return [("fmi3EnterInitializationMode", fmu.enterInitializationMode, (None, start_time, stop_time))]

    @staticmethod
    def reals_extra(n):
        # fmi3GetFloat64/SetFloat64's nValues.
        return (n,)

    @staticmethod
    def step_extra(keep):
        # fmi3DoStep's out-arguments, bound once: three flags and lastSuccessfulTime.
        flags, last = (ctypes.c_bool * 3)(), ctypes.c_double()
        keep += [flags, last]
        base = ctypes.addressof(flags)
        return (base, base + 1, base + 2, ctypes.addressof(last))


EDITIONS = {2: _Fmi2, 3: _Fmi3}


#: What an instance does not load: the other platforms' binaries, the documentation, the sources
#: and the layered standards' files (unpacking them took half of an instance's start).
_NOT_LOADED = ("binaries/", "documentation/", "sources/", "extra/")


def _extract(path, binary, name):
    """The parts of the ``.fmu`` an instance loads, unpacked in a new temporary folder: the
    model description, this platform's binaries (``binary``'s folder) and the resources."""
    folder = tempfile.mkdtemp(prefix=f"mobman_{name}_")
    here = binary.rsplit("/", 1)[0] + "/"
    with zipfile.ZipFile(path) as z:
        wanted = [n for n in z.namelist() if n.startswith(here) or not n.startswith(_NOT_LOADED)]
        z.extractall(folder, members=wanted)
    return folder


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
        self.edition = EDITIONS[3 if md.fmiVersion.startswith("3") else 2]
        self.fmi_version = self.edition.version
        self.symbols = self.edition.symbols
        self.variables = {v.name: v for v in md.modelVariables}
        self.messages = []
        self._keep = []
        self._stepper = None
        model_identifier = md.coSimulation.modelIdentifier
        check_binary(self.path, self.fmi_version, model_identifier)
        self._unzipdir = _extract(self.path, member(self.fmi_version, model_identifier), name)
        try:
            self._fmu = self.edition.slave(
                guid=getattr(md, self.edition.token),
                unzipDirectory=self._unzipdir,
                modelIdentifier=model_identifier,
                instanceName=name,
            )
        except Exception as exc:  # fmpy raises a bare Exception with the loader's reason
            shutil.rmtree(self._unzipdir, ignore_errors=True)
            binary = member(self.fmi_version, model_identifier)
            why = str(exc).split(". ", 1)[-1] if "Failed to load" in str(exc) else str(exc)
            why = why.replace(f"{Path(self._unzipdir) / binary}: ", "")  # the loader names the copy
            raise ValueError(
                f"{self.path}: {binary} does not load ({why}): rebuild it with `make fmus`"
            ) from exc
        try:
            self._key, self._callbacks = self.edition.instantiate(self._fmu, self.messages)
        except Exception as exc:  # fmpy's "Failed to instantiate model": the FMU returned NULL
            self._fmu.freeLibrary()
            shutil.rmtree(self._unzipdir, ignore_errors=True)
            call = self.edition.instantiate_call
            raise FmuError(f"{name} ({self.path})", call, None, None, self.take_messages()) from exc
        self._live = True
        self.component = self._fmu.component
        self._lib = self._fmu.dll

    def take_messages(self):
        """Messages logged since the last call."""
        out = list(self.messages)
        self.messages.clear()
        return out

    def check(self, status, call, time):
        """``status`` of ``call`` at ``time`` as a result (see :func:`result`).

        Parameters
        ----------
        status : int
            The FMI status.
        call : str
            The C function.
        time : float
            The simulation time.

        Returns
        -------
        int
            ``status`` (OK or Warning); worse raises :class:`FmuError`.
        """
        return result(status, self.name, call, time, self.take_messages)

    def _call(self, call, time, fn, *args):
        """``fn(*args)``, one of fmpy's wrappers, which raises on a status worse than Warning."""
        try:
            return fn(*args)
        except FMICallException as exc:
            self.check(exc.status, call, time)
            raise  # a status check() lets pass is not one fmpy raises on

    def vrs(self, names):
        """Value references of ``names`` (``KeyError`` naming the variable if unknown).

        Parameters
        ----------
        names : iterable of str

        Returns
        -------
        list of int
        """
        try:
            return [self.variables[n].valueReference for n in names]
        except KeyError as exc:
            raise KeyError(f"{self.name} has no variable {exc.args[0]}") from None

    def names(self, causality):
        """The names of the variables of ``causality``, in table order.

        Parameters
        ----------
        causality : str
            ``"parameter"``, ``"input"``, ``"output"``, ``"local"``, ...

        Returns
        -------
        list of str
        """
        return [v.name for v in self.model_description.modelVariables if v.causality == causality]

    def set_parameters(self, values, time=0.0):
        """Sets variables by name (reals and integers): parameters before
        :meth:`exit_initialization`, inputs at any communication point.

        Parameters
        ----------
        values : dict
            ``{name: value}``; integers are set as FMI Integers (``Int32``), the rest as reals.
        time : float
            The simulation time, for a failure's message.

        Raises
        ------
        KeyError
            For a name the FMU does not have.
        FmuError
            When the FMU refuses a value.
        """
        for name, value in values.items():
            var = self.variables.get(name)
            if var is None:
                raise KeyError(f"{self.name} has no variable {name}")
            integer = var.type in ("Integer", "Int32")
            method, call = self.edition.set_integer if integer else self.edition.set_real
            number = int(value) if integer else float(value)
            self._call(f"{call}({name})", time, getattr(self._fmu, method), [var.valueReference], [number])

    def enter_initialization(self, start_time, stop_time):
        """Initialization Mode with the experiment's times (FMI 2.0: `fmi2SetupExperiment` first).

        Parameters
        ----------
        start_time, stop_time : float
            The experiment's start and stop time.
        """
        for call, fn, args in self.edition.initialization(self._fmu, start_time, stop_time):
            self._call(call, start_time, fn, *args)

    def exit_initialization(self, time):
        """Leaves Initialization Mode (the FMU computes its initial values).

        Parameters
        ----------
        time : float
            The start time, for a failure's message.
        """
        self._call(f"fmi{self.fmi_version}ExitInitializationMode", time, self._fmu.exitInitializationMode)

    def get_reals(self, names, time=0.0):
        """Reals by name (a set-up call; the loop uses the bound functions).

        Parameters
        ----------
        names : iterable of str
        time : float
            The simulation time, for a failure's message.

        Returns
        -------
        list of float
        """
        getter = getattr(self._fmu, self.edition.get_real)
        return list(self._call(self.symbols["get"], time, getter, self.vrs(names)))

    def bind_reals(self, direction, names):
        """The getter (``direction="get"``) or setter (``"set"``) of reals bound to ``names``:
        ``(function, component, vr address, n, extra)``; the loop calls
        ``function(component, vr, n, buffer address, *extra)`` (FMI 3.0's ``nValues`` is in
        ``extra``).

        Parameters
        ----------
        direction : {"get", "set"}
        names : sequence of str
            The reals, in the order of the buffer the loop passes.

        Returns
        -------
        tuple
            ``(function, component, vr address, n, extra)``.
        """
        vr = (ctypes.c_uint * len(names))(*self.vrs(names))
        self._keep.append(vr)
        symbol = self.symbols[direction]
        fn = _REALS[self.fmi_version](ctypes.cast(getattr(self._lib, symbol), ctypes.c_void_p).value)
        return fn, self.component, ctypes.addressof(vr), len(names), self.edition.reals_extra(len(names))

    def bind_step(self):
        """``(function, component, extra)`` of the step: ``function(component, t, h, 1, *extra)``
        (FMI 3.0's out-arguments, bound once, are in ``extra``)."""
        symbol = self.symbols["step"]
        fn = _DO_STEP[self.fmi_version](ctypes.cast(getattr(self._lib, symbol), ctypes.c_void_p).value)
        return fn, self.component, self.edition.step_extra(self._keep)

    def step(self, t, h):
        """One communication step from ``t`` over ``h`` (outside the loop), checked.

        Parameters
        ----------
        t : float
            The communication point.
        h : float
            The step size.
        """
        if self._stepper is None:
            self._stepper = self.bind_step()
        fn, c, extra = self._stepper
        self.check(fn(c, t, h, 1, *extra), self.symbols["step"], t)

    def get_state(self, time=0.0):
        """A copy of the instance's FMU state (``fmi2GetFMUstate`` / ``fmi3GetFMUState``).

        Parameters
        ----------
        time : float
            The simulation time, for a failure's message.

        Returns
        -------
        ctypes.c_void_p
            The FMU state; free it with :meth:`free_state`.
        """
        return self._call(self.edition.state_calls[0], time, self._fmu.getFMUState)

    def set_state(self, state, time=0.0):
        """The instance continues from ``state`` (``fmi2SetFMUstate`` / ``fmi3SetFMUState``).

        Parameters
        ----------
        state : ctypes.c_void_p
            A state of :meth:`get_state` of an instance of this FMU.
        time : float
            The simulation time, for a failure's message.
        """
        self._call(self.edition.state_calls[1], time, self._fmu.setFMUState, state)

    def free_state(self, state, time=0.0):
        """Frees ``state`` (``fmi2FreeFMUstate`` / ``fmi3FreeFMUState``).

        Parameters
        ----------
        state : ctypes.c_void_p
        time : float
            The simulation time, for a failure's message.
        """
        self._call(self.edition.state_calls[2], time, self._fmu.freeFMUState, state)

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
