"""The path ``mobman.fmu`` of earlier releases, kept for scripts: its functions now live in
:mod:`mobman.fmi.instance`, :mod:`mobman.fmi.description`."""

from mobman.fmi.description import (
    MODEL_IDENTIFIERS,
    PACKAGED,
    PLATFORM_OPTION,
    check_settings,
    edition_dir,
    find_fmus,
    fmu_dir,
    read_description,
    variable_names,
)
from mobman.fmi.instance import EDITIONS, SYMBOLS, FmuError, FmuInstance, Message, result

__all__ = [
    "EDITIONS",
    "MODEL_IDENTIFIERS",
    "PACKAGED",
    "PLATFORM_OPTION",
    "SYMBOLS",
    "FmuError",
    "FmuInstance",
    "Message",
    "check_settings",
    "edition_dir",
    "find_fmus",
    "fmu_dir",
    "read_description",
    "result",
    "variable_names",
]
