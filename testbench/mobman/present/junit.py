"""A check's results as JUnit XML, the file CI servers read (Jenkins, GitLab, GitHub Actions'
test reporters): one ``testcase`` per checked figure or criterion, a ``failure`` naming the
value and its bound.
"""

import datetime
import socket
from dataclasses import dataclass
from xml.etree import ElementTree


@dataclass
class Case:
    """One checked figure or criterion.

    Parameters
    ----------
    name : str
        What is checked (a figure's path, a criterion).
    classname : str
        The group it belongs to (CI servers show it as the test's class).
    failure : str or None
        Why it failed (the value and its bound); None when it passed.
    """

    name: str
    classname: str
    failure: str | None = None


def write(path, suite, cases, seconds=0.0):
    """Writes ``cases`` as one JUnit test suite to ``path``.

    Parameters
    ----------
    path : str or path-like
        The XML file.
    suite : str
        The suite's name (e.g. ``mobman robustness diff``).
    cases : list of Case
    seconds : float
        How long the check took.
    """
    failures = sum(c.failure is not None for c in cases)
    counts = {"tests": str(len(cases)), "failures": str(failures), "errors": "0", "skipped": "0"}
    root = ElementTree.Element("testsuites", name=suite, time=f"{seconds:.3f}", **counts)
    stamp = datetime.datetime.now(datetime.UTC).replace(microsecond=0).isoformat()
    node = ElementTree.SubElement(
        root,
        "testsuite",
        name=suite,
        time=f"{seconds:.3f}",
        timestamp=stamp,
        hostname=socket.gethostname(),
        **counts,
    )
    for case in cases:
        element = ElementTree.SubElement(node, "testcase", name=case.name, classname=case.classname, time="0")
        if case.failure is not None:
            failure = ElementTree.SubElement(element, "failure", message=case.failure, type="out of band")
            failure.text = case.failure
    ElementTree.indent(root)
    ElementTree.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)
