"""What an FMU call gave back: its status, the messages the FMU logged, and the one error a
failing call raises (:class:`FmuError`, naming the FMU, the call, the time and the messages).
"""

_STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]


class Message:
    """One message an FMU logged.

    Parameters
    ----------
    status : int
        Its FMI status, 0 OK ... 4 Fatal.
    category : str
        Its log category.
    text : str
        The message.
    """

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


class FmuError(RuntimeError):
    """An FMU call failed: which FMU, which call, at what time, and what the FMU logged.

    Parameters
    ----------
    fmu : str
        The instance's name (and for an instantiation, its file).
    call : str
        The C function.
    time : float or None
        The simulation time of the call (None for an instantiation).
    status : int or None
        The status it returned (None for an instantiation that made no instance).
    messages : list of Message
        What the FMU logged before it failed.
    """

    def __init__(self, fmu, call, time, status, messages):
        self.fmu, self.call, self.time, self.status, self.messages = fmu, call, time, status, messages
        logged = "; ".join(str(m) for m in messages) if messages else "(nothing logged)"
        if status is None:  # an instantiation: no status, no time, no instance
            super().__init__(f"{fmu}: {call} made no instance: {logged}")
            return
        label = _STATUS[status] if 0 <= status < len(_STATUS) else f"status {status}"
        super().__init__(f"{fmu}: {call} at t = {time:g} s returned {label}: {logged}")


def result(status, fmu, call, time, messages):
    """The one place an FMI status becomes a result: OK and Warning are returned (a warning's
    message stays with the instance), anything worse raises :class:`FmuError` with ``messages()``,
    the messages the FMU logged.

    Parameters
    ----------
    status : int
        The FMI status the call returned (0 OK ... 4 Fatal).
    fmu : str
        The instance's name, for the message.
    call : str
        The C function, for the message.
    time : float
        The simulation time of the call.
    messages : callable
        Returns the messages the FMU logged since the last call.

    Returns
    -------
    int
        ``status`` when it is OK or Warning.

    Raises
    ------
    FmuError
        For Discard, Error and Fatal.
    """
    if 0 <= status <= 1:
        return status
    raise FmuError(fmu, call, time, status, messages())
