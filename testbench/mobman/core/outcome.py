"""What a command did, for the command line to print and write, and for a script to read:
the figures, the text, the files, the baseline it stored and, with a check, its verdict.
"""

from dataclasses import dataclass, field


@dataclass
class Outcome:
    """One command's result.

    Parameters
    ----------
    figures : dict
        The study's figures (what its JSON holds).
    text : str
        The tables the command prints.
    files : list of path
        The figures drawn.
    json : path
        Where the figures' JSON goes (besides ``--json``).
    updated : path, optional
        The baseline stored, if one was.
    check : list of str, optional
        With a check, its lines (each figure out of band, the verdict); None without one.
    failed : bool
        Whether the check failed.
    suite : str
        The check's name as a JUnit suite.
    cases : list, optional
        The check as JUnit cases (:class:`mobman.present.junit.Case`).
    """

    figures: dict
    text: str
    files: list = field(default_factory=list)
    json: object = None
    updated: object = None
    check: list | None = None
    failed: bool = False
    suite: str = ""
    cases: list | None = None
