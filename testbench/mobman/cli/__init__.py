"""The command line of the mobman test-bench: the FMUs' closed loop, its figures and studies.

Every command reads the .fmu files of dist/ (or --fmus DIR), runs the paper's scenario or a
study of it through fmpy, and writes what it made under out/<command>/ (or --out DIR).
`mobman <command> --help` lists a command's options; a bad argument gets one line and exit
status 2.

"""

from mobman.cli.main import main
from mobman.cli.options import parser

__all__ = ["main", "parser"]
