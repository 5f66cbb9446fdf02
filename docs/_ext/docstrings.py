"""The test-bench's docstrings, validated by numpydoc (``make lint``): every public module,
class, function and method has one, and it documents every parameter and nothing else, in
sections numpydoc reads. Validated at run time, so that the parameter descriptions the
``mobman.core.docstrings.parameters`` decorator adds count.

Exit status 1 with one line per fault, 0 when there is none.
"""

import importlib
import inspect
import os
import sys

from numpydoc.validate import validate

sys.path.insert(0, os.path.dirname(__file__))
from reference import public_modules  # beside this file

#: The checks: no docstring (GL08), a parameter left out (PR01) or one that is not there (PR02),
#: an unknown section (GL06) or sections out of order (GL07), no summary (SS01).
CHECKS = ("GL08", "PR01", "PR02", "GL06", "GL07", "SS01")


def public_objects():
    """``module.name`` of every public function and class defined in a public module, and of
    every public method defined in such a class."""
    for name in public_modules():
        module = importlib.import_module(name)
        for attr, obj in vars(module).items():
            if attr.startswith("_") or getattr(obj, "__module__", None) != name:
                continue
            if inspect.isfunction(obj) or inspect.isclass(obj):
                yield f"{name}.{attr}"
            if inspect.isclass(obj):
                for method, member in vars(obj).items():
                    if not method.startswith("_") and (
                        inspect.isfunction(member) or isinstance(member, property)
                    ):
                        yield f"{name}.{attr}.{method}"


def faults():
    """``(object, code, message)`` of every fault :data:`CHECKS` finds."""
    for path in public_objects():
        for code, message in validate(path)["errors"]:
            if code in CHECKS:
                yield path, code, message


def main():
    found = [f"{path}: {code} {message}" for path, code, message in faults()]
    print(
        "\n".join(found) or "docstrings: every public object passes numpydoc's checks",
        file=sys.stderr if found else sys.stdout,
    )
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
