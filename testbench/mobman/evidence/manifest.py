"""The FMI-LS-REF manifest of an FMU: what it lists, where in the archive, and what the
standard's schema would refuse.

The rules are the standard's (its ``docs/index.adoc`` and the schema
``fmi3LayeredStandardReferenceManifest.xsd``): a root ``fmiReferences`` with the three
``fmi-ls`` attributes (the name and the description fixed), ``Related`` elements with a required
``source`` (a URI, relative ones resolved against the manifest's folder) and ``role`` (one of the
standard's roles), optional ``type`` and ``description``, ``Label`` and ``Annotations`` children.
A manifest the schema would refuse is still read as far as it can be; what is wrong becomes a
warning.
"""

import posixpath
import re
import zipfile
from dataclasses import dataclass, field
from urllib.parse import unquote, urlparse
from xml.etree import ElementTree

#: The layered standard's folder in the archive.
FOLDER = "extra/org.fmi-standard.fmi-ls-ref"
#: The manifest's path in the archive.
MANIFEST = f"{FOLDER}/fmi-ls-manifest.xml"
#: The namespace of the ``fmi-ls-*`` attributes.
LS_NAMESPACE = "http://fmi-standard.org/fmi-ls-manifest"
#: The values the schema fixes.
LS_NAME = "org.fmi-standard.fmi-ls-ref"
LS_DESCRIPTION = "Layered Standard providing information on related files included in an FMU."
#: The roles the schema allows (its pattern).
ROLE = re.compile(
    r"(document|requirement|specification|model|parameter|system|testcase"
    r"|experiment(/(smoke-test|validation|uncertainty-analysis))?|result|method|rationale|report"
    r"|request|delivery|configuration|signature|serialized-state(/.*)?|meta-data|other)\Z"
)
_RELATED_ATTRIBUTES = {"type", "source", "role", "description"}


class NoManifest(LookupError):
    """The FMU carries no FMI-LS-REF manifest."""


class BadManifest(ValueError):
    """The manifest cannot be read at all (not XML, not a manifest)."""


@dataclass(frozen=True)
class Related:
    """One related file.

    Parameters
    ----------
    source : str
        The ``source`` attribute as written.
    role : str
        Its role (``experiment/validation``, ``result``, ...).
    type : str
        Its MIME type (``application/octet-stream`` when left out, the schema's default).
    description : str
        Its description, or ``""``.
    member : str or None
        Its path in the archive; None when it is not in the archive.
    """

    source: str
    role: str
    type: str = "application/octet-stream"
    description: str = ""
    member: str | None = None

    @property
    def main_role(self):
        """The role before any ``/`` (``experiment`` for ``experiment/smoke-test``)."""
        return self.role.split("/", 1)[0]


@dataclass
class Manifest:
    """What a manifest lists and what is wrong with it.

    Parameters
    ----------
    related : list of Related
        The entries that name a file of the archive with a known role, in order.
    warnings : list of str
        What the schema or the standard's rules would refuse, one line each.
    """

    related: list = field(default_factory=list)
    warnings: list = field(default_factory=list)

    def with_role(self, main_role):
        """The entries of one main role.

        Parameters
        ----------
        main_role : str
            E.g. ``"experiment"``, ``"result"``, ``"parameter"``.

        Returns
        -------
        list of Related
        """
        return [r for r in self.related if r.main_role == main_role]


def resolve(source, names):
    """The archive member a ``source`` names, relative to the manifest's folder.

    Parameters
    ----------
    source : str
        A relative URI (``results.csv``, ``../../documentation/x.txt``).
    names : set of str
        The archive's members.

    Returns
    -------
    str or None
        The member, or None when it is not in the archive.

    Raises
    ------
    ValueError
        An absolute URI, or a path outside the archive.
    """
    uri = urlparse(source)
    if uri.scheme or uri.netloc or source.startswith("/"):
        raise ValueError(f"source {source!r} is not a relative URI inside the archive")
    path = posixpath.normpath(posixpath.join(FOLDER, unquote(uri.path)))
    if path == ".." or path.startswith("../") or path.startswith("/"):
        raise ValueError(f"source {source!r} points outside the archive")
    return path if path in names else None


def _root_warnings(root):
    out = []
    for attribute, fixed in (
        ("fmi-ls-name", LS_NAME),
        ("fmi-ls-version", None),
        ("fmi-ls-description", LS_DESCRIPTION),
    ):
        value = root.get(f"{{{LS_NAMESPACE}}}{attribute}")
        if value is None:
            out.append(f"the manifest lacks the required attribute fmi-ls:{attribute}")
        elif fixed is not None and value != fixed:
            out.append(f"fmi-ls:{attribute} is {value!r}, the schema fixes {fixed!r}")
    return out


def _related(element, index, names, warnings):
    where = f"Related #{index}"
    for attribute in sorted(set(element.attrib) - _RELATED_ATTRIBUTES):
        warnings.append(f"{where}: attribute {attribute!r} is not in the schema")
    for child in element:
        if child.tag not in ("Label", "Annotations"):
            warnings.append(f"{where}: element <{child.tag}> is not in the schema")
    source, role = element.get("source"), element.get("role")
    if not source or not role:
        missing = " and ".join(a for a, v in (("source", source), ("role", role)) if not v)
        warnings.append(f"{where} lacks the required {missing}: skipped")
        return None
    if not ROLE.match(role):
        warnings.append(f"{where} ({source}): unknown role {role!r}: skipped")
        return None
    try:
        member = resolve(source, names)
    except ValueError as exc:
        warnings.append(f"{where}: {exc}: skipped")
        return None
    if member is None:
        warnings.append(f"{where}: {source} is listed but not in the archive")
    return Related(
        source=source,
        role=role,
        type=element.get("type", "application/octet-stream"),
        description=element.get("description", ""),
        member=member,
    )


def read_manifest(archive):
    """The manifest of an open FMU archive.

    Parameters
    ----------
    archive : zipfile.ZipFile
        The ``.fmu``.

    Returns
    -------
    Manifest

    Raises
    ------
    NoManifest
        The archive has no ``extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml``.
    BadManifest
        It is not XML, or its root is not ``fmiReferences``.
    """
    names = set(archive.namelist())
    if MANIFEST not in names:
        raise NoManifest(f"no FMI-LS-REF manifest ({MANIFEST})")
    try:
        root = ElementTree.fromstring(archive.read(MANIFEST))
    except (ElementTree.ParseError, zipfile.BadZipFile, OSError) as exc:
        raise BadManifest(f"{MANIFEST} is not readable XML ({exc})") from None
    if root.tag != "fmiReferences":
        raise BadManifest(f"{MANIFEST}: the root is <{root.tag}>, not <fmiReferences>")
    manifest = Manifest(warnings=_root_warnings(root))
    for index, element in enumerate(root, start=1):
        if element.tag == "Annotations":
            continue
        if element.tag != "Related":
            manifest.warnings.append(f"element <{element.tag}> is not in the schema")
            continue
        related = _related(element, index, names, manifest.warnings)
        if related is not None:
            manifest.related.append(related)
    return manifest
