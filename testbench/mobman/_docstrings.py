"""Parameter descriptions that several functions share, written once: :func:`parameters`
appends them to each function's numpydoc ``Parameters`` section (made if it has none), so
``help()`` and the documentation show every argument."""

import inspect
import textwrap

#: The FMUs' directory and the platform, as most functions of the test-bench take them.
FMUS = """\
fmus : str, path-like or dict, optional
    The FMUs: a directory, or a dict of paths by role (see :func:`mobman.fmu.fmu_dir`).
"""
PLATFORM = """\
platform : {"diff", "car"}
    The differential drive or the car-like platform.
"""


def parameters(*entries):
    """A decorator appending ``entries`` (numpydoc parameter entries) to the function's
    ``Parameters`` section.

    Parameters
    ----------
    *entries : str
        Each one or more entries, ``name : type`` and an indented description.
    """
    text = "".join(textwrap.dedent(e).strip("\n") + "\n" for e in entries)

    def apply(f):
        lines = inspect.cleandoc(f.__doc__ or "").split("\n")
        headers = [i for i in range(len(lines) - 1) if lines[i].strip() and set(lines[i + 1]) == {"-"}]
        start = next((i for i in headers if lines[i] == "Parameters"), None)
        if start is None:
            # A new section before the first one (or at the end).
            at = headers[0] if headers else len(lines)
            lines[at:at] = ["Parameters", "----------", ""]
            start = at
            headers = [i for i in range(len(lines) - 1) if lines[i].strip() and set(lines[i + 1]) == {"-"}]
        end = next((i for i in headers if i > start), len(lines))
        while end > start + 2 and not lines[end - 1].strip():
            end -= 1
        lines[end:end] = text.rstrip("\n").split("\n")
        doc = "\n".join(lines)
        f.__doc__ = doc.replace("\n\n\n", "\n\n")
        return f

    return apply
