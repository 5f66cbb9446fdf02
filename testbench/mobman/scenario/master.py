"""The co-simulation master of the closed loop: trajectory -> controller -> plant -> controller.

At every communication point ``t_k = k h`` (computed, not accumulated) the master reads the plant
and the trajectory at ``t_k``, gives both to the controller, reads its torques (direct
feedthrough: same point, no step of delay) and gives them to the plant, which holds them over
``[t_k, t_k+1)``; then every FMU steps. Signals are wired by their shared names (spec §3).

Every value of a communication point lives in one row of the result array: the FMUs write their
outputs straight into it and read their inputs from it, so the loop copies nothing.

"""

import time as _time

import numpy as np

from mobman.core.memory import refuse_unless_room
from mobman.fmi.description import find_fmus, read_description
from mobman.fmi.instance import FmuInstance
from mobman.scenario.facts import PLATFORMS, configuration_names, initial_offset, plant_start_names
from mobman.scenario.result import Result, _collect

ROLES = ("trajectory", "controller", "plant")


def signals(paths):
    """How many columns a result of the loop of ``paths`` has: time and every output.

    Parameters
    ----------
    paths : dict
        ``{role: path}`` of the three FMUs.

    Returns
    -------
    int
    """
    return 1 + sum(
        sum(v.causality == "output" for v in read_description(p).modelVariables) for p in paths.values()
    )


#: The trajectory FMU's ``platform`` code of each platform.
PLATFORM_CODES = {"diff": 1, "car": 2}


def wiring(names):
    """The loop's connections by shared names (spec §3).

    Parameters
    ----------
    names : dict
        ``{role: {"input": [...], "output": [...]}}`` for the three FMUs.

    Returns
    -------
    dict
        ``measurement`` (plant -> controller), ``reference`` (trajectory -> controller) and
        ``torque`` (controller -> plant) names, in the reading FMU's input order.

    Raises
    ------
    ValueError
        If an input of the controller or the plant has no output of that name to read.
    """
    p_out, t_out, c_out = (names[r]["output"] for r in ("plant", "trajectory", "controller"))
    c_in, p_in = names["controller"]["input"], names["plant"]["input"]
    wires = {
        "measurement": [n for n in c_in if n in p_out],
        "reference": [n for n in c_in if n in t_out],
        "torque": [n for n in p_in if n in c_out],
    }
    missing = [n for n in c_in if n not in p_out and n not in t_out] + [n for n in p_in if n not in c_out]
    if missing:
        raise ValueError(f"inputs not wired by name: {missing}")
    return wires


def connections(names):
    """``(source role, source name, sink role, sink name)`` for every connection of the loop.

    Parameters
    ----------
    names : dict
        The variable names of each role's FMU (``{"plant": ..., "controller": ...,
        "trajectory": ...}``).

    Returns
    -------
    list of tuple
    """
    w = wiring(names)
    return (
        [("trajectory", n, "controller", n) for n in w["reference"]]
        + [("plant", n, "controller", n) for n in w["measurement"]]
        + [("controller", n, "plant", n) for n in w["torque"]]
    )


class ClosedLoop:
    """The paper's closed loop (spec §2) co-simulated from the three FMUs, on the differential
    drive or on the car-like platform (spec §8).

    Parameters
    ----------
    fmus : dict or path-like, optional
        ``{"plant": path, "controller": path, "trajectory": path}`` or a directory holding
        the platform's FMUs (``mobman_plant.fmu`` ..., ``mobman_car_plant.fmu`` ...); the
        repository's ``dist/`` by default.
    step : float
        Communication step ``h`` (s).
    parameters : dict, optional
        ``{role: {name: value}}``: any parameter of any FMU, by name.
    plant_offset : sequence of floats, optional
        The plant starts at rest at the planned ``q_d(0)`` plus this, in the order of ``q``
        (spec §2's error by default; 6 values for the car, whose planned steering state is
        ``beta_d(0) - phi_d(0)``, spec §8). Ignored for the start parameters given explicitly in
        ``parameters["plant"]``.
    jacobi : bool
        Give the plant, over ``[t_k, t_k+1)``, the torques of ``t_k-1`` (of ``t_0`` for the first
        step): the one step of delay of engines that step every FMU from the values exchanged at
        the previous point (libcosim, ecos). Off by default: no delay.
    fmi_version : {2, 3}
        Which edition of the FMUs to run when ``fmus`` is a directory or left out (``dist/`` or
        ``dist/fmi3/``); the same Rust code underneath, so the same numbers bit for bit.
    executor : {"auto", "python", "compiled"}
        Who runs the stepping loop: this module's Python loop (the readable reference), or the
        compiled executor of the same call schedule (:mod:`mobman.fmi.executor`: the same calls,
        the same results bit for bit, faster). ``auto``: compiled when its library is there
        and no ``perturb`` is given.
    platform : {"diff", "car"}
        The paper's differential drive, or the car-like platform (the car FMUs, the
        trajectory's ``platform = 2`` plan and the look-ahead controller of spec §8).
    """

    def __init__(
        self,
        fmus=None,
        step=1e-3,
        parameters=None,
        plant_offset=None,
        jacobi=False,
        fmi_version=2,
        executor="auto",
        platform="diff",
    ):
        if executor not in ("auto", "python", "compiled"):
            raise ValueError(f"executor must be auto, python or compiled, not {executor!r}")
        if platform not in PLATFORMS:
            raise ValueError(f"platform must be one of {PLATFORMS}, not {platform!r}")
        self.platform = platform
        self.executor = executor
        self.jacobi = bool(jacobi)
        self.paths = fmus if isinstance(fmus, dict) else find_fmus(fmus, fmi_version, platform)
        if not (step > 0 and np.isfinite(step)):
            raise ValueError(f"the communication step must be > 0, not {step}")
        self.step = float(step)
        self.parameters = {role: dict((parameters or {}).get(role, {})) for role in ROLES}
        unknown = set(parameters or {}) - set(ROLES)
        if unknown:
            raise KeyError(f"unknown FMU role(s) {sorted(unknown)}; use {ROLES}")
        code = PLATFORM_CODES[platform]
        planned = self.parameters["trajectory"].setdefault("platform", code)
        if int(planned) != code:
            # Issue 8: a plant and controller of one platform on the other's plan would give an
            # answer without a word.
            other = (
                next(p for p, c in PLATFORM_CODES.items() if c == int(planned))
                if int(planned) in (1, 2)
                else None
            )
            hint = f": use platform={other!r}" if other else ""
            raise ValueError(
                f"trajectory platform = {planned} does not plan for the {platform!r} closed loop "
                f"(its FMUs need platform = {code}){hint}"
            )
        self.parameters["trajectory"]["platform"] = int(planned)
        self.configuration = configuration_names(self.paths, platform)
        offset = initial_offset(self.paths, platform) if plant_offset is None else plant_offset
        self.plant_offset = tuple(offset)
        if len(self.plant_offset) != len(self.configuration):
            raise ValueError(
                f"plant_offset has {len(self.plant_offset)} values; q = {self.configuration} has "
                f"{len(self.configuration)}"
            )

    def instantiate(self):
        """The three instances, initialized for a run from 0 (the caller frees them)."""
        fmus = {}
        try:
            for role in ROLES:
                fmus[role] = FmuInstance(self.paths[role], role)
            return fmus
        except Exception:
            for f in fmus.values():
                f.free()
            raise

    def initialize(self, fmus, stop_time):
        """Set-up and initialization of the three instances, in dependency order.

        Parameters
        ----------
        fmus : dict of mobman.fmi.instance.FmuInstance
            The three instances by role.
        stop_time : float
            The experiment's stop time.
        """
        traj, ctl, plant = fmus["trajectory"], fmus["controller"], fmus["plant"]
        traj.enter_initialization(0.0, stop_time)
        traj.set_parameters(self.parameters["trajectory"])
        traj.exit_initialization(0.0)
        q_d0 = self.planned_start(traj)
        names = plant_start_names(self.paths, self.platform)
        start = {n: q + dq for n, q, dq in zip(names, q_d0, self.plant_offset, strict=True)}
        start.update(self.parameters["plant"])
        plant.enter_initialization(0.0, stop_time)
        plant.set_parameters(start)
        plant.exit_initialization(0.0)
        ctl.enter_initialization(0.0, stop_time)
        ctl.set_parameters(self.parameters["controller"])
        ctl.exit_initialization(0.0)

    def planned_start(self, traj):
        """``q_d(0)`` from an initialized trajectory instance, in the order of ``q``. For the car
        the steering state is ``gamma = beta_d(0) - phi_d(0)``, the fork along the first motion
        (spec §8): the trajectory's ``gamma_d`` lies in (-90 deg, 90 deg] and jumps at the cusp,
        it is not a steering state.

        Parameters
        ----------
        traj : mobman.fmi.instance.FmuInstance
            The trajectory instance, initialized.

        Returns
        -------
        list of float
        """
        planned = {n: f"{n}_d" for n in self.configuration}
        if self.platform == "car":
            planned["gamma"] = "beta_d"
        values = dict(zip(self.configuration, traj.get_reals(list(planned.values())), strict=True))
        if self.platform == "car":
            values["gamma"] -= values["phi"]
        return [values[n] for n in self.configuration]

    @staticmethod
    def layout(fmus):
        """Columns of a result row and the wiring by shared names.

        Parameters
        ----------
        fmus : dict of mobman.fmi.instance.FmuInstance
            The three instances by role.

        Returns
        -------
        columns : list of (role, name)
            Column 0 is time; then the plant's, the trajectory's and the controller's outputs,
            each group starting with the signals another FMU reads, in that FMU's input order.
        wires : dict
            ``{"measurement": [...], "reference": [...], "torque": [...]}`` names.
        """
        names = {role: {c: f.names(c) for c in ("input", "output")} for role, f in fmus.items()}
        wires = wiring(names)
        p_out, t_out, c_out = (names[r]["output"] for r in ("plant", "trajectory", "controller"))

        def group(role, outputs, first):
            return [(role, n) for n in first + [n for n in outputs if n not in first]]

        columns = [("", "time")]
        columns += group("plant", p_out, wires["measurement"])
        columns += group("trajectory", t_out, wires["reference"])
        columns += group("controller", c_out, wires["torque"])
        return columns, wires

    def run(self, stop_time=8.0, fmus=None, start_time=0.0, perturb=None):
        """Co-simulates ``[0, stop_time]`` and returns every signal at every communication point.

        Parameters
        ----------
        stop_time : float
            End of the run (s); ``stop_time / step`` is rounded to whole steps.
        fmus : dict, optional
            Instances from :meth:`instantiate`, initialized by the caller and standing at
            ``start_time`` (they are then neither initialized nor freed here). By default the run
            makes, initializes and frees its own.
        start_time : float
            With ``fmus``: the communication point they stand at.
        perturb : callable, optional
            ``perturb(row, t)`` may change a result row after the plant and the trajectory wrote
            it and before the controller reads it (the linearization in :mod:`mobman.analysis.poles` uses
            it to offset the reference); slower, for short runs.

        Raises
        ------
        FmuError
            Naming the FMU, the call, the time and the FMU's messages; the instances are freed.
        """
        own = fmus is None
        fmus = self.instantiate() if own else fmus
        try:
            log = []
            if own:
                self.initialize(fmus, stop_time)
                _collect(fmus.values(), start_time, log)
            return self._loop(fmus, stop_time, start_time, perturb, log)
        finally:
            if own:
                for f in fmus.values():
                    f.free()

    def schedule(self, fmus):
        """The loop's calls at each communication point, bound to ``fmus``: ``(columns, who,
        calls, order, stepping)``. ``columns`` are the result's ``(fmu, name)``; ``who`` the six
        get/set calls ``(instance, direction, role of the columns, names)`` in order and
        ``calls`` each bound: ``(function, component, vr address, n, byte offset in the row,
        extra)``; ``order`` the instances in stepping order and ``stepping`` their bound
        ``(function, component, extra)`` steps. The Python loop, the compiled executor and the
        bench's timing of the master all run this one schedule.

        Parameters
        ----------
        fmus : dict of mobman.fmi.instance.FmuInstance
            The three instances by role, initialized.

        Returns
        -------
        tuple
            ``(columns, who, calls, order, stepping)``, as above.
        """
        columns, wires = self.layout(fmus)
        col = {c: i for i, c in enumerate(columns)}
        traj, ctl, plant = fmus["trajectory"], fmus["controller"], fmus["plant"]

        def bound(fmu, direction, role, names):
            fn, c, vr, k, extra = fmu.bind_reals(direction, names)
            return fn, c, vr, k, 8 * col[(role, names[0])], extra

        p_out = [n for r, n in columns if r == "plant"]
        t_out = [n for r, n in columns if r == "trajectory"]
        c_out = [n for r, n in columns if r == "controller"]
        who = [
            (plant, "get", "plant", p_out),
            (traj, "get", "trajectory", t_out),
            (ctl, "set", "plant", wires["measurement"]),
            (ctl, "set", "trajectory", wires["reference"]),
            (ctl, "get", "controller", c_out),
            (plant, "set", "controller", wires["torque"]),
        ]
        order = (traj, ctl, plant)
        return columns, who, [bound(*w) for w in who], order, [f.bind_step() for f in order]

    def _loop(self, fmus, stop_time, t0, perturb, log):
        columns, who, calls, order, stepping = self.schedule(fmus)
        n = round((stop_time - t0) / self.step)
        h = self.step
        refuse_unless_room(stop_time, h, len(columns), start_time=t0)
        rows = np.zeros((n + 1, len(columns)))
        rows[:, 0] = t0 + np.arange(n + 1) * h
        (g1, c1, v1, n1, o1, x1), (g2, c2, v2, n2, o2, x2), (g3, c3, v3, n3, o3, x3) = calls[:3]
        (g4, c4, v4, n4, o4, x4), (g5, c5, v5, n5, o5, x5), (g6, c6, v6, n6, o6, x6) = calls[3:]
        (d1, e1, s1), (d2, e2, s2), (d3, e3, s3) = stepping
        base, stride = rows.ctypes.data, rows.strides[0]
        lag = stride if self.jacobi else 0
        run = self._compiled(perturb)
        if run is not None:
            start = _time.perf_counter()
            self._run_compiled(run, rows, n, t0, h, who, calls, order, stepping, log)
            return self._result(rows, columns, start, n, "compiled", order, t0 + n * h, log)
        start = _time.perf_counter()
        for k in range(n + 1):
            row = base + k * stride
            held = row - lag if k else row
            # `*x`: FMI 3.0's nValues (empty for FMI 2.0).
            a = g1(c1, v1, n1, row + o1, *x1)
            b = g2(c2, v2, n2, row + o2, *x2)
            if perturb is not None:
                perturb(rows[k], t0 + k * h)
            c = g3(c3, v3, n3, row + o3, *x3)
            d = g4(c4, v4, n4, row + o4, *x4)
            e = g5(c5, v5, n5, row + o5, *x5)
            f = g6(c6, v6, n6, held + o6, *x6)
            t = t0 + k * h
            # Statuses are 0..5 and warnings (1) pass: the OR exceeds 1 exactly when one does;
            # any non-OK status comes with a message, kept with its time.
            if a | b | c | d | e | f:
                for (fmu, direction, _, _), status in zip(who, (a, b, c, d, e, f), strict=True):
                    fmu.check(status, fmu.symbols[direction], t)
                _collect(order, t, log)
            if k == n:
                break
            a = d1(e1, t, h, 1, *s1)
            b = d2(e2, t, h, 1, *s2)
            c = d3(e3, t, h, 1, *s3)
            if a | b | c:
                for fmu, status in zip(order, (a, b, c), strict=True):
                    fmu.check(status, fmu.symbols["step"], t)
                _collect(order, t, log)
        return self._result(rows, columns, start, n, "python", order, t0 + n * h, log)

    def _result(self, rows, columns, start, n, executor, order, t_end, log):
        """The run's Result, timed from ``start``, with what came with OK statuses (the call
        trace, when logging is on) collected at the last point."""
        elapsed = _time.perf_counter() - start
        _collect(order, t_end, log)
        dtype = [("time" if r == "" else f"{r}.{n}", "f8") for r, n in columns]
        return Result(
            rows.view(dtype).reshape(n + 1),
            {"loop": elapsed, "steps": n, "executor": executor},
            log,
            self.platform,
        )

    def _compiled(self, perturb):
        """The executor's run function when it is to be used, else None."""
        if self.executor == "python" or perturb is not None:
            if self.executor == "compiled" and perturb is not None:
                raise ValueError("the compiled executor cannot call perturb: use executor='python'")
            return None
        from mobman.fmi import executor

        run = executor.load()
        if run is None and self.executor == "compiled":
            raise FileNotFoundError("the compiled executor's library is missing: build it with `make build`")
        return run

    def _run_compiled(self, run, rows, n, t0, h, who, calls, order, stepping, log):
        """The loop by the compiled executor; at a status that is not OK, the point is checked
        and finished here (messages kept with their time) and the executor goes on."""
        from mobman.fmi.executor import Schedule

        held = [0, 0, 0, 0, 0, 1]  # the plant's torques: the held row (Jacobi)
        schedule = Schedule(
            [
                (f.fmi_version, hd, g, c, v, k, o)
                for (f, *_), (g, c, v, k, o, _), hd in zip(who, calls, held, strict=True)
            ],
            [(f.fmi_version, d, e, x) for f, (d, e, x) in zip(order, stepping, strict=True)],
        )
        lag = rows.shape[1] if self.jacobi else 0
        k = 0
        while k <= n:
            stopped = schedule.run(run, rows, n, k, t0, h, lag)
            if stopped is None:
                return
            k, index, status = stopped
            t = t0 + k * h
            row = rows.ctypes.data + k * rows.strides[0]
            held_row = row - 8 * lag if k else row
            if index < len(calls):
                fmu, direction = who[index][:2]
                fmu.check(status, fmu.symbols[direction], t)
                for j in range(index + 1, len(calls)):
                    g, c, v, m, o, x = calls[j]
                    fmu, direction = who[j][:2]
                    fmu.check(g(c, v, m, (held_row if held[j] else row) + o, *x), fmu.symbols[direction], t)
                first_step = 0
            else:
                first_step = index - len(calls)
                order[first_step].check(status, order[first_step].symbols["step"], t)
                first_step += 1
            if k < n:
                for i in range(first_step, len(order)):
                    d, e, x = stepping[i]
                    order[i].check(d(e, t, h, 1, *x), order[i].symbols["step"], t)
            _collect(order, t, log)
            k += 1
