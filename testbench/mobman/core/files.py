"""Reading the files the commands are given (baselines, the scenario file beside the FMUs): a
file that is missing, is not JSON or does not hold what it should is refused in one line naming
the file, what it should hold and where it breaks, not with the parser's bare message.
"""

import json
import os
from pathlib import Path

#: The kinds a shape names, as the messages say them.
_KINDS = {dict: "an object", list: "a list", float: "a number", int: "a whole number", str: "a string"}


def read_json(path, holds):
    """The JSON document at ``path``.

    Parameters
    ----------
    path : path-like
    holds : str
        What the file should hold, for the messages (``"a sensitivity baseline (the figures
        and tolerances `mobman sensitivity --update-baseline` writes)"``).

    Returns
    -------
    object

    Raises
    ------
    FileNotFoundError
        A missing file.
    ValueError
        A folder, a file that is not text or not JSON (with the line and column).
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise FileNotFoundError(f"{path} is missing: it should hold {holds}") from None
    except IsADirectoryError:
        raise ValueError(f"{path} is a folder: it should be a file holding {holds}") from None
    except UnicodeDecodeError as exc:
        raise ValueError(f"{path} is not a text file (byte {exc.start}): it should hold {holds}") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        where = f"line {exc.lineno}, column {exc.colno}"
        why = f"{exc.msg} {where}" if exc.msg.endswith(" at") else f"{exc.msg} at {where}"
        empty = "is empty" if not text.strip() else f"is not valid JSON ({why[0].lower()}{why[1:]})"
        raise ValueError(f"{path} {empty}: it should hold {holds}") from None


def kind(value):
    """What ``value`` is, as a message says it.

    Parameters
    ----------
    value : object
        A JSON value.

    Returns
    -------
    str
        ``"a number"``, ``"an object"``, ``"null"``, ...
    """
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true or false"
    if isinstance(value, int):
        return "a whole number"
    return next((name for t, name in _KINDS.items() if isinstance(value, t)), type(value).__name__)


def _fits(value, expected):
    if expected is float:
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if expected is int:
        return isinstance(value, int) and not isinstance(value, bool)
    return isinstance(value, expected)


def expect(doc, shape, path, holds, at=""):
    """That ``doc`` has ``shape``, else a ``ValueError`` naming the first place it does not.

    Parameters
    ----------
    doc : object
        A document :func:`read_json` read.
    shape : dict or type
        A dict maps each key the document must have to its shape (a key ending in ``"?"`` may
        be missing); a type (``dict``, ``list``, ``float``, ``int``, ``str``) is what a value
        must be (``float`` takes any number).
    path : path-like
        The file, for the message.
    holds : str
        What the file should hold, for the message.
    at : str
        Where in the document ``doc`` is (``"/figures"``), for the message.

    Raises
    ------
    ValueError
        ``"<path>: /figures/exact is a number, not an object: it should hold <holds>"``.
    """
    expected = dict if isinstance(shape, dict) else shape
    if not _fits(doc, expected):
        where = at or "the document"
        raise ValueError(f"{path}: {where} is {kind(doc)}, not {_KINDS[expected]}: it should hold {holds}")
    if not isinstance(shape, dict):
        return
    for spelled, inner in shape.items():
        key = spelled.rstrip("?")
        if key in doc:
            expect(doc[key], inner, path, holds, f"{at}/{key}")
        elif not spelled.endswith("?"):
            raise ValueError(f"{path}: {at or 'the document'} has no {key!r}: it should hold {holds}")


def writable_folders(folders):
    """Makes each ``(option, folder)`` of ``folders`` and checks it can be written, before any
    work: a ``ValueError`` naming the option for the first that cannot.

    Parameters
    ----------
    folders : iterable of (str, path-like or None)
        ``(option, folder)``; a None folder is skipped.

    Raises
    ------
    ValueError
    """
    for option, folder in folders:
        try:
            Path(folder).mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise ValueError(f"{option}: cannot make the folder {folder} ({exc.strerror})") from None
        if not os.access(folder, os.W_OK):
            raise ValueError(f"{option}: the folder {folder} is not writable")
