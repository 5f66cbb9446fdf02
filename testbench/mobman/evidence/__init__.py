"""The evidence an ``.fmu`` carries (FMI-LS-REF, ``org.fmi-standard.fmi-ls-ref``) and its check.

:mod:`~mobman.evidence.manifest` reads the manifest of any FMU and says what the schema would
refuse; :mod:`~mobman.evidence.experiment` reads our experiment format and the files it names;
:mod:`~mobman.evidence.run` runs an experiment through fmpy; :mod:`~mobman.evidence.compare`
holds a run against a reference result; :mod:`~mobman.evidence.verify` is ``mobman verify``;
:mod:`~mobman.evidence.references` writes our FMUs' inputs and results (``make references``).
"""
