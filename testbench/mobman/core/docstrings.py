"""Parameter descriptions that several functions share, written once: :func:`parameters`
appends them to each function's numpydoc ``Parameters`` section (made if it has none), so
``help()`` and the documentation show every argument.
"""

import inspect
import textwrap

#: The FMUs' directory and the platform, as most functions of the test-bench take them.
FMUS = """\
fmus : str, path-like or dict, optional
    The FMUs: a directory, or a dict of paths by role (see :func:`mobman.fmi.description.fmu_dir`).
"""


PLATFORM = """\
platform : {"diff", "car"}
    The differential drive or the car-like platform.
"""


#: A study's result, as the functions that format or check one take it.
STUDY_RESULT = """\
result : dict
    A :func:`study` result.
"""


#: An SSP package, as the functions that read or run one take it.
SSP = """\
ssp : str or path-like
    The ``.ssp`` file.
"""


#: A run's stop time and where its files go, as the commands' functions take them.
STOP_AND_OUT = """\
stop : float
    Stop time (s).
out : path-like
    The folder of the files.
"""


#: What a command runs on, as the commands' functions take it.
SETUP = """\
setup : mobman.scenario.runs.Setup
    What to run it on.
"""


#: The case of the paper's scenario, as the commands' functions take it.
PARAM_ERROR = """\
param_error : bool
    The controller with the 3-5 % estimates.
"""


def _entries(lines):
    """The numpydoc entries of a section body: each its ``name : type`` line and the indented
    (or blank) lines after it."""
    out = []
    for line in lines:
        if line and not line[0].isspace():
            out.append([line])
        elif out:
            out[-1].append(line)
    return out


def parameters(*entries):
    """A decorator joining ``entries`` (numpydoc parameter entries) to the function's
    ``Parameters`` section, every entry in the order of the function's signature.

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
            section = ["Parameters", "----------", ""]
            if at and lines[at - 1].strip():
                section.insert(0, "")
                at_header = at + 1
            else:
                at_header = at
            lines[at:at] = section
            start = at_header
            headers = [i for i in range(len(lines) - 1) if lines[i].strip() and set(lines[i + 1]) == {"-"}]
        end = next((i for i in headers if i > start), len(lines))
        while end > start + 2 and not lines[end - 1].strip():
            end -= 1
        order = [n.lstrip("*") for n in inspect.signature(f).parameters]

        def position(entry):
            name = entry[0].split(":")[0].split(",")[0].strip().lstrip("*")
            return order.index(name) if name in order else len(order)

        joined = sorted(
            _entries(lines[start + 2 : end]) + _entries(text.rstrip("\n").split("\n")), key=position
        )
        body = [line for entry in joined for line in entry]
        while body and not body[-1].strip():
            body.pop()
        lines[start + 2 : end] = body
        doc = "\n".join(lines)
        f.__doc__ = doc.replace("\n\n\n", "\n\n").rstrip()
        return f

    return apply
